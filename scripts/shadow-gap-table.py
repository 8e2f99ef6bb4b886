"""How closely split DAgger students follow their near teacher on their own approach, from
scripts/shadow-gap.sh folders.

    python3 scripts/shadow-gap-table.py LABEL=OUT [LABEL=OUT ...]

OUT holds avoid-pit.gap.json and mixed.gap.json (the `shadow_gap` line that `hexapod eval
--controller handover --shadow` prints). Cells: the mean squared gap per action dimension
between the student's action and the near teacher's (the imitation loss's measure), over the
steps whose obstacle edge lies in the band, both tasks together, then the same over the three
steering entries alone (turn, stride, body height; 0 from files written before they were logged);
steps in brackets.
"""
import json
import sys

from blind_episodes import validation_runs

BANDS = ["over the edge (≤ 0 m)", "0–0.2 m", "0.2–0.4 m", "0.4–0.8 m"]


def gap(path):
    """The shadow_gap object of one eval's stderr; exits naming the file if there is none."""
    for line in reversed(path.read_text().splitlines()):
        if line.startswith("{") and "shadow_gap" in line:
            return json.loads(line)["shadow_gap"]
    sys.exit(f"{path}: no shadow_gap line (run scripts/shadow-gap.sh)")


def main(args):
    runs = validation_runs(args, __doc__)
    if runs is None:
        return
    print("| policy | " + " | ".join(BANDS) + " |")
    print("|---|" + "---:|" * len(BANDS))
    for label, out in runs:
        g = [gap(out / f"{t}.gap.json") for t in ("avoid-pit", "mixed")]
        cells = []
        for k in range(len(BANDS)):
            steps = sum(x["steps"][k] for x in g)
            total = sum(x["sum"][k] for x in g)
            steer = sum(x.get("steer_sum", [0.0] * len(BANDS))[k] for x in g)
            cells.append(f"{total / steps:.3f} / {steer / steps:.3f} ({steps})" if steps else "– (0)")
        print(f"| {label} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
