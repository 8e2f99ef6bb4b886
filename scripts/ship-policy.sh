#!/usr/bin/env bash
# Ship a trained policy: copy a run's best policy into policies/<task>/, evaluate it on 20
# held-out terrain seeds (seed 2000000000, never used in training), and keep the run's
# training curve (episode returns only) under policies/curves/<run>/. POLICY picks another of
# the run's policy files (e.g. policy_last.safetensors of a run stopped at the chosen step).
#   scripts/ship-policy.sh runs/sac_walk_s1 walk [POLICY]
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
# train_summary.json describes the whole run; this names the file that was shipped.
printf '{\n  "run": "%s",\n  "policy_file": "%s"\n}\n' "$run" "$policy" > "$dest/shipped_from.json"
cp "$run/summary.json" "$dest/train_summary.json" 2>/dev/null || cp "$run/checkpoint.json" "$dest/train_summary.json"
"$bin" eval --policy "$dest" --task "$task" --episodes 20 --seed 2000000000 --json "$dest/eval.json" > /dev/null
scripts/ship-curve.sh "$run"
echo "shipped $run -> $dest (eval: $dest/eval.json)"
