#!/usr/bin/env python3
"""How far aside of its path the robot meets each course pit, and how often it enters it.

    hexapod eval --policy P --task mixed --episodes N --seed S --json DIR/e.json --trace DIR/t.csv
    python3 scripts/course-pit-offsets.py LABEL=DIR [LABEL=DIR ...]

For every pit of every course the offset is |y_torso − y_pit| when the torso first reaches
LOOK_M before the pit's centre along x (the course runs along +x), read from the episode's
trace (`t.csv` for episode 0, `t_<k>.csv` for episode k). One row per DIR: pits entered / met
in each offset band. A pit far aside needs no way round; one in line needs a turn to either
side; one off the path's centre line by about a rim radius is grazed by the legs of one side."""
import csv
import json
import sys

from blind_episodes import labelled

LOOK_M = 0.9
BANDS = [(0.0, 0.15), (0.15, 0.3), (0.3, 0.45), (0.45, float("inf"))]


def track(path):
    """The torso's (x, y) per step of one trace file."""
    with open(path) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return [(float(r["x_m"]), float(r["y_m"])) for r in rows]


def pits_met(run):
    """(offset, entered) of every course pit the torso came within LOOK_M of, over DIR's episodes."""
    episodes = json.loads((run / "e.json").read_text())["episodes"]
    out = []
    for k, episode in enumerate(episodes):
        xy = track(run / ("t.csv" if k == 0 else f"t_{k}.csv"))
        for o in episode["course"]:
            if o["kind"] != "pit":
                continue
            px, py = (float(v) for v in o["centre_m"])
            ys = [y for x, y in xy if x >= px - LOOK_M]
            if ys:
                out.append((abs(ys[0] - py), int(o["pit_entries"]) > 0))
    return out


def band_label(lo, hi):
    return f"≥ {lo} m" if hi == float("inf") else f"{lo}–{hi} m"


def main(args):
    if not args:
        sys.exit(__doc__)
    runs = labelled(args)
    print("| policy | " + " | ".join(band_label(lo, hi) for lo, hi in BANDS) + " |")
    print("|---|" + "---:|" * len(BANDS))
    for label, d in runs:
        try:
            met = pits_met(d)
        except (OSError, ValueError, KeyError, IndexError) as e:
            sys.exit(f"{d}: {e}")
        cells = []
        for lo, hi in BANDS:
            band = [entered for off, entered in met if lo <= off < hi]
            cells.append(f"{sum(band)} / {len(band)}")
        print(f"| {label} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
