"""The environments: Gymnasium's `SoccerEnv` (and `VecEnv`) and PettingZoo's
`ParallelSoccerEnv`, thin classes around the Rust core `aspl_soccer._core.Batch`, which
steps the matches, checks every option and action, and raises `ValueError` naming what is
wrong."""

from __future__ import annotations

from typing import Any

import numpy as np
import gymnasium as gym
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from aspl_soccer._core import Batch

#: The render size of `rgb_array` frames (width, height), unless `render_size` says.
RENDER_SIZE = (440, 320)

_OPTIONS = (
    "team_size",
    "control",
    "agents",
    "teammates",
    "opponent",
    "action_space",
    "observation",
    "episode",
    "config",
    "game_cycles",
    "learn",
)


def _batch(seeds, threads=1, autoreset="disabled", **options) -> Batch:
    unknown = sorted(set(options) - set(_OPTIONS))
    if unknown:
        raise ValueError(f"unknown option(s) {unknown}: expected {list(_OPTIONS)}")
    if options.get("config") is not None:
        options["config"] = str(options["config"])
    for name in ("opponent", "teammates"):
        if name in options and not isinstance(options[name], str):
            options[name] = str(options[name])  # a pathlib.Path to a policy file
    return Batch(list(seeds), threads=threads, autoreset=autoreset, **options)


def _action_space(core: Batch, agents: int | None) -> spaces.Space:
    """One robot's action space, or `agents` robots' stacked (an agents axis first)."""
    name = core.action_space
    if name == "raw":
        low = np.array([-1.0, -1.0, 0.0], dtype=np.float32)
        high = np.ones(3, dtype=np.float32)
        if agents is not None:
            low, high = np.tile(low, (agents, 1)), np.tile(high, (agents, 1))
        return spaces.Box(low, high, dtype=np.float32)
    nvec = np.array(core.action_nvec, dtype=np.int64)
    if name == "flat":
        if agents is None:
            return spaces.Discrete(int(nvec[0]))
        return spaces.MultiDiscrete(np.full(agents, nvec[0], dtype=np.int64))
    if agents is not None:
        nvec = np.tile(nvec, (agents, 1))
    return spaces.MultiDiscrete(nvec)


def _observation_space(core: Batch, agents: int | None) -> spaces.Space:
    if core.observation == "state_index":
        if agents is None:
            return spaces.Discrete(core.state_count)
        return spaces.MultiDiscrete(np.full(agents, core.state_count, dtype=np.int64))
    shape = (len(core.feature_names),) if agents is None else (agents, len(core.feature_names))
    return spaces.Box(-np.inf, np.inf, shape=shape, dtype=np.float32)


def _to_core_actions(core: Batch, actions, num_envs: int) -> np.ndarray:
    """Actions of (envs, agents[, numbers]) as the core takes them; a wrong shape or type is
    a `ValueError` naming the shape expected."""
    width = core.action_width
    want = (num_envs, core.agents, width)
    if core.action_space == "raw":
        a = np.asarray(actions, dtype=np.float32)
    else:
        a = np.asarray(actions)
        if a.dtype.kind == "f":
            if not np.all(np.isfinite(a)) or np.any(a != np.round(a)):
                raise ValueError(
                    f"the {core.action_space} action space takes integers; got {a!r}"
                )
        elif a.dtype.kind not in "iub":
            raise ValueError(
                f"the {core.action_space} action space takes integers; got dtype {a.dtype}"
            )
        a = a.astype(np.int64)
    if a.size != num_envs * core.agents * width:
        raise ValueError(
            f"actions have shape {a.shape}; expected {want} "
            f"(envs, agents, numbers per action) or the same without the size-1 axes"
        )
    return np.ascontiguousarray(a.reshape(want))


def _events(core: Batch, row) -> dict[str, int]:
    return {name: int(v) for name, v in zip(core.event_names, row)}


