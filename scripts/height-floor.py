#!/usr/bin/env python3
"""The blind floor of the walk's vertical std (docs/experiments.md, session 7).

The evaluator's vertical std is the spread of z - g(torso): the torso's height above the ground
point under it. No foot ever stands under the torso, so a blind robot can know g(torso) only by
estimating it from the ground heights under its feet. This fits linear estimators of g(torso)
from the feet's ground heights (now, and optionally remembered from earlier steps) on one set of
episodes and scores them on another: if the torso followed an estimator exactly, the metric would
be the per-episode detrended std of g(torso) - estimate. The estimators see the ground under all
six feet, swing feet included, so they know more than a robot's encoders tell it: the floor they
give is optimistic.

usage: scripts/height-floor.py FIT_ROWS.csv SCORE_ROWS.csv
(rows from `cargo run --release -p hexapod-train --example height_probe -- POLICY SEED 20 rows`)
"""
import sys

import numpy as np


def load(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    return d["ep"].astype(int), d["t"], d["gc"], np.stack([d[f"g{i}"] for i in range(6)], axis=1)


def features(ep, g, lags):
    """Feet ground heights now and `lags` steps earlier (the same episode's first row before that)."""
    cols = [np.ones(len(ep))]
    for lag in lags:
        idx = np.arange(len(ep)) - lag
        first = np.searchsorted(ep, ep, side="left")
        idx = np.maximum(idx, first)
        cols.extend(g[idx].T)
    return np.stack(cols, axis=1)


def detrended_std(t, v):
    a = np.polyfit(t, v, 1)
    return np.sqrt(np.mean((v - np.polyval(a, t)) ** 2))


def floor(ep, t, resid):
    return np.mean([detrended_std(t[ep == k], resid[ep == k]) for k in np.unique(ep)]) * 1000


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    fit, score = load(sys.argv[1]), load(sys.argv[2])
    ep, t, gc, g = score
    print(f"ground under the torso alone (a body at a fixed world height): {floor(ep, t, gc):.2f} mm")
    print(f"mean of the six feet's ground: {floor(ep, t, gc - g.mean(axis=1)):.2f} mm")
    for name, lags in [("six feet now", [0]), ("six feet now and 0.1-0.5 s ago", [0, 5, 10, 15, 20, 25]),
                       ("six feet, every step of the last 1 s", list(range(0, 50, 2)))]:
        X = features(fit[0], fit[3], lags)
        coef, *_ = np.linalg.lstsq(X, fit[2], rcond=None)
        resid = gc - features(ep, g, lags) @ coef
        print(f"best linear estimate from {name}: {floor(ep, t, resid):.2f} mm")


if __name__ == "__main__":
    main()
