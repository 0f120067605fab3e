"""The Python API: the Gymnasium and PettingZoo checkers, seeding, every action space and
observation mode for a full trial, bad arguments, VecEnv against single envs, autoreset,
rendering, and the example learner."""

from __future__ import annotations

import importlib.util
import os
import pathlib
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test

import aspl_soccer
from aspl_soccer import VecEnv, parallel_env

SPACES = ["aspl", "levels", "flat", "raw"]
OBSERVATIONS = ["features", "state_index"]
HERE = pathlib.Path(__file__).resolve().parent


@pytest.mark.parametrize("space", SPACES)
@pytest.mark.parametrize("observation", OBSERVATIONS)
def test_gymnasium_check_env(space, observation):
    env = gym.make(
        "aspl_soccer/Soccer-v0",
        team_size=3,
        action_space=space,
        observation=observation,
        opponent="scripted",
        render_mode="rgb_array",
    )
    check_env(env.unwrapped, skip_render_check=False)


@pytest.mark.parametrize("space", ["aspl", "raw"])
def test_pettingzoo_parallel_api(space):
    env = parallel_env(team_size=3, opponent="scripted", action_space=space)
    parallel_api_test(env, num_cycles=1000)
    assert env.possible_agents == ["blue_0", "blue_1", "blue_2"]
    s = env.state()
    assert s.shape == env.state_space.shape and np.all(np.isfinite(s))


def run(env, seed, steps, rng_seed=0):
    """Steps `env` with a seeded stream of random actions; returns every output."""
    obs, _ = env.reset(seed=seed)
    env.action_space.seed(rng_seed)
    out = [obs]
    for _ in range(steps):
        obs, r, term, trunc, info = env.step(env.action_space.sample())
        out.append((obs, r, term, trunc, sorted(info.items())))
        if term or trunc:
            obs, _ = env.reset()
            out.append(obs)
    return out


def same(a, b) -> bool:
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and a.tobytes() == b.tobytes()
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return a == b


@pytest.mark.parametrize("space", SPACES)
def test_the_same_seed_gives_the_same_bits(space):
    make = lambda: gym.make(  # noqa: E731
        "aspl_soccer/Soccer-v0", team_size=2, action_space=space, opponent="q", game_cycles=200
    )
    a, b = run(make(), 7, 500), run(make(), 7, 500)
    assert same(a, b)
    c = run(make(), 8, 500)
    assert not same(a, c), "another seed, another match"
    # And a reset with the seed, after other play, replays the match.
    env = make()
    run(env, 3, 50)
    assert same(run(env, 7, 500), a)


@pytest.mark.parametrize("space", SPACES)
@pytest.mark.parametrize("observation", OBSERVATIONS)
def test_every_space_and_observation_plays_a_full_trial(space, observation):
    env = parallel_env(
        team_size=2,
        agents=1,
        teammates="scripted",
        opponent="scripted",
        action_space=space,
        observation=observation,
        game_cycles=400,
    )
    obs, infos = env.reset(seed=1)
    for agent, o in obs.items():
        assert env.observation_space(agent).contains(o)
    steps = 0
    while env.agents:
        acts = {a: env.action_space(a).sample() for a in env.agents}
        obs, rewards, terms, truncs, infos = env.step(acts)
        steps += 1
        for agent, o in obs.items():
            assert env.observation_space(agent).contains(o)
            assert set(infos[agent]) >= {"level", "goals_for", "goals_against", "shots"}
    assert 0 < steps <= 400
    assert terms["blue_0"] or truncs["blue_0"]
    if terms["blue_0"]:
        assert rewards["blue_0"] in (1.0, -1.0)


def test_feature_observations_are_the_documented_fields():
    env = gym.make("aspl_soccer/Soccer-v0", team_size=5).unwrapped
    names = env.core.feature_names
    assert len(names) == env.observation_space.shape[0] == 74
    obs, info = env.reset(seed=1)
    f = dict(zip(names, obs))
    # Blue's robot 1 at kick-off: in its own half, the goal it attacks ahead of it.
    assert f["x"] < 0 and f["goal_dx"] > 0 and f["own_goal_dx"] < 0
    assert f["time_left"] == 1.0
    assert sum(f[f"level_{l}"] for l in env.core.level_names) == 1.0
    assert f[f"level_{info['level_name']}"] == 1.0
    # Slots of unseen robots are zero with `_seen` 0.
    for i in range(5):
        if f[f"opp{i}_seen"] == 0:
            assert f[f"opp{i}_dx"] == 0


