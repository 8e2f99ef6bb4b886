#!/usr/bin/env python3
"""Which way round the pits a policy goes, and which of them it enters, from its traces.

    hexapod eval --policy P --task avoid-pit|mixed --episodes N --seed S \\
        --json DIR/eval.json --trace DIR/t.csv
    python3 scripts/pit-pass-side.py LABEL=DIR [LABEL=DIR ...]

For every pit met (each pit of a course on `mixed`), the pit's lateral offset from the robot's
path 0.8 m before the pit (y of the pit's centre minus the robot's mean y where x lies within
5 cm of that point), and the side on which the robot passes the pit's centre (its mean y where x
lies within 5 cm of the centre's): the short way round is the side the pit is offset away from.
Cells: pits entered / pits met, by offset band and way round; a pit the robot never reaches
(stopped, fallen, turned back) is counted apart."""
import csv
import json
import pathlib
import sys

BANDS = [(0.1, "offset < 0.1 m"), (0.2, "0.1–0.2 m"), (float("inf"), "> 0.2 m")]
APPROACH_M = 0.8
TOL_M = 0.05


def trace_xy(path):
    lines = (line for line in open(path) if not line.startswith("#"))
    rows = list(csv.reader(lines))
    head = rows[0]
    ix, iy = head.index("x_m"), head.index("y_m")
    return [(float(r[ix]), float(r[iy])) for r in rows[1:]]


def mean_y_at(xy, x0):
    ys = [y for x, y in xy if abs(x - x0) < TOL_M]
    return sum(ys) / len(ys) if ys else None


def pits(doc):
    """(episode index, centre, entered) for every pit, from either task's JSON."""
    for k, ep in enumerate(doc["episodes"]):
        if "course" in ep:
            for o in ep["course"]:
                if o["kind"] == "pit":
                    yield k, o["centre_m"], o["pit_entries"] > 0
        else:
            ob = doc["obstacles"][k]
            if ob.get("kind") == "pit":
                yield k, ob["centre"], ep["pit_entries"] > 0


def cell_key(xy, centre):
    cx, cy = centre
    before, at = mean_y_at(xy, cx - APPROACH_M), mean_y_at(xy, cx)
    if before is None or at is None:
        return "never reached"
    off = cy - before
    band = next(name for upper, name in BANDS if abs(off) < upper)
    short = (at < cy) == (off > 0)
    return f"{band}, {'short' if short else 'long'} way"


def table(folder):
    doc = json.loads((folder / "eval.json").read_text())
    cells, traces = {}, {}
    for k, centre, entered in pits(doc):
        name = "t.csv" if k == 0 else f"t_{k}.csv"
        xy = traces.setdefault(k, trace_xy(folder / name))
        key = cell_key(xy, centre)
        n, m = cells.get(key, (0, 0))
        cells[key] = (n + entered, m + 1)
    return cells


def main(args):
    if not args:
        sys.exit(__doc__)
    tables = {}
    for arg in args:
        label, sep, folder = arg.partition("=")
        if not sep:
            sys.exit(f"pit-pass-side.py: expected LABEL=DIR, got {arg!r}")
        path = pathlib.Path(folder)
        if not (path / "eval.json").is_file():
            sys.exit(f"pit-pass-side.py: {path / 'eval.json'} is missing")
        tables[label] = table(path)
    seen = {k for t in tables.values() for k in t}
    order = [f"{name}, {way} way" for _, name in BANDS for way in ("short", "long")] + ["never reached"]
    keys = [k for k in order if k in seen]
    print("| policy | " + " | ".join(keys) + " |")
    print("|---|" + "---:|" * len(keys))
    for label, t in tables.items():
        cells = [f"{t[k][0]} / {t[k][1]}" if k in t else "–" for k in keys]
        print(f"| {label} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
