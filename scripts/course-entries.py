#!/usr/bin/env python3
"""Where the course pits are entered: by the pit's place in the course and the obstacle before it.

    python3 scripts/course-entries.py LABEL=OUT [LABEL=OUT ...]

OUT is a scripts/validate-blind.sh folder. One table per seed set present in every OUT, as in
scripts/blind-val-table.py: a/ + b/ (seeds 10⁹ ×10 and 3·10⁹ ×30) and c/ (seed 4·10⁹ ×100). Each
cell is "pits entered / pits met" over those episodes, from the per-obstacle `course` records of
`hexapod eval --json` (`kind`, `pit_entries`). A pit counts once however often it is entered. The
columns split the pits by their place (first, second, third obstacle) and the later ones by what
came before them (a pit or a hill): a policy that enters pits after a detour, not first ones,
shows it here. The pits after a hill are split once more by how far aside of the hill's centre
they lie (ASIDE_M across the line): a detour round the hill to the pit's side meets that pit from
its flank."""
import json
import sys

from blind_episodes import seed_sets, validation_runs

ASIDE_M = 0.3
AFTER_HILL = "2nd or 3rd after a hill"
COLUMNS = ["1st", "2nd or 3rd after a pit", AFTER_HILL, f"after a hill, < {ASIDE_M} m aside",
           f"after a hill, ≥ {ASIDE_M} m aside", "all"]


def columns(course, k):
    """The COLUMNS entries the k-th obstacle of `course` counts in."""
    if k == 0:
        return ["1st", "all"]
    before = course[k - 1]
    if before["kind"] == "pit":
        return ["2nd or 3rd after a pit", "all"]
    aside = abs(float(course[k]["centre_m"][1]) - float(before["centre_m"][1]))
    return [AFTER_HILL, COLUMNS[3] if aside < ASIDE_M else COLUMNS[4], "all"]


def count_file(f, counts):
    """Adds the pits of one mixed.json to counts ({column: [entered, met]})."""
    try:
        for episode in json.loads(f.read_text())["episodes"]:
            course = episode["course"]
            for k, o in enumerate(course):
                if o["kind"] != "pit":
                    continue
                entered = int(int(o["pit_entries"]) > 0)
                for c in columns(course, k):
                    counts[c][0] += entered
                    counts[c][1] += 1
    except (OSError, ValueError, KeyError, IndexError, TypeError) as e:
        sys.exit(f"{f}: {e}")


def tally(out, sets):
    """{column: [entered, met]} over the mixed.json of OUT's seed sets."""
    counts = {c: [0, 0] for c in COLUMNS}
    for s in sets:
        count_file(out / s / "mixed.json", counts)
    return counts


def main(args):
    runs = validation_runs(args, __doc__)
    if runs is None:
        return
    groups = seed_sets(runs)
    if not groups:
        sys.exit("no seed set (a/ + b/, or c/) is present in every OUT: " + " ".join(str(o) for _, o in runs))
    for sets, _ in groups:
        print(f"| policy ({' + '.join(sets)}) | " + " | ".join(f"pits entered / met: {c}" for c in COLUMNS) + " |")
        print("|---|" + "---:|" * len(COLUMNS))
        for label, out in runs:
            t = tally(out, sets)
            print(f"| {label} | " + " | ".join(f"{t[c][0]} / {t[c][1]}" for c in COLUMNS) + " |")
        print()


if __name__ == "__main__":
    main(sys.argv[1:])
