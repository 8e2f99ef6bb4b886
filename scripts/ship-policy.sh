#!/usr/bin/env bash
# Ship a trained policy: copy a run's best policy into policies/<task>/, evaluate it on 20
# held-out terrain seeds (seed 2000000000, never used in training), and keep the run's
# training curve (episode returns only) under policies/curves/<run>/. POLICY picks another of
# the run's policy files (e.g. policy_last.safetensors of a run stopped at the chosen step).
# TASK `blind` ships the one policy for every terrain into policies/blind/ and evaluates it on
# 200 episodes of each task it serves (eval_<task>.json, the README's test table).
#   scripts/ship-policy.sh runs/sac_walk_s1 walk [POLICY]
#   scripts/ship-policy.sh runs/b18 blind policy_last.safetensors
set -euo pipefail
run="${1:?usage: ship-policy.sh RUN_DIR TASK}"
task="${2:?usage: ship-policy.sh RUN_DIR TASK}"
policy="${3:-policy_best.safetensors}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bin=target/release/hexapod
[ -x "$bin" ] || cargo build --release -p hexapod-cli
[ -f "$run/$policy" ] || { echo "error: $run has no $policy" >&2; exit 1; }
dest="policies/$task"
mkdir -p "$dest"
cp "$run/$policy" "$dest/policy.safetensors.part"
mv "$dest/policy.safetensors.part" "$dest/policy.safetensors"
cp "$run/config.toml" "$dest/train_config.toml"
# train_summary.json describes the whole run; this names the file that was shipped. A re-ship of
# the same run and file keeps the existing note (it may also say how the checkpoint was chosen).
from="$dest/shipped_from.json"
if ! { [ -f "$from" ] && grep -q "\"run\": \"$run\"" "$from" && grep -q "\"policy_file\": \"$policy" "$from"; }; then
  printf '{\n  "run": "%s",\n  "policy_file": "%s"\n}\n' "$run" "$policy" > "$from"
fi
cp "$run/summary.json" "$dest/train_summary.json" 2>/dev/null || cp "$run/checkpoint.json" "$dest/train_summary.json"
if [ "$task" = blind ]; then
  tasks="walk avoid-pit avoid-slope mixed"
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  TASKS="$tasks" scripts/eval-tasks.sh "$tmp" 2000000000 200 --policy "$dest" > /dev/null
  for t in $tasks; do mv "$tmp/$t.json" "$dest/eval_$t.json"; done
  evals="$dest/eval_<task>.json"
else
  "$bin" eval --policy "$dest" --task "$task" --episodes 20 --seed 2000000000 --json "$dest/eval.json" > /dev/null
  evals="$dest/eval.json"
fi
scripts/ship-curve.sh "$run"
echo "shipped $run -> $dest (eval: $evals)"
