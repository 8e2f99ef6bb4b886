#!/usr/bin/env python3
"""The blind policy's validation table (the checkpoint-selection view), from scripts/validate-blind.sh folders.

    python3 scripts/blind-val-table.py LABEL=OUT [LABEL=OUT ...]

OUT holds a/ and b/ (seeds 10⁹ ×10 and 3·10⁹ ×30: cells "a + b", of 160 episodes) and/or c/ (seed
4·10⁹ ×100, of 400), each with walk, avoid-pit, avoid-slope and mixed .json from `hexapod eval --json`.
One table per seed set present in every OUT. Columns: straight walks (0.4 ± 0.05 m/s, lateral
≤ 0.25 m, no fall); pits and hills and courses clean (passed, no fall, no entry, no climb); episodes
with a pit entry on avoid-pit and on mixed; episodes with a fall (all tasks); the sum of the four
counts of good episodes. Selection rule of docs/blind.md: fewest entries and falls, then most clean."""
import json
import sys

from blind_episodes import clean, seed_sets, straight, validation_runs

TASKS = ["walk", "avoid-pit", "avoid-slope", "mixed"]
HEAD = ("| policy | walk straight | pit clean | pit entries | hill clean | course clean | course entries "
        "| falls (all tasks) | sum of clean |")


def counts(folder):
    """(walk straight, pit clean, pit entries, hill clean, course clean, course entries, falls) of one seed set."""
    eps = {}
    for t in TASKS:
        f = folder / f"{t}.json"
        try:
            eps[t] = json.loads(f.read_text())["episodes"]
        except (OSError, ValueError, KeyError) as e:
            sys.exit(f"{f}: {e}")
    entries = {t: sum(1 for x in eps[t] if int(x["pit_entries"]) > 0) for t in TASKS}
    return [sum(map(straight, eps["walk"])), sum(map(clean, eps["avoid-pit"])), entries["avoid-pit"],
            sum(map(clean, eps["avoid-slope"])), sum(map(clean, eps["mixed"])), entries["mixed"],
            sum(1 for t in TASKS for x in eps[t] if x["falls"])]


def cells(per_set):
    """Columns joined "a + b" over the seed sets; falls and the sum are totals."""
    cols = [" + ".join(str(c[i]) for c in per_set) for i in range(6)]
    falls = sum(c[6] for c in per_set)
    good = sum(c[i] for c in per_set for i in (0, 1, 3, 4))
    return cols + [str(falls), str(good)]


def main(args):
    runs = validation_runs(args, __doc__)
    if runs is None:
        return
    for sets, total in seed_sets(runs):
        rows = ["| " + " | ".join([label] + cells([counts(p / s) for s in sets])) + " |" for label, p in runs]
        print(HEAD.replace("sum of clean", f"sum of clean (of {total})"))
        print("|---|" + "---:|" * 8)
        print("\n".join(rows) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
