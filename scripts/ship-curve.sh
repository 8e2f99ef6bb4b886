#!/usr/bin/env bash
# Keep a run's training curve (episode returns only, plus its config) under policies/curves/.
#   scripts/ship-curve.sh runs/ppo_walk_s1
set -euo pipefail
run="${1:?usage: ship-curve.sh RUN_DIR}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
curves="policies/curves/$(basename "$run")"
mkdir -p "$curves"
cp "$run/config.toml" "$curves/config.toml"
{ head -n 1 "$run/scalars.csv"; grep ',charts/episode_return,' "$run/scalars.csv"; } > "$curves/scalars.csv"
cp "$run/summary.json" "$curves/summary.json" 2>/dev/null || cp "$run/checkpoint.json" "$curves/summary.json"
echo "curve of $run -> $curves"
