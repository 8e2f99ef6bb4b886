#!/usr/bin/env python3
"""Print the Fig. 8 table of docs/training.md from the shipped training curves.

    python3 scripts/curves-table.py policies/curves
One row per walk run from scratch (the runs Fig. 8 plots): env steps, gradient steps, wall-clock,
best held-out evaluation return and where, the last 10 training episodes, and the first training
episode with a return of at least 1000."""
import json
import pathlib
import sys
import tomllib


def row(d):
    cfg = tomllib.loads((d / "config.toml").read_text())
    env = cfg.get("env", {})
    if env.get("task", "walk") != "walk" or cfg.get("init_from"):
        return None
    s = json.loads((d / "summary.json").read_text())
    rets = []
    for line in (d / "scalars.csv").read_text().splitlines()[1:]:
        step, _, tag, val = line.split(",")[:4]
        if tag == "charts/episode_return":
            rets.append((int(step), float(val)))
    last = [v for _, v in rets[-10:]]
    first = next((st for st, v in rets if v >= 1000), None)
    reward = env.get("reward", {})
    prior = env.get("gait_prior", {})
    follow = " + terrain following" if prior.get("terrain_follow") else ""
    extra = " + gait prior" + follow if prior.get("enabled") else (
        " + shaping" if any(reward.get(k, 0) > 0 for k in ["action_rate", "power", "vertical_velocity",
                                                           "lateral_velocity"]) else "")
    name = f"{cfg['algo'].upper()}{extra} seed {cfg['seed']} (`{d.name}`)"
    grads = s["updates"]
    if cfg["algo"] == "ppo":  # `updates` counts rollouts; each is epochs × minibatches gradient steps
        grads *= cfg["ppo"]["update_epochs"] * cfg["ppo"]["num_minibatches"]
    last_s = f"{sum(last) / len(last):.0f} ({min(last):.0f}–{max(last):.0f})" if last else "—"
    return (f"| {name} | {s['env_steps']:,} | {grads:,} | {s['wall_s'] / 60:.1f} | "
            f"{s['best_eval_return']:.0f} | {s['best_eval_step']:,} | {last_s} | "
            f"{f'{first:,}' if first is not None else 'never'} |").replace(",", " ")


def main(root):
    print("| run | env steps | gradient steps | wall-clock [min] | best held-out eval return | at step | "
          "last 10 training episodes: mean (min–max) | first training episode ≥ 1000 |")
    print("|---|---:|---:|---:|---:|---:|---|---:|")
    for d in sorted(pathlib.Path(root).iterdir()):
        if (d / "summary.json").is_file() and (r := row(d)):
            print(r)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "policies/curves")
