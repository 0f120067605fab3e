"""Env-steps per second of the Python API at 5 v 5 (one step = one 100 ms decision cycle for
every controlled robot), against the same matches stepped in Rust alone (the native
reference, measured in the same run), and `aspl-soccer bench` when the command line is on
PATH or in the workspace.

    python -m aspl_soccer.bench [--steps 3000] [--team-size 5]
"""

from __future__ import annotations

import os

# numpy's BLAS threads would compete with the env workers for the cores (the API calls no
# BLAS routine); set before numpy is imported.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import pathlib
import shutil
import subprocess
import time

import numpy as np

import aspl_soccer


def _actions(vec) -> np.ndarray:
    core = vec.core
    shape = (vec.num_envs, core.agents, core.action_width)
    if core.action_space == "raw":
        return np.zeros(shape, dtype=np.float32)
    return np.broadcast_to(np.array([2, 4][: core.action_width] or [0]), shape).astype(np.int64)


def measure(num_envs: int, threads: int, steps: int, team_size: int, python: bool) -> float:
    """Env-steps per second of `num_envs` matches (all robots of blue controlled, against
    scripted) over `steps` steps of each, through `VecEnv.step` or in Rust alone: the best
    of 3 runs (this machine's speed drifts)."""
    return max(_measure(num_envs, threads, steps, team_size, python) for _ in range(3))


def _measure(num_envs: int, threads: int, steps: int, team_size: int, python: bool) -> float:
    vec = aspl_soccer.VecEnv(
        num_envs, threads=threads, team_size=team_size, agents=team_size, opponent="scripted",
        game_cycles=3000,
    )
    vec.reset(seed=1)
    a = np.ascontiguousarray(_actions(vec))
    t0 = time.perf_counter()
    if python:
        for _ in range(steps):
            vec.step(a)
    else:
        vec.core.step_repeat(a, steps)
    return num_envs * steps / (time.perf_counter() - t0)


def measure_single(steps: int, team_size: int) -> float:
    """Env-steps per second of one Gymnasium env (`SoccerEnv`, one robot controlled), the
    best of 3 runs."""
    return max(_measure_single(steps, team_size) for _ in range(3))


def _measure_single(steps: int, team_size: int) -> float:
    import gymnasium as gym

    env = gym.make("aspl_soccer/Soccer-v0", team_size=team_size, opponent="scripted")
    env.reset(seed=1)
    a = np.array([2, 4])
    t0 = time.perf_counter()
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    return steps / (time.perf_counter() - t0)


def native_cli(team_size: int) -> str | None:
    root = pathlib.Path(__file__).resolve().parents[2]
    exe = os.environ.get("ASPL_SOCCER_BIN") or shutil.which("aspl-soccer")
    for p in ("release", "debug"):
        if not exe and (root / "target" / p / "aspl-soccer").exists():
            exe = str(root / "target" / p / "aspl-soccer")
    if not exe:
        return None
    out = subprocess.run(
        [exe, "bench", "--sizes", str(team_size), "--games", "1", "--cycles", "3000",
         "--repeats", "3"],
        capture_output=True, text=True, check=False,
    )
    return f"{exe}:\n{out.stdout.strip()}" if out.returncode == 0 else None


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--steps", type=int, default=3000, help="steps of each env per measurement")
    p.add_argument("--team-size", type=int, default=5)
    p.add_argument("--no-cli", action="store_true", help="skip the command line's bench")
    args = p.parse_args()
    n = args.team_size
    print(f"aspl_soccer {aspl_soccer.__version__}: {n} v {n}, blue's {n} robots controlled "
          "(action_space aspl, features), against scripted; env-steps per second")
    print(f"one SoccerEnv (gymnasium, 1 robot controlled): {measure_single(args.steps, n):9.0f}")
    print(f"{'envs':>5} {'threads':>7} {'VecEnv':>10} {'Rust alone':>11} {'share':>6}")
    for threads in (1, 2):
        for envs in (1, 16, 64):
            steps = max(args.steps // envs, 50) if envs > 1 else args.steps
            py = measure(envs, threads, steps, n, python=True)
            rs = measure(envs, threads, steps, n, python=False)
            print(f"{envs:>5} {threads:>7} {py:>10.0f} {rs:>11.0f} {py / rs:>6.0%}")
    cli = None if args.no_cli else native_cli(n)
    if cli:
        print("the command line's bench (a learning ASPL team against pure Q, one thread):")
        print(cli)


if __name__ == "__main__":
    main()
