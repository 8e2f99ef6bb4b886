#!/usr/bin/env python3
"""Whether the course pits a policy enters were felt: each pit's evasion onset before its edge.

    python3 scripts/entry-onsets.py LABEL=EVAL.json [LABEL=EVAL.json ...]

EVAL.json is a `hexapod eval --task mixed --json` file. Per label and per place of the pit in its
course (first obstacle, or a later one), the `onset_before_edge_m` of every entered pit (torso
position along the start heading where the path first strays sideways, before the near edge of
the pit's footprint, ring included; "-" where it never strays) and, over the pits passed with no
entry, how many show no onset and the mean onset of the others. An entered pit with an onset
like the clean ones' was felt in time to start turning: the turn, not the cue, fell short.
"""
import json
import statistics
import sys


def rows(path):
    out = {"first": ([], []), "later": ([], [])}
    for ep in json.load(open(path))["episodes"]:
        for i, rec in enumerate(ep.get("course") or []):
            if rec["kind"] != "pit":
                continue
            entered, clean = out["first" if i == 0 else "later"]
            (entered if rec["pit_entries"] else clean).append(rec.get("onset_before_edge_m"))
    return out


def fmt(v):
    return "-" if v is None else f"{v:.2f}"


def main(argv):
    if not argv:
        sys.exit(__doc__)
    print("| policy | pits | entered: onset before edge [m] | clean: n | clean: no onset | clean: mean onset [m] |")
    print("|---|---|---|---:|---:|---:|")
    for arg in argv:
        label, _, path = arg.partition("=")
        if not path:
            sys.exit(f"argument {arg!r}: want LABEL=EVAL.json")
        for place, (entered, clean) in rows(path).items():
            seen = [v for v in clean if v is not None]
            mean = f"{statistics.mean(seen):.2f}" if seen else "-"
            onsets = ", ".join(fmt(v) for v in entered) or "none"
            print(f"| {label} | {place} | {onsets} | {len(clean)} | {len(clean) - len(seen)} | {mean} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
