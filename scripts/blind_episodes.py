"""What the blind-policy tables count in a `hexapod eval --json` episode, and their LABEL=DIR arguments
(shared by scripts/blind-table.py and scripts/blind-val-table.py)."""
import pathlib
import sys


def trace_path(base, k):
    """The trace file of episode k of `hexapod eval --trace BASE` (k > 0 gets a `_k` suffix)."""
    if k == 0:
        return base
    stem, dot, ext = base.rpartition(".")
    return f"{stem}_{k}.{ext}" if dot else f"{base}_{k}"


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


# a/ + b/: seeds 10⁹ ×10 and 3·10⁹ ×30 per task; c/: 4·10⁹ ×100 (`--wide`); d/: 5·10⁹ ×100
# (`--more`), for candidates the first two leave within one episode of each other.
SEED_SETS = ((["a", "b"], 160), (["c"], 400), (["d"], 400))


def validation_runs(args, doc):
    """[(label, OUT)] of scripts/validate-blind.sh folders from the arguments; None after printing
    `doc` for -h/--help; exits with `doc` when there are none."""
    if args[:1] in (["-h"], ["--help"]):
        print(doc)
        return None
    if not args:
        sys.exit(doc)
    return labelled(args, "OUT")


def seed_sets(runs):
    """[(sets, episodes per task)] of the validation seed sets (a/ + b/, c/) present in every OUT."""
    return [(sets, n) for sets, n in SEED_SETS if all((out / s).is_dir() for _, out in runs for s in sets)]
