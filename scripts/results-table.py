#!/usr/bin/env python3
"""Print the README's results table from the eval folders `hexapod demo` writes.

    python3 scripts/results-table.py report/evals
Rows "no obstacle (control)" come from report/controls (the avoid policy on obstacle-free perlin ground), when present.
Each cell is the mean over the episodes (± sample std); counts are summed. "evasion onset" is how far along
the start heading the path first leaves the start line (the evaluator's threshold): the paper's "detected at x"."""
import json
import pathlib
import sys

PAPER = {  # shared/facts/jethexa.md, "The paper's published results"
    "walk": {"speed": "≈ 0.4", "lat": "≤ 0.25", "onset": "—", "roll": "0.033", "pitch": "0.031", "vert": "3.24"},
    "avoid-pit": {"speed": "≈ 0.4", "lat": "—", "onset": "≈ 0.22", "roll": "0.025", "pitch": "0.020", "vert": "2.67"},
    "avoid-slope": {"speed": "≈ 0.4", "lat": "—", "onset": "≈ 0.30", "roll": "0.023", "pitch": "0.020",
                    "vert": "3.05"},
}


def cell(s, key, digits=3):
    st = s.get(key, {})
    m, sd = st.get("mean"), st.get("std")
    if m is None:
        return "—"
    return f"{m:.{digits}f}" + (f" ± {sd:.{digits}f}" if sd is not None else "")


def count(s, key):
    st = s.get(key, {})
    return f"{st.get('sum', 0):.0f}/{st.get('n', 0)}"


def main(root):
    print("| task | controller | episodes | speed [m/s] | time to target [s] | max lateral [m] | evasion onset [m] | "
          "roll std [rad] | "
          "pitch std [rad] | vertical std [mm] | falls | pit entries | hill climbed | passed | success |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    controls = pathlib.Path(root).parent / "controls"
    for task in ["walk", "avoid-pit", "avoid-slope", "mixed"]:
        rows = [(pathlib.Path(root) / f"{task}_{c}" / "eval.json", n) for c, n in
                [("blind", "**SAC blind, one policy (shipped)**"),
                 ("policy", "SAC per task (shipped)"), ("tripod", "tripod gait (fast)"),
                 ("reflex", "pit reflex (scripted, brisk steps)")]]
        rows.insert(2, (controls / f"{task}_policy_on_walk" / "eval.json", "SAC per task, no obstacle (control)"))
        for f, name in rows:
            if not f.is_file():
                continue
            e = json.loads(f.read_text())
            s, n = e["summary"], len(e["episodes"])
            onset = "—" if task == "walk" else cell(s, "evasion_onset_m", 2)
            print(f"| {task} | {name} | {n} | {cell(s, 'mean_speed_mps')} | {cell(s, 'time_to_target_s', 2)} | "
                  f"{cell(s, 'lateral_deviation_max_m')} | {onset} | {cell(s, 'roll_std_rad')} | {cell(s, 'pitch_std_rad')} | "
                  f"{cell(s, 'vertical_std_mm', 2)} | {count(s, 'falls')} | {count(s, 'pit_entries')} | "
                  f"{count(s, 'hill_climbed')} | {count(s, 'passed_obstacle')} | {count(s, 'success')} |")
        if task not in PAPER:
            continue
        p = PAPER[task]
        print(f"| {task} | **paper** | — | {p['speed']} | ≈ 0.4 | {p['lat']} | {p['onset']} | {p['roll']} | {p['pitch']} | "
              f"{p['vert']} | 0 | {'0' if task == 'avoid-pit' else '—'} | {'0' if task == 'avoid-slope' else '—'} | — | — |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "report/evals")
