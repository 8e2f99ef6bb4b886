"""Markdown table of `hexapod robustness --json` outputs: one row per perturbation, one column
group per controller. Usage: robustness-table.py LABEL=FILE.json ..."""
import json
import sys


def fmt(v, spec):
    return "–" if v is None else format(v, spec)


def main() -> None:
    runs = [(a.split("=", 1)[0], json.load(open(a.split("=", 1)[1]))) for a in sys.argv[1:]]
    print("| perturbation | m | " + " | ".join(f"{l}: success, falls, speed err [m/s]" for l, _ in runs) + " |")
    print("|---|---|" + "---|" * len(runs))
    for i, r in enumerate(runs[0][1]["rows"]):
        cells = []
        for _, run in runs:
            x = run["rows"][i]
            cells.append(f"{fmt(x['success_rate'], '.0%')}, {x['falls']}, {fmt(x['speed_error_mps'], '.3f')}")
        print(f"| {r['perturbation']} | {r['magnitude']:g} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
