#!/usr/bin/env python3
"""Course outcomes of `hexapod eval --task mixed --json` files, one row per file.

    python3 scripts/course-table.py LABEL=FILE [LABEL=FILE ...]

Columns: courses clean (every obstacle passed, no fall, no entry, no climb); courses with a pit
entry; course pits entered of those met (a pit counts once however often it is entered); courses
not passed (an obstacle not passed within the episode); courses with a fall; courses with a hill
climbed; and the file's `terrain_overrides` (`hexapod eval --terrain-set`: a row with any is a
diagnostic, not a figure of the task)."""
import json
import sys

from blind_episodes import clean, labelled

HEAD = ("| policy | terrain overrides | courses clean | with an entry | pits entered / met | not passed "
        "| falls | climbs |")


def row(label, path):
    """The table row of one eval file; exits naming an unreadable one."""
    try:
        d = json.loads(path.read_text())
        eps = d["episodes"]
        pits = [o for x in eps for o in x["course"] if o["kind"] == "pit"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        sys.exit(f"{path}: {e} (want a `hexapod eval --task mixed --json` file)")
    entered = sum(1 for o in pits if int(o["pit_entries"]) > 0)
    cells = [
        f"{sum(map(clean, eps))} of {len(eps)}",
        sum(1 for x in eps if int(x["pit_entries"]) > 0),
        f"{entered} / {len(pits)}",
        sum(1 for x in eps if not x["passed_obstacle"]),
        sum(1 for x in eps if x["falls"]),
        sum(1 for x in eps if x["hill_climbed"]),
    ]
    overrides = ", ".join(f"`{o}`" for o in d.get("terrain_overrides", [])) or "none"
    return f"| {label} | {overrides} | " + " | ".join(map(str, cells)) + " |"


def main(args):
    if args[:1] in (["-h"], ["--help"]) or not args:
        print(__doc__)
        return 0 if args else 2
    print(HEAD)
    print("|---|---|" + "---:|" * 6)
    for label, path in labelled(args, "FILE"):
        print(row(label, path))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
