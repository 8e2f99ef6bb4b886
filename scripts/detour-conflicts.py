#!/usr/bin/env python3
"""How often the reward's way round (`velocity = "detour"`) points into another felt obstacle on a course.

    python3 scripts/detour-conflicts.py LABEL=DIR [LABEL=DIR ...]

DIR is a `hexapod eval --task mixed --out-dir DIR` folder (eval.json and one trace per episode). Along each
episode's path the script recomputes the heading reference of crates/env/src/detour.rs with the default
`[env.detour]` geometry (notice 0.3 m, clearance 0.2 m) from the course records' `centre_m` and
`footprint_radius_m`: the nearest rule (`clear_felt = false`, the recipe) and `clear_felt`. A step is a
conflict where the nearest rule's reference ray, as far as the goal, crosses the grown disc of a felt obstacle
other than the one it goes round. Per label: steps deflected, conflict steps, episodes with a conflict, and
how those episodes split by a pit entered; then one row per pit entered: the pit's bearing from the torso's
heading when it is first felt, the torso's yaw and its distance outside the footprint when a foot first
crosses the rim (footprint radius less the course's 0.15-m approach ring), and the time in between. The goal is 6 m along the start heading from the first trace row
(the env's reset pose, one step earlier, differs by about a millimetre)."""
import csv
import json
import math
import pathlib

from blind_episodes import labelled

NOTICE_M, CLEARANCE_M, GOAL_M, APPROACH_M, DT_S = 0.3, 0.2, 6.0, 0.15, 0.02


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def felt(pos, discs):
    """[(centre, d, alpha, grown)] of the discs the body can have felt from pos."""
    out = []
    for c, r in discs:
        dx, dy = c[0] - pos[0], c[1] - pos[1]
        d = math.hypot(dx, dy)
        if d < r + NOTICE_M:
            out.append((c, d, math.atan2(dy, dx), r + CLEARANCE_M))
    return out


def blocked(pos, bearing, length, f):
    """Whether the ray from pos at bearing, `length` long, passes within f's grown disc ahead."""
    dx, dy = f[0][0] - pos[0], f[0][1] - pos[1]
    ux, uy = math.cos(bearing), math.sin(bearing)
    along, across = dx * ux + dy * uy, abs(dx * uy - dy * ux)
    return 0 < along < length + f[3] and across < f[3]


def half(f):
    return math.asin(f[3] / f[1]) if f[1] > f[3] else math.pi / 2


def tangent(f, bearing):
    left, right = f[2] + half(f), f[2] - half(f)
    return left if abs(wrap(left - bearing)) <= abs(wrap(right - bearing)) else right


def nearest_rule(pos, goal, fs):
    """(heading, index of the disc gone round or None): detour.rs's default rule."""
    g = math.atan2(goal[1] - pos[1], goal[0] - pos[0])
    length = math.hypot(goal[0] - pos[0], goal[1] - pos[1])
    block = [i for i, f in enumerate(fs) if blocked(pos, g, length, f)]
    if not block:
        return g, None
    i = min(block, key=lambda j: fs[j][1])
    return tangent(fs[i], g), i


def read_trace(path):
    """(start yaw, rows as dicts of floats) of one trace CSV."""
    with open(path) as fh:
        yaw0 = float(next(fh).split("start_yaw_rad=")[1].split(";")[0])
        return yaw0, [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]


def discs_of(course, path):
    discs = [(o["centre_m"], float(o.get("footprint_radius_m", 0))) for o in course]
    if not all(r > 0 for _, r in discs):
        raise SystemExit(f"{path}: course records without footprint_radius_m: re-run hexapod eval")
    return discs


def episode_counts(yaw0, trace, discs):
    """(deflected steps, conflict steps) along one episode."""
    rows = [(r["x_m"], r["y_m"]) for r in trace]
    goal = (rows[0][0] + GOAL_M * math.cos(yaw0), rows[0][1] + GOAL_M * math.sin(yaw0))
    deflected = conflicts = 0
    for pos in rows:
        fs = felt(pos, discs)
        heading, own = nearest_rule(pos, goal, fs)
        if own is None:
            continue
        deflected += 1
        length = math.hypot(goal[0] - pos[0], goal[1] - pos[1])
        conflicts += any(j != own and blocked(pos, heading, length, f) for j, f in enumerate(fs))
    return deflected, conflicts


def entry_row(yaw0, trace, centre, radius):
    """(bearing off the heading when felt, yaw at entry, torso outside the footprint at entry, s felt→entry)."""
    felt_at = entry_at = None
    for j, r in enumerate(trace):
        dx, dy = centre[0] - r["x_m"], centre[1] - r["y_m"]
        if felt_at is None and math.hypot(dx, dy) < radius + NOTICE_M:
            felt_at = (j, wrap(math.atan2(dy, dx) - r["yaw_rad"]))
        feet = [(r[f"foot{q}_x_m"], r[f"foot{q}_y_m"]) for q in range(6)]
        if min(math.hypot(x - centre[0], y - centre[1]) for x, y in feet) < radius - APPROACH_M:
            entry_at = (j, wrap(r["yaw_rad"] - yaw0), math.hypot(dx, dy) - radius)
            break
    if felt_at is None or entry_at is None:
        return None
    return felt_at[1], entry_at[1], entry_at[2], (entry_at[0] - felt_at[0]) * DT_S


def main(argv):
    entries = []
    print("| eval | episodes | closest footprints, edge to edge [m] | deflected steps | conflict steps | episodes "
          "with a conflict | of those with a pit entered | episodes with a pit entered |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for label, d in labelled(argv):
        episodes = json.loads((d / "eval.json").read_text())["episodes"]
        tot_def = tot_con = with_con = con_entry = entry = 0
        gap = math.inf
        for k, e in enumerate(episodes):
            trace = d / ("trace.csv" if k == 0 else f"trace_{k}.csv")
            yaw0, rows = read_trace(trace)
            discs = discs_of(e["course"], trace)
            dfl, con = episode_counts(yaw0, rows, discs)
            gap = min([gap] + [math.dist(a, b) - ra - rb for i, (a, ra) in enumerate(discs) for b, rb in discs[i + 1:]])
            for i, o in enumerate(e["course"]):
                if o["kind"] == "pit" and int(o["pit_entries"]):
                    before = e["course"][i - 1]["kind"] if i else "start"
                    entries.append((label, k, i + 1, before, entry_row(yaw0, rows, *discs[i])))
            tot_def, tot_con = tot_def + dfl, tot_con + con
            entered = int(e["pit_entries"]) > 0
            with_con += con > 0
            con_entry += con > 0 and entered
            entry += entered
        print(f"| {label} | {len(episodes)} | {gap:.2f} | {tot_def} | {tot_con} | {with_con} | {con_entry} | {entry} |")
    print("\n| eval | episode | pit (place, after) | bearing off the heading when felt [rad] | yaw at entry [rad] "
          "| torso outside the footprint at entry [m] | felt → entry [s] |")
    print("|---|---:|---|---:|---:|---:|---:|")
    for label, k, place, before, row in entries:
        cells = " | ".join(f"{v:+.2f}" for v in row) if row else "— | — | — | —"
        print(f"| {label} | {k} | {place}, after {before} | {cells} |")


if __name__ == "__main__":
    import sys

    main(sys.argv[1:])