def test_bad_arguments_raise_value_error_naming_the_problem(tmp_path):
    cases = [
        (dict(team_size=0), "team_size = 0"),
        (dict(team_size=12), "team_size = 12"),
        (dict(opponent="chess"), "opponent = `chess`"),
        (dict(teammates="wizard"), "teammates = `wizard`"),
        (dict(action_space="box"), "action_space"),
        (dict(observation="pixels"), "observation"),
        (dict(episode="season"), "episode"),
        (dict(control="red"), "control"),
        (dict(opponent=str(tmp_path / "missing.policy.json")), "opponent"),
    ]
    for kwargs, says in cases:
        with pytest.raises(ValueError, match=says):
            gym.make("aspl_soccer/Soccer-v0", **kwargs)
    with pytest.raises(ValueError, match="render_mode"):
        aspl_soccer.SoccerEnv(render_mode="human")
    with pytest.raises(ValueError, match="agents = 4"):
        parallel_env(team_size=3, agents=4)
    with pytest.raises(ValueError, match="unknown option"):
        VecEnv(2, colour="blue")
    # A policy file for another team size: mismatched.
    policy = tmp_path / "small.policy.json"
    subprocess_policy(policy)
    with pytest.raises(ValueError, match="opponent"):
        gym.make("aspl_soccer/Soccer-v0", team_size=5, opponent=str(policy))
    # And a truncated one.
    text = policy.read_text()
    (tmp_path / "cut.policy.json").write_text(text[: len(text) // 2])
    with pytest.raises(ValueError, match="opponent"):
        gym.make("aspl_soccer/Soccer-v0", team_size=3, opponent=str(tmp_path / "cut.policy.json"))
    # The right size loads, and plays.
    env = gym.make("aspl_soccer/Soccer-v0", team_size=3, opponent=str(policy))
    env.reset(seed=1)
    env.step(env.action_space.sample())

    env = gym.make("aspl_soccer/Soccer-v0", team_size=2).unwrapped
    env.reset(seed=1)
    for bad, says in [
        (np.array([5, 0]), "offset 5"),
        (np.array([0, -1]), "force -1"),
        (np.array([0, 1, 2]), "shape"),
        (np.array([0.5, 1.0]), "integers"),
        (np.array(["a", "b"]), "integers"),
    ]:
        with pytest.raises(ValueError, match=says):
            env.step(bad)
    raw = gym.make("aspl_soccer/Soccer-v0", team_size=2, action_space="raw").unwrapped
    raw.reset(seed=1)
    for bad, says in [
        (np.array([2.0, 0, 0]), "drive"),
        (np.array([0, 0, 1.5]), "kick"),
        (np.array([np.nan, 0, 0]), "finite"),
        (np.zeros(4), "shape"),
    ]:
        with pytest.raises(ValueError, match=says):
            raw.step(bad)
    # The interpreter is alive and the env still steps.
    obs, *_ = raw.step(np.array([0.5, 0.0, 0.0], dtype=np.float32))
    assert np.all(np.isfinite(obs))


def subprocess_policy(path: pathlib.Path):
    """A 3-robot ASPL policy file, written by the command line (a one-game training run):
    `$ASPL_SOCCER_BIN`, or the workspace's debug or release build."""
    root = pathlib.Path(__file__).resolve().parents[2]
    candidates = [os.environ.get("ASPL_SOCCER_BIN", "")] + [
        str(root / "target" / p / "aspl-soccer") for p in ("debug", "release")
    ]
    exe = next((c for c in candidates if c and pathlib.Path(c).exists()), None)
    assert exe, "the aspl-soccer command line is not built: cargo build (or set ASPL_SOCCER_BIN)"
    subprocess.run(
        [exe, "train", "--team-size", "3", "--blue", "aspl", "--yellow", "scripted",
         "--games", "1", "--cycles", "20", "--eval-every", "0", "--quiet",
         "--out", str(path.parent / "run")],
        check=True,
    )
    path.write_bytes((path.parent / "run" / "blue.policy.json").read_bytes())


def test_vec_env_equals_the_same_seeds_stepped_one_at_a_time():
    n, steps = 6, 400
    opts = dict(team_size=2, opponent="aspl", action_space="levels", game_cycles=150)
    vec = VecEnv(n, threads=2, **opts)
    singles = [gym.make("aspl_soccer/Soccer-v0", **opts).unwrapped for _ in range(n)]
    obs, _ = vec.reset(seed=100)
    assert obs.shape == (n, 1, len(vec.core.feature_names))
    for i, s in enumerate(singles):
        o, _ = s.reset(seed=100 + i)
        assert same(o, obs[i, 0])
    rng = np.random.default_rng(0)
    ended = np.zeros(n, dtype=bool)
    resets = 0
    for t in range(steps):
        acts = np.stack([rng.integers(0, [8, 5, 5]) for _ in range(n)])
        obs, rew, term, trunc, info = vec.step(acts[:, None, :])
        for i, s in enumerate(singles):
            if ended[i]:
                # next-step autoreset: this step was the reset, no action played
                o, _ = s.reset()
                assert info["autoreset"][i] and rew[i] == 0 and not term[i]
                resets += 1
            else:
                o, r, te, tr, inf = s.step(acts[i])
                assert (r, te, tr) == (rew[i], term[i], trunc[i]), (t, i)
                assert inf["goals_for"] == info["goals_for"][i]
            assert same(o, obs[i, 0]), (t, i)
        ended = term | trunc
    assert resets > 0


def test_vec_env_same_step_autoreset_keeps_the_final_observation():
    vec = VecEnv(3, autoreset_mode="same_step", team_size=1, opponent="scripted",
                 episode="trial", game_cycles=100)
    vec.reset(seed=5)
    seen_final = False
    for _ in range(300):
        obs, rew, term, trunc, info = vec.step(np.full((3, 1, 2), [2, 4]))
        done = term | trunc
        assert not info["autoreset"].any()
        if done.any():
            seen_final = True
            assert np.all(np.isfinite(info["final_obs"][done]))
            assert np.all(np.isnan(info["final_obs"][~done]))
    assert seen_final
    with pytest.raises(ValueError, match="autoreset_mode"):
        VecEnv(1, autoreset_mode="sometimes")


def test_a_rendered_frame_shows_the_pitch_both_teams_and_the_ball():
    env = gym.make("aspl_soccer/Soccer-v0", team_size=5, render_mode="rgb_array",
                   render_size=(400, 300))
    env.reset(seed=1)
    frame = env.render()
    assert frame.shape == (300, 400, 3) and frame.dtype == np.uint8
    px = frame.reshape(-1, 3)

    def count(rgb):
        return int(np.all(px == rgb, axis=1).sum())

    assert count([38, 89, 242]) > 100, "blue robots"
    assert count([250, 217, 26]) > 100, "yellow robots"
    assert count([255, 115, 0]) > 5, "the ball"
    assert count([33, 115, 51]) > px.shape[0] // 2, "the pitch"
    # RecordVideo-style use: frames change as the match plays.
    for _ in range(20):
        env.step(env.action_space.sample())
    assert not np.array_equal(frame, env.render())


def load_example():
    spec = importlib.util.spec_from_file_location(
        "tabular_aspl", HERE.parent / "examples" / "tabular_aspl.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_example_learner_improves_its_frozen_score_against_scripted():
    ex = load_example()
    # Measured (48 evaluation games): -4.42 untrained; after 100k, 200k and 300k steps
    # -2.77, -6.02, -2.96 (16 games: -4.88; -3.44, -5.31, -3.50, and -8.56 after 400k). The
    # example's greedy play swings while it trains (README, "Learning through the API"); this
    # checks the 300k checkpoint on 48 games, where the swing's noise is smaller. Before the
    # simulation's maths went through libm (issue 13) the same run gave -4.12 -> -1.00 at 400k.
    q, n = ex.fresh_table(8)
    before = ex.evaluate(q, n, games=48)
    for k in range(3):
        ex.train(q, n, 100_000, seed=1 + k)
    after = ex.evaluate(q, n, games=48)
    print(f"frozen goal difference per game: {before:+.2f} -> {after:+.2f}")
    assert after >= before + 1.0, (before, after)
    # An untrained table stays where it was: the test can fail.
    q0, n0 = ex.fresh_table(8)
    assert ex.evaluate(q0, n0, games=48) == before
