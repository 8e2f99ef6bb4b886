#!/usr/bin/env python3
"""How much of the height-rate charge a walk pays is the body's bounce and how much the ground's relief
under the torso point: from `hexapod eval --trace` CSVs.

    hexapod eval --policy P --task walk --episodes N --seed S --json E.json --trace DIR/t.csv
    python3 scripts/height-rate-split.py E.json DIR/t.csv [WEIGHT]

The reward's `height_rate` term charges WEIGHT·ḣ² per control step (default 50, configs/blind.toml),
h = z − ground_z the torso's height above the ground under it. Per episode, after the first second
(the start from rest), the mean per-step charge on ḣ, on ż alone and on the ground's rate under the
torso (d ground_z / dt) alone; then their means over the episodes and the mean speed.
"""
import csv
import json
import statistics
import sys

from blind_episodes import trace_path

SKIP_STEPS = 50


def read_trace(path):
    with open(path) as f:
        head = f.readline()
        dt = float(head.split("dt_s=")[1].split(";")[0])
        rows = list(csv.DictReader(f))
    cols = {c: [float(r[c]) for r in rows] for c in ("z_m", "ground_z_m", "speed_mps")}
    return dt, cols


def charges(dt, cols, weight):
    z, g = cols["z_m"], cols["ground_z_m"]
    steps = range(SKIP_STEPS + 1, len(z))
    if len(steps) == 0:
        return None

    def mean_sq(rate):
        return weight * statistics.fmean(rate(i) ** 2 for i in steps)

    return (
        statistics.fmean(cols["speed_mps"][SKIP_STEPS:]),
        mean_sq(lambda i: ((z[i] - g[i]) - (z[i - 1] - g[i - 1])) / dt),
        mean_sq(lambda i: (z[i] - z[i - 1]) / dt),
        mean_sq(lambda i: (g[i] - g[i - 1]) / dt),
    )


def main(argv):
    if len(argv) not in (2, 3):
        sys.exit(__doc__)
    weight = float(argv[2]) if len(argv) == 3 else 50.0
    n = len(json.load(open(argv[0]))["episodes"])
    per_ep = [c for c in (charges(*read_trace(trace_path(argv[1], k)), weight) for k in range(n)) if c]
    if not per_ep:
        sys.exit("height-rate-split.py: no episode longer than the first second")
    speed, h, z, g = (statistics.fmean(c[i] for c in per_ep) for i in range(4))
    print(f"{len(per_ep)} episodes, mean speed {speed:.3f} m/s; per-step charge at weight {weight:g}: "
          f"height rate {h:.3f}, body z rate alone {z:.3f}, ground under the torso alone {g:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
