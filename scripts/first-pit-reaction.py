#!/usr/bin/env python3
"""Where the robot reacts to the first pit of each course: from `hexapod eval --trace` CSVs.

    hexapod eval --policy P --task mixed --episodes N --seed S --json E.json --trace DIR/t.csv
    python3 scripts/first-pit-reaction.py E.json DIR/t.csv

Per course whose first obstacle is a pit: the pit centre's offset across the start line [m]
(positive: left), and the torso's position along the start heading, relative to the near edge
of the pit's footprint (ring included; negative: before it), where its speed first falls below
SLOW_MPS after having been above FAST_MPS — the reaction. Then the median reaction of the pits
entered and of those passed clean, and how many entered pits lay on either side.
"""
import csv
import json
import statistics
import sys

from blind_episodes import trace_path

FAST_MPS, SLOW_MPS, LOOK_M = 0.35, 0.30, 0.6


def reaction(rows, edge_x):
    fast = False
    for r in rows:
        v, x = float(r["speed_mps"]), float(r["x_m"]) - edge_x
        fast = fast or v > FAST_MPS
        if fast and v < SLOW_MPS and x > -LOOK_M:
            return x
    return None


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    episodes = json.load(open(argv[0]))["episodes"]
    out = []
    for k, ep in enumerate(episodes):
        rec = (ep.get("course") or [None])[0]
        if not rec or rec["kind"] != "pit":
            continue
        with open(trace_path(argv[1], k)) as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        (cx, cy), r = rec["centre_m"], rec["footprint_radius_m"]
        out.append((bool(rec["pit_entries"]), cy - float(rows[0]["y_m"]), reaction(rows, cx - r)))
    print("| first pit | offset across [m] | reaction before the footprint [m] |")
    print("|---|---:|---:|")
    for entered, off, x in sorted(out, key=lambda t: abs(t[1])):
        print(f"| {'entered' if entered else 'clean'} | {off:+.2f} | {'-' if x is None else f'{x:+.2f}'} |")
    for label, want in (("entered", True), ("clean", False)):
        xs = [x for e, _, x in out if e == want and x is not None]
        med = f"{statistics.median(xs):+.2f}" if xs else "-"
        side = sum(1 for e, off, _ in out if e == want and off < 0)
        print(f"{label}: {sum(1 for e, _, _ in out if e == want)} pits, median reaction {med} m, {side} right of the line")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
