"""Env steps/s through Python against the Rust env's own rate, measured in the same process.

    python python/bench/bench_step.py [--steps 3000] [--repeats 5] [--envs 2] [--threads 2]

Prints one JSON object:
- ``rust_env`` / ``python_env`` / ``gym_make_env``: one env stepped through the same action
  sequence by a Rust loop, by ``HexapodEnv.step``, and by ``gym.make(...)``'s wrapped env
  (Gymnasium's order enforcing and passive checker on top), resetting from ``seed + k`` after
  the k-th episode in every case;
- ``rust_vec_env`` / ``python_vec_env``: ``--envs`` envs on ``--threads`` threads, the Rust
  ``VecEnv`` loop against ``HexapodVectorEnv.step``;
- the ratios (Python over Rust) of the best of ``--repeats`` alternating runs each: interference
  from other processes only ever slows a run, so the best estimates the machine's own speed.

Targets (issue 20): vector env ≥ 0.9×, single env ≥ 0.7× the Rust env's rate.
"""

from __future__ import annotations

import argparse
import json
import platform
import time

import gymnasium as gym
import numpy as np

import hexapod
from hexapod import _native
from hexapod._config import to_json

CONFIG = {"task": "walk"}
SEED = 1


def actions(steps: int) -> np.ndarray:
    """A fixed shuffle of the legs: 0.3·sin(2π·k/25 + j) on joint j at step k."""
    k = np.arange(steps)[:, None]
    j = np.arange(18)[None, :]
    return (0.3 * np.sin(2 * np.pi * k / 25 + j)).astype(np.float32)


def python_env_rate(env: gym.Env, acts: np.ndarray) -> float:
    env.reset(seed=SEED)
    episodes = 0
    t0 = time.perf_counter()
    for a in acts:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            episodes += 1
            env.reset(seed=SEED + episodes)
    return len(acts) / (time.perf_counter() - t0)


def python_vec_rate(envs: hexapod.HexapodVectorEnv, acts: np.ndarray) -> float:
    envs.reset(seed=SEED)
    batches = [np.tile(a, (envs.num_envs, 1)) for a in acts]
    t0 = time.perf_counter()
    for b in batches:
        envs.step(b)
    return len(batches) * envs.num_envs / (time.perf_counter() - t0)


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            return next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        return platform.processor()


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=3000, help="control steps per timed run")
    p.add_argument("--repeats", type=int, default=5, help="alternating runs of each measurement")
    p.add_argument("--envs", type=int, default=2, help="envs of the vector env")
    p.add_argument("--threads", type=int, default=2, help="threads of the vector env")
    args = p.parse_args()
    acts = actions(args.steps)
    cfg = to_json(CONFIG)
    env = hexapod.HexapodEnv(**CONFIG)
    wrapped = gym.make("hexapod/Walk-v0")
    envs = hexapod.HexapodVectorEnv(args.envs, threads=args.threads, **CONFIG)
    runs: dict[str, list[float]] = {
        k: [] for k in ("rust_env", "python_env", "gym_make_env", "rust_vec_env", "python_vec_env")
    }
    for _ in range(args.repeats):
        runs["rust_env"].append(_native.rust_env_rate(cfg, acts, SEED))
        runs["python_env"].append(python_env_rate(env, acts))
        runs["gym_make_env"].append(python_env_rate(wrapped, acts))
        runs["rust_vec_env"].append(_native.rust_vec_env_rate(cfg, args.envs, args.threads, acts, SEED))
        runs["python_vec_env"].append(python_vec_rate(envs, acts))
    best = {k: max(v) for k, v in runs.items()}
    out = {
        "steps_per_run": args.steps,
        "repeats": args.repeats,
        "vec_envs": args.envs,
        "vec_threads": args.threads,
        "cpu": cpu_model(),
        "env_steps_per_s_best": best,
        "ratio_python_env": best["python_env"] / best["rust_env"],
        "ratio_gym_make_env": best["gym_make_env"] / best["rust_env"],
        "ratio_python_vec_env": best["python_vec_env"] / best["rust_vec_env"],
        "runs": runs,
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
