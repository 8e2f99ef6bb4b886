#!/usr/bin/env python3
"""The blind floor of the walk's vertical std (docs/experiments/walk.md, EXP-walk-06).

The evaluator's vertical std is the spread of z - g(torso): the torso's height above the ground
point under it. No foot ever stands under the torso, so a blind robot can know g(torso) only by
estimating it from the ground heights under its feet. This fits linear estimators of g(torso)
from the feet's ground heights (now, and optionally remembered from earlier steps) on one set of
episodes and scores them on another: if the torso followed an estimator exactly, the metric would
be the per-episode detrended std of g(torso) - estimate. The estimators see the ground under all
six feet, swing feet included, so they know more than a robot's encoders tell it: the floor they
give is optimistic. The last two lines score the estimator that terrain following uses
(remembered footholds interpolated along the path, sides weighted by 1/lateral distance), on the
second file only (it fits nothing).

usage: scripts/height-floor.py FIT_ROWS.csv SCORE_ROWS.csv
(rows from `cargo run --release -p hexapod-train --example height_probe -- POLICY SEED 20 rows`)
"""
import sys

import numpy as np


def load(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    return d["ep"].astype(int), d["t"], d["gc"], np.stack([d[f"g{i}"] for i in range(6)], axis=1)


def side_estimate(pts, x):
    """Ground at `x` along the path on one side: the line through the nearest foothold behind and ahead."""
    behind, ahead = pts[pts[:, 0] < x], pts[pts[:, 0] >= x]
    if len(behind) and len(ahead):
        b, a = behind[np.argmax(behind[:, 0])], ahead[np.argmin(ahead[:, 0])]
        return b[2] + (a[2] - b[2]) * (x - b[0]) / (a[0] - b[0]), 0.5 * (a[1] + b[1])
    p = behind if len(behind) else ahead
    i = np.argmin(np.abs(p[:, 0] - x))
    return p[i, 2], p[i, 1]


def interpolation_floor(path, legs):
    """Error of the foothold interpolation of crates/gait/src/terrain_follow.rs from `legs`' footholds.

    A foot stands when it moved < 1.5 mm since the last step; the walk runs along +x.
    """
    d = np.genfromtxt(path, delimiter=",", names=True)
    ep, out = d["ep"].astype(int), []
    for k in np.unique(ep):
        r = d[ep == k]
        f = np.stack([np.stack([r[f"fx{i}"], r[f"fy{i}"], r[f"g{i}"]], axis=1) for i in range(6)], axis=1)
        moved = np.r_[np.zeros((1, 6)), np.hypot(*np.diff(f[:, :, :2], axis=0).transpose(2, 0, 1))]
        mem, cur, est = [], [None] * 6, np.zeros(len(r))
        for s in range(len(r)):
            for leg in legs:
                if moved[s, leg] < 0.0015:
                    cur[leg] = (*f[s, leg], leg)
                elif cur[leg] is not None:
                    mem.append(cur[leg])
                    cur[leg] = None
            pts = np.array(mem + [c for c in cur if c is not None]).reshape(-1, 4)
            vals, w = [], []
            for left in (True, False):
                side = pts[(pts[:, 3] < 3) == left]
                if len(side):
                    z, y = side_estimate(side, r["x"][s])
                    vals.append(z)
                    w.append(1 / max(abs(y - r["y"][s]), 0.05))
            est[s] = np.average(vals, weights=w) if vals else f[s, :, 2].mean()
        out.append(detrended_std(r["t"], r["gc"] - est))
    return 1000 * np.mean(out)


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
    for name, legs in [("all six legs", range(6)), ("the corner legs", [0, 2, 3, 5])]:
        print(f"foothold interpolation from {name}: {interpolation_floor(sys.argv[2], list(legs)):.2f} mm")


if __name__ == "__main__":
    main()
