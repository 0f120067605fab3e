"""A tabular learner through the Python API, with numpy alone: the paper's idea from
outside the simulator. The rule ε picks each robot's level; the learner picks the offset
and force inside it (``action_space="aspl"``) from a table over the rows of
``observation="state_index"`` (ASPL's own: state · 8 + level), and backs every trial's
choices up with the trial's discounted outcome (every-visit Monte Carlo, as the paper's
equations 4 and 5 do with λ = 1). A choice stands while its row lasts, up to 30 cycles.
It plays a side of ``team_size`` robots against ``scripted`` and reports the frozen greedy
goal difference per game before and after training, on evaluation seeds it never trains on.

By default the table is indexed by the level alone (``row % 8``, ``--state level``): in a
few hundred thousand cycles that is what the data can tell apart (one row of the full
encoding is visited too rarely, and its actions' values stay inside the noise; ``--state
row`` keeps every row, and needs far longer).

    python examples/tabular_aspl.py --steps 400000
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import aspl_soccer

#: The neutral parameters of a level (offset 0, force 3/4): what an untrained table plays
#: (d · 5 + f).
NEUTRAL = 2 * 5 + 3


def matches(num_envs: int, team_size: int, threads: int, **options) -> aspl_soccer.VecEnv:
    """`num_envs` matches of `team_size` a side, all of blue's robots learning here
    (`aspl` actions, `state_index` observations), against `scripted`."""
    return aspl_soccer.VecEnv(
        num_envs,
        threads=threads,
        team_size=team_size,
        agents=team_size,
        opponent="scripted",
        action_space="aspl",
        observation="state_index",
        **options,
    )


def fresh_table(rows: int) -> tuple[np.ndarray, np.ndarray]:
    """Q-values and visit counts, all 0."""
    return np.zeros((rows, 25)), np.zeros((rows, 25), dtype=np.int64)


def index(rows, state: str):
    """The table's row of each observation: the level alone, or ASPL's whole row."""
    return rows % 8 if state == "level" else rows


def greedy(q, n, rows, pessimism=0.5):
    """The best tried action of each row, trusting an estimate by its visits (value −
    pessimism / √visits); a row never tried plays the neutral action."""
    visits = n[rows]
    score = np.where(visits > 0, q[rows] - pessimism / np.sqrt(np.maximum(visits, 1)), -np.inf)
    a = score.argmax(axis=-1)
    return np.where(visits.max(axis=-1) > 0, a, NEUTRAL)


def act(q, n, rows, rng, epsilon):
    """ε-greedy choices for an array of rows: int64 (n, 2) offset and force."""
    a = greedy(q, n, rows)
    explore = rng.random(a.shape) < epsilon
    a = np.where(explore, rng.integers(0, 25, a.shape), a)
    return np.stack([a // 5, a % 5], axis=-1), a


def train(
    q,
    n,
    steps: int,
    team_size: int = 1,
    num_envs: int = 16,
    threads: int = 2,
    seed: int = 1,
    epsilon: float = 0.2,
    hold: int = 30,
    gamma: float = 1.0,
    alpha: float = 0.02,
    game_cycles: int = 3000,
    state: str = "level",
):
    """Trains `q` in place over `steps` steps of `num_envs` matches. A robot's choice
    stands while its row (state and level) lasts, up to `hold` cycles, so that a choice
    lasts long enough to matter (the simulator's own `learning.hold_cycles`)."""
    env = matches(num_envs, team_size, threads, episode="trial", game_cycles=game_cycles)
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed)
    obs = index(obs, state)
    rows = np.full(obs.shape, -1)
    chosen = np.zeros(obs.shape, dtype=np.int64)
    held = np.zeros(obs.shape, dtype=np.int64)
    # Each match's trial so far: (cycle, rows, actions) of every new choice.
    history = [[] for _ in range(num_envs)]
    cycle = np.zeros(num_envs, dtype=np.int64)
    for _ in range(steps // num_envs):
        decide = (obs != rows) | (held >= hold)
        _, fresh = act(q, n, obs, rng, epsilon)
        chosen = np.where(decide, fresh, chosen)
        held = np.where(decide, 1, held + 1)
        rows = obs.copy()
        for i in np.flatnonzero(decide.any(axis=1)):
            m = decide[i]
            history[i].append((cycle[i], obs[i][m], chosen[i][m]))
        obs, rewards, term, trunc, info = env.step(np.stack([chosen // 5, chosen % 5], axis=-1))
        obs = index(obs, state)
        cycle += 1
        for i in np.flatnonzero(term | trunc):
            back_up(q, n, history[i], cycle[i], float(rewards[i]), gamma, alpha)
        # A next-step reset played no action: the next trial starts after it.
        for i in np.flatnonzero(term | trunc | info["autoreset"]):
            history[i] = []
            cycle[i] = 0
            rows[i] = -1
    return q


def back_up(q, n, trial, end, reward, gamma, alpha):
    """Every choice of the trial moves towards the outcome, discounted by the cycles from
    the choice to the trial's end (the step of the first 1/α visits is 1/visits)."""
    for t, rows, actions in trial:
        target = reward * gamma ** (end - 1 - t)
        for r, a in zip(rows, actions):
            n[r, a] += 1
            q[r, a] += max(alpha, 1.0 / n[r, a]) * (target - q[r, a])


def evaluate(
    q, n, games: int = 8, team_size: int = 1, cycles: int = 600, seed: int = 10**6, state="level"
):
    """Frozen greedy goal difference per game against `scripted`, on seeds of its own."""
    env = matches(
        games, team_size, 2, episode="game", game_cycles=cycles, autoreset_mode="disabled"
    )
    obs, _ = env.reset(seed=seed)
    diff = 0
    for _ in range(cycles):
        a = greedy(q, n, index(obs, state))
        obs, rewards, term, trunc, info = env.step(np.stack([a // 5, a % 5], axis=-1))
        diff += int(info["goals_for"].sum()) - int(info["goals_against"].sum())
    return diff / games


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--steps", type=int, default=400_000, help="env steps (decision cycles) in all")
    p.add_argument("--team-size", type=int, default=1)
    p.add_argument("--state", choices=["level", "row"], default="level")
    p.add_argument("--envs", type=int, default=16)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--eval-games", type=int, default=16)
    args = p.parse_args()
    probe = matches(1, args.team_size, 1)
    rows = 8 if args.state == "level" else probe.core.state_count
    q, n = fresh_table(rows)
    kw = dict(games=args.eval_games, team_size=args.team_size, state=args.state)
    print(f"untrained: {evaluate(q, n, **kw):+.2f} goals per game against scripted (frozen, greedy)")
    t0 = time.time()
    chunk = max(args.steps // 4, args.envs)
    for k in range(4):
        train(
            q, n, chunk, args.team_size, args.envs, args.threads, args.seed + k, state=args.state
        )
        print(
            f"after {(k + 1) * chunk:>9} steps ({time.time() - t0:5.1f} s): "
            f"{evaluate(q, n, **kw):+.2f} goals per game"
        )
    if args.state == "level":
        print("greedy choice per level (offset, force):")
        for level, a in zip(probe.core.level_names, greedy(q, n, np.arange(8))):
            print(f"  {level:<15} {divmod(int(a), 5)}")


if __name__ == "__main__":
    main()
