"""Shared settings of the reference SAC benchmarks: the paper's networks at batch 256.

Observation 48 = torso [pose 6, v 3, w 3] (12) + legs [theta 18, omega 18] (36); 18 actions.
Actor (Fig. 7): torso->128, legs->128 (ReLU), concat 256 -> 256 (ReLU) -> 36 (mean, log-std).
Critics: (s, a) 66 -> 64 -> 256 -> 256 -> 1 (ReLU), two online + two targets.
"""
import argparse, json, os, time

OBS, ACT, TORSO, BATCH = 48, 18, 12, 256
GAMMA, TAU, LR = 0.99, 0.005, 3e-4
LOG_STD_MIN, LOG_STD_MAX = -5.0, 2.0


def parse_and_pin():
    p = argparse.ArgumentParser()
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--seconds", type=float, default=10.0)
    a = p.parse_args()
    os.sched_setaffinity(0, set(range(a.threads)))
    for v in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ[v] = str(a.threads)
    return a


def timed(step, seconds, warmup=5):
    for _ in range(warmup):
        step()
    t0, n = time.perf_counter(), 0
    while time.perf_counter() - t0 < seconds:
        step()
        n += 1
    return n / (time.perf_counter() - t0)


def report(name, threads, steps_per_s):
    print(json.dumps({"impl": name, "threads": threads, "grad_steps_per_s": steps_per_s}))
