#!/usr/bin/env python3
"""Does the evasion follow the obstacle? Per episode of an eval JSON (`hexapod eval --json F`), the
obstacle's near edge along the start heading (centre x − footprint radius) against the evasion onset,
and their correlation over the episodes. A fixed manoeuvre gives an onset that ignores the edge.

    python3 scripts/onset-vs-obstacle.py eval.json"""
import json
import statistics
import sys


def main(path):
    d = json.load(open(path))
    if not d.get("obstacles"):
        sys.exit(f"error: {path} has no `obstacles` (written by an older hexapod, or a walk eval)")
    pairs = []
    for k, (e, o) in enumerate(zip(d["episodes"], d["obstacles"])):
        r = o.get("rim_radius", o.get("base_radius"))
        if r is None:
            continue
        edge, onset = o["centre"][0] - r, e["evasion_onset_m"]
        print(f"episode {k:2}: centre y {o['centre'][1]:+.2f} m, near edge x {edge:.2f} m, onset "
              f"{'—' if onset is None else f'{onset:.2f} m'}, success {e['success']}")
        if onset is not None:
            pairs.append((edge, onset))
    if len(pairs) > 2:
        xs, ys = zip(*pairs)
        diff = [y - x for x, y in pairs]
        print(f"correlation(onset, near edge) = {statistics.correlation(xs, ys):.2f} over {len(pairs)} episodes; "
              f"onset − edge = {statistics.mean(diff):+.2f} ± {statistics.stdev(diff):.2f} m")
    # The eval's own figure (start frame, the rule of the course records), where the file has it.
    before = [e["onset_before_edge_m"] for e in d["episodes"] if e.get("onset_before_edge_m") is not None]
    if len(before) > 1:
        print(f"onset_before_edge_m = {statistics.mean(before):.2f} ± {statistics.stdev(before):.2f} m "
              f"over {len(before)} episodes")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "policies/avoid-slope/eval.json")