class SoccerEnv(gym.Env):
    """One controlled robot (robot 1 of `control`, by default) in a match; its teammates
    and the other team are played by the kinds given: `aspl`, `q`, `scripted`, `random` or
    a policy file. See the README's tables for the action spaces and observations."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        team_size: int = 5,
        control: str = "blue",
        teammates: str = "aspl",
        opponent: str = "aspl",
        action_space: str = "aspl",
        observation: str = "features",
        episode: str = "trial",
        config=None,
        game_cycles: int | None = None,
        learn: bool = False,
        render_mode: str | None = None,
        render_size: tuple[int, int] = RENDER_SIZE,
    ):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode = {render_mode!r}: expected None or 'rgb_array'")
        self._core = _batch(
            [0],
            team_size=team_size,
            control=control,
            agents=1,
            teammates=teammates,
            opponent=opponent,
            action_space=action_space,
            observation=observation,
            episode=episode,
            config=config,
            game_cycles=game_cycles,
            learn=learn,
        )
        self.render_mode = render_mode
        self.render_size = tuple(render_size)
        self.action_space = _action_space(self._core, None)
        self.observation_space = _observation_space(self._core, None)
        self.metadata = dict(self.metadata, render_fps=round(1.0 / self._core.cycle_seconds))
        self._seeded = False

    @property
    def core(self) -> Batch:
        """The Rust core (feature names, the config, the clock)."""
        return self._core

    def _obs(self, obs=None):
        o = (self._core.obs() if obs is None else obs)[0, 0]
        return np.int64(o) if self._core.observation == "state_index" else o

    def _info(self, events=None, levels=None) -> dict[str, Any]:
        level = int((self._core.levels() if levels is None else levels)[0, 0])
        info = {"level": level, "level_name": self._core.level_names[level]}
        if events is not None:
            info.update(_events(self._core, events))
        return info

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if seed is None and not self._seeded:
            seed = int(self.np_random.integers(0, 2**63 - 1))
        self._core.reset_one(0, None if seed is None else int(seed))
        self._seeded = True
        return self._obs(), self._info()

    def step(self, action):
        obs, r, term, trunc, events, _, levels, _ = self._core.step(
            _to_core_actions(self._core, action, 1)
        )
        info = self._info(events[0], levels)
        return self._obs(obs), float(r[0]), bool(term[0]), bool(trunc[0]), info

    def render(self):
        if self.render_mode == "rgb_array":
            w, h = self.render_size
            return self._core.render(0, w, h)
        return None

    def state(self) -> np.ndarray:
        """The global state (both teams and the ball, the pitch's frame: `core.state_names`)."""
        return self._core.state(0)


_CORE_MODES = {
    AutoresetMode.NEXT_STEP: "next_step",
    AutoresetMode.SAME_STEP: "same_step",
    AutoresetMode.DISABLED: "disabled",
}


def _autoreset_mode(mode) -> AutoresetMode:
    """An `AutoresetMode`, or its value (`"NextStep"`) or snake-case name (`"next_step"`)."""
    if isinstance(mode, AutoresetMode):
        return mode
    for m, name in _CORE_MODES.items():
        if mode in (m.value, name):
            return m
    raise ValueError(
        f"autoreset_mode = {mode!r}: expected one of {list(_CORE_MODES.values())} "
        "or a gymnasium.vector.AutoresetMode"
    )


class VecEnv(VectorEnv):
    """`num_envs` matches stepped together in Rust, on `threads` worker threads with the
    GIL released. Observations, actions and flags are numpy arrays with an agents axis:
    observations (num_envs, agents, features) (or (num_envs, agents) table rows), actions
    (num_envs, agents[, numbers]), rewards, terminations, truncations (num_envs,). An
    ended match starts its next episode as Gymnasium's `autoreset_mode` says (next_step by
    default, same_step, or disabled)."""

    metadata = {"render_modes": ["rgb_array"], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int,
        threads: int = 1,
        autoreset_mode: str | AutoresetMode = AutoresetMode.NEXT_STEP,
        render_mode: str | None = None,
        render_size: tuple[int, int] = RENDER_SIZE,
        agents: int = 1,
        **options,
    ):
        if num_envs < 1:
            raise ValueError(f"num_envs = {num_envs}: at least 1")
        mode = _autoreset_mode(autoreset_mode)
        self._core = _batch(
            range(num_envs), threads=threads, autoreset=_CORE_MODES[mode], agents=agents, **options
        )
        self.num_envs = num_envs
        self.agents = self._core.agents
        self.render_mode = render_mode
        self.render_size = tuple(render_size)
        self.metadata = dict(self.metadata, autoreset_mode=mode)
        self.single_action_space = _action_space(self._core, self.agents)
        self.single_observation_space = _observation_space(self._core, self.agents)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self._seeded = False

    @property
    def core(self) -> Batch:
        return self._core

    def _infos(self, events=None, resets=None, levels=None) -> dict[str, Any]:
        infos: dict[str, Any] = {"level": self._core.levels() if levels is None else levels}
        if events is not None:
            for k, name in enumerate(self._core.event_names):
                infos[name] = events[:, k]
            infos["autoreset"] = resets
        return infos

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        if seed is None and not self._seeded:
            seed = int(np.random.SeedSequence().generate_state(1, np.uint64)[0] >> 1)
        if seed is None:
            self._core.reset(None)
        else:
            seeds = [seed + i for i in range(self.num_envs)] if isinstance(seed, int) else seed
            if len(seeds) != self.num_envs:
                raise ValueError(f"{len(seeds)} seeds for {self.num_envs} envs")
            self._core.reset([int(s) for s in seeds])
        self._seeded = True
        return self._core.obs(), self._infos()

    def step(self, actions):
        a = _to_core_actions(self._core, actions, self.num_envs)
        obs, rewards, term, trunc, events, resets, levels, finals = self._core.step(a)
        infos = self._infos(events, resets, levels)
        if finals is not None:
            infos["final_obs"] = finals
            infos["_final_obs"] = term | trunc
        return obs, rewards, term, trunc, infos

    def render(self):
        if self.render_mode == "rgb_array":
            w, h = self.render_size
            return tuple(self._core.render(i, w, h) for i in range(self.num_envs))
        return None

    def close_extras(self, **kwargs):
        pass
