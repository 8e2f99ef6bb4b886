#!/usr/bin/env python3
"""The blind-policy comparison table: every controller on every task, from `hexapod eval --json` files.

    python3 scripts/blind-table.py LABEL=DIR [LABEL=DIR ...]

Each DIR holds `<task>.json` for some of walk, avoid-pit, avoid-slope, mixed (as scripts/eval-tasks.sh
writes them). Columns: episodes; walk straight (0.4 ± 0.05 m/s, lateral ≤ 0.25 m, no fall); early veer (walks that leave the start line by the eval's evasion
threshold within their first 0.5 m: a blind prior, since bare ground gives no cue); falls; pit
entries and hill climbs (episodes with any); obstacles passed (every obstacle on `mixed`); clean (passed,
no fall, no entry, no climb); forward speed (mean ± std over episodes); evasion onset before the
obstacle's near edge (mean ± std over the episodes that evade; per obstacle on `mixed`); roll, pitch and
vertical std (means)."""
import json
import statistics
import sys

from blind_episodes import clean, labelled, straight

TASKS = ["walk", "avoid-pit", "avoid-slope", "mixed"]
EARLY_VEER_M = 0.5


def ms(xs, digits):
    xs = [x for x in xs if x is not None]
    if not xs:
        return "—"
    sd = f" ± {statistics.stdev(xs):.{digits}f}" if len(xs) > 1 else ""
    return f"{statistics.mean(xs):.{digits}f}{sd}"


def edge_distance(d, k, e):
    """Onset before the near edge [m] of episode k's obstacle (single-obstacle tasks)."""
    obs = d.get("obstacles") or []
    if k >= len(obs) or e["evasion_onset_m"] is None:
        return None
    o = obs[k]
    r = o.get("rim_radius", o.get("base_radius"))
    return None if r is None else (o["centre"][0] - r) - e["evasion_onset_m"]


def onsets(d, task):
    eps = d["episodes"]
    if task == "mixed":
        return [o["onset_before_edge_m"] for e in eps for o in e.get("course", [])]
    if task == "walk":
        return []
    return [edge_distance(d, k, e) for k, e in enumerate(eps)]


def row(label, task, d):
    e = d["episodes"]
    n = len(e)
    walks = sum(map(straight, e))
    veer = sum(1 for x in e if x["evasion_onset_m"] is not None and x["evasion_onset_m"] < EARLY_VEER_M)
    falls = sum(1 for x in e if x["falls"])
    entries = sum(1 for x in e if int(x["pit_entries"]) > 0)
    climbs = sum(1 for x in e if x["hill_climbed"])
    passed = sum(1 for x in e if x["passed_obstacle"])
    good = sum(map(clean, e))
    obstacle = task != "walk"
    cells = [task, label, str(n), f"{walks}/{n}" if task == "walk" else "—",
             f"{veer}/{n}" if task == "walk" else "—", f"{falls}/{n}",
             f"{entries}/{n}", f"{climbs}/{n}", f"{passed}/{n}" if obstacle else "—",
             f"{good}/{n}" if obstacle else "—", ms([x["mean_speed_mps"] for x in e], 3),
             ms(onsets(d, task), 2) if obstacle else "—",
             f"{statistics.mean(x['roll_std_rad'] for x in e):.3f}",
             f"{statistics.mean(x['pitch_std_rad'] for x in e):.3f}",
             f"{statistics.mean(x['vertical_std_mm'] for x in e):.2f}"]
    return "| " + " | ".join(cells) + " |"


def main(args):
    runs = labelled(args)
    print("| task | controller | episodes | walk straight | early veer | falls | pit entries | hill climbs | passed | clean | "
          "speed [m/s] | onset before edge [m] | roll std [rad] | pitch std [rad] | vertical std [mm] |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for task in TASKS:
        for label, path in runs:
            f = path / f"{task}.json"
            if f.is_file():
                print(row(label, task, json.loads(f.read_text())))


if __name__ == "__main__":
    main(sys.argv[1:])
