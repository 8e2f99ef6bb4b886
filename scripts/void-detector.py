#!/usr/bin/env python3
"""Can a blind detector tell a front foot that stands on nothing? (docs/experiments/pit.md, EXP-pit-19)

Fits one logistic regression per front leg on proprioception only (servo tracking errors and joint
speeds of the leg, IMU gyro, accelerometer, roll and pitch, the encoder foot height against the
command, over the last 3 control steps, plus the gait phase), labelled by the simulator: the leg is
in stance and its sole is more than 25 mm above the ground. Walking-mode stance steps only.
Training: probe CSVs of seeds 8e9, 9e9 (pit and walk); validation: pit 1e9, 3e9, 4e9, 5e9 and
walk 1e9, 3e9. Prints the share of unsupported stance steps caught at thresholds that fire on a
supported step in 20, 8, 2 and 1 of the 40 bare-ground validation episodes.

  for t in avoid-pit walk; do for s in 1 3 4 5 8 9; do
    cargo run --release -p hexapod-train --example reach_probe -- $t ${s}000000000 20 0 > DIR/$t-$s.csv
  done; done
  python3 scripts/void-detector.py DIR
(walk 4 and 5 are not needed.) Needs numpy (pinned in bench/requirements.txt).
"""
import sys

import numpy as np

COLS = "ep,step,t,leg,phase,z_cmd,z_meas,gap,rim_d,in_pit,roll,pitch,mode,ec,ef,et,vc,vf,vt,gx,gy,gz,ax,ay,az"
C = {c: i for i, c in enumerate(COLS.split(","))}
FEAT = ["ec", "ef", "et", "vc", "vf", "vt", "gx", "gy", "gz", "ax", "ay", "az", "roll", "pitch"]
WINDOW, GAP = 3, 0.025
TRAIN = ["avoid-pit-8", "avoid-pit-9", "walk-8", "walk-9"]
VAL = ["avoid-pit-1", "avoid-pit-3", "avoid-pit-4", "avoid-pit-5", "walk-1", "walk-3"]


def rows(path, leg):
    """Features, labels and episode ids of one leg's walking-mode stance steps."""
    a = np.loadtxt(path, delimiter=",", skiprows=1)
    a = a[a[:, C["leg"]] == leg]
    xs, ys, eps = [], [], []
    for ep in np.unique(a[:, C["ep"]]):
        e = a[a[:, C["ep"]] == ep]
        f = np.stack([e[:, C[c]] for c in FEAT] + [e[:, C["z_meas"]] - e[:, C["z_cmd"]]], 1)
        ph = e[:, C["phase"]]
        for k in range(WINDOW - 1, len(e)):
            if ph[k] < 0.5 or e[k, C["mode"]] != 0:
                continue
            w = 2 * np.pi * ph[k]
            xs.append(np.concatenate([f[k - WINDOW + 1 : k + 1].ravel(), [np.sin(w), np.cos(w), np.sin(2 * w), np.cos(2 * w)]]))
            ys.append(e[k, C["gap"]] > GAP)
            eps.append(ep)
    return np.array(xs), np.array(ys, float), np.array(eps)


def fit(x, y, lam=3.0):
    """L2-regularised logistic regression by Newton's method on standardised features."""
    mu, sd = x.mean(0), x.std(0) + 1e-9
    z = np.c_[(x - mu) / sd, np.ones(len(x))]
    w, reg = np.zeros(z.shape[1]), lam * np.r_[np.ones(z.shape[1] - 1), 0]
    for _ in range(30):
        p = 1 / (1 + np.exp(-z @ w))
        w -= np.linalg.solve((z * (p * (1 - p))[:, None]).T @ z + np.diag(reg), z.T @ (p - y) + reg * w)
    return lambda q: np.c_[(q - mu) / sd, np.ones(len(q))] @ w


def main(d):
    for leg, name in ((0, "front-left"), (3, "front-right")):
        tr = [rows(f"{d}/{k}.csv", leg) for k in TRAIN]
        score = fit(np.concatenate([t[0] for t in tr]), np.concatenate([t[1] for t in tr]))
        va = {k: rows(f"{d}/{k}.csv", leg) for k in VAL}
        pos = np.concatenate([score(x)[y > 0.5] for k, (x, y, _) in va.items() if k.startswith("avoid")])
        bare = []  # per bare-ground episode: the highest score on a supported step
        for k, (x, y, eps) in va.items():
            if k.startswith("walk"):
                s = score(x)
                bare += [s[(eps == ep) & (y < 0.5)].max() for ep in np.unique(eps)]
        bare = np.sort(bare)[::-1]
        print(f"{name}: {len(pos)} unsupported stance steps on the validation pits")
        for n in (20, 8, 2, 1):
            thr = bare[n - 1]
            print(f"  firing in {n:2d}/{len(bare)} bare episodes: catches {(pos >= thr).mean():.0%} of them")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
