"""aspl_soccer: the robot-soccer simulator of the ASPL method as Gymnasium and PettingZoo
environments, stepped in Rust.

- ``gymnasium.make("aspl_soccer/Soccer-v0", ...)`` (:class:`SoccerEnv`): one controlled robot.
- :func:`parallel_env` (:class:`ParallelSoccerEnv`): a PettingZoo ``ParallelEnv``, one agent
  per controlled robot.
- :class:`VecEnv`: many matches stepped together on worker threads.

Every option and action is checked in Rust; a bad one raises ``ValueError`` naming it.
"""

import gymnasium

from aspl_soccer._core import ACTION_SPACES, EPISODES, KINDS, OBSERVATIONS, Batch, __version__
from aspl_soccer.envs import RENDER_SIZE, SoccerEnv, VecEnv

__all__ = [
    "ACTION_SPACES",
    "EPISODES",
    "KINDS",
    "OBSERVATIONS",
    "RENDER_SIZE",
    "Batch",
    "ParallelSoccerEnv",
    "SoccerEnv",
    "VecEnv",
    "__version__",
    "parallel_env",
]

gymnasium.register(id="aspl_soccer/Soccer-v0", entry_point="aspl_soccer.envs:SoccerEnv")


def _parallel_class():
    try:
        from aspl_soccer.parallel import ParallelSoccerEnv
    except ModuleNotFoundError as e:
        if e.name != "pettingzoo":
            raise
        raise ModuleNotFoundError(
            "the PettingZoo environment needs pettingzoo: pip install pettingzoo "
            "(or install this package as ./python[pettingzoo])",
            name="pettingzoo",
        ) from e
    return ParallelSoccerEnv


def parallel_env(**options):
    """A PettingZoo ``ParallelEnv`` of the match (see :class:`ParallelSoccerEnv`)."""
    return _parallel_class()(**options)


def __getattr__(name):
    # PettingZoo is optional: the class is imported when first asked for.
    if name == "ParallelSoccerEnv":
        return _parallel_class()
    raise AttributeError(f"module 'aspl_soccer' has no attribute {name!r}")
