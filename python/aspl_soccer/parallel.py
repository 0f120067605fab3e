"""PettingZoo's `ParallelEnv`: one agent per controlled robot (`blue_0`, `blue_1`, …), all
deciding every 100 ms decision cycle, on the Rust core `aspl_soccer._core.Batch`."""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from aspl_soccer.envs import (
    RENDER_SIZE,
    _action_space,
    _batch,
    _events,
    _observation_space,
    _to_core_actions,
)


class ParallelSoccerEnv(ParallelEnv):
    """The controlled team's robots as agents (all of them by default; with `agents=k`, the
    first k, and `teammates` plays the others); the other team is `opponent`."""

    metadata = {"render_modes": ["rgb_array"], "name": "aspl_soccer_v0", "render_fps": 10}

    def __init__(
        self,
        team_size: int = 5,
        control: str = "blue",
        agents: int | None = None,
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
            agents=agents,
            teammates=teammates,
            opponent=opponent,
            action_space=action_space,
            observation=observation,
            episode=episode,
            config=config,
            game_cycles=game_cycles,
            learn=learn,
        )
        self.possible_agents = list(self._core.agent_names)
        self.agents: list[str] = []
        self.render_mode = render_mode
        self.render_size = tuple(render_size)
        self._action_space = _action_space(self._core, None)
        self._observation_space = _observation_space(self._core, None)
        n_state = len(self._core.state_names)
        self.state_space = spaces.Box(-np.inf, np.inf, shape=(n_state,), dtype=np.float32)
        self._np_random = np.random.default_rng()
        self._seeded = False

    @property
    def core(self):
        """The Rust core (feature names, the config, the clock)."""
        return self._core

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent: str):
        self._check_agent(agent)
        return self._observation_space

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent: str):
        self._check_agent(agent)
        return self._action_space

    def _check_agent(self, agent: str):
        if agent not in self.possible_agents:
            raise ValueError(f"unknown agent {agent!r}: expected one of {self.possible_agents}")

    def _observations(self, obs=None) -> dict[str, Any]:
        obs = (self._core.obs() if obs is None else obs)[0]
        if self._core.observation == "state_index":
            return {a: np.int64(obs[i]) for i, a in enumerate(self.possible_agents)}
        return {a: obs[i] for i, a in enumerate(self.possible_agents)}

    def _infos(self, events=None, levels=None) -> dict[str, dict]:
        levels = (self._core.levels() if levels is None else levels)[0]
        names = self._core.level_names
        out = {}
        for i, a in enumerate(self.possible_agents):
            info = {"level": int(levels[i]), "level_name": names[int(levels[i])]}
            if events is not None:
                info.update(_events(self._core, events))
            out[a] = info
        return out

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is None and not self._seeded:
            seed = int(self._np_random.integers(0, 2**63 - 1))
        self._core.reset_one(0, None if seed is None else int(seed))
        self._seeded = True
        self.agents = list(self.possible_agents)
        return self._observations(), self._infos()

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise ValueError("the episode has ended: call reset()")
        missing = [a for a in self.agents if a not in actions]
        extra = [a for a in actions if a not in self.agents]
        if missing or extra:
            raise ValueError(
                f"actions for {sorted(actions)}; expected one per live agent {self.agents}"
            )
        stacked = np.stack([np.asarray(actions[a]) for a in self.possible_agents])
        o, r, term, trunc, events, _, levels, _ = self._core.step(
            _to_core_actions(self._core, stacked, 1)
        )
        obs = self._observations(o)
        rewards = {a: float(r[0]) for a in self.agents}
        terminations = {a: bool(term[0]) for a in self.agents}
        truncations = {a: bool(trunc[0]) for a in self.agents}
        infos = self._infos(events[0], levels)
        if term[0] or trunc[0]:
            self.agents = []
        return obs, rewards, terminations, truncations, infos

    def state(self) -> np.ndarray:
        """The global state for centralised critics (`core.state_names`)."""
        return self._core.state(0)

    def render(self):
        if self.render_mode == "rgb_array":
            w, h = self.render_size
            return self._core.render(0, w, h)
        return None

    def close(self):
        pass
