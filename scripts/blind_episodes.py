"""What the blind-policy tables count in a `hexapod eval --json` episode, and their LABEL=DIR arguments
(shared by scripts/blind-table.py and scripts/blind-val-table.py)."""
import pathlib
import sys


def straight(x):
    """A straight walk at the target: 0.4 ± 0.05 m/s, lateral ≤ 0.25 m, no fall."""
    return abs(x["mean_speed_mps"] - 0.4) <= 0.05 and x["lateral_deviation_max_m"] <= 0.25 and not x["falls"]


def clean(x):
    """Obstacle passed with no fall, no pit entry and no climb."""
    return bool(x["passed_obstacle"]) and not x["falls"] and not int(x["pit_entries"]) and not x["hill_climbed"]


def labelled(args, what="DIR"):
    """[(label, path)] from LABEL=PATH arguments; exits naming a malformed one."""
    runs = []
    for a in args:
        label, _, path = a.partition("=")
        if not path:
            sys.exit(f"argument {a!r}: want LABEL={what}")
        runs.append((label, pathlib.Path(path)))
    return runs
