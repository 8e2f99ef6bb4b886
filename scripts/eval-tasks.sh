#!/usr/bin/env bash
# Evaluate one controller on every task, two tasks at a time (one per core), into OUT/<task>.json.
#   scripts/eval-tasks.sh OUT SEED EPISODES CONTROLLER_ARGS...
# e.g. scripts/eval-tasks.sh runs/val/blind 1000000000 50 --policy runs/blind_s1/policy_last.safetensors
#      scripts/eval-tasks.sh runs/val/reflex 1000000000 50 --controller reflex
# TASKS (default "walk avoid-pit avoid-slope", plus mixed where the binary knows it) picks the tasks.
set -euo pipefail
out="${1:?usage: eval-tasks.sh OUT SEED EPISODES CONTROLLER_ARGS...}"
seed="${2:?seed}"
episodes="${3:?episodes}"
shift 3
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/target/release/hexapod"
[ -x "$bin" ] || (cd "$root" && cargo build --release -p hexapod-cli)
tasks="${TASKS:-walk avoid-pit avoid-slope}"
mkdir -p "$out"
pids=()
for task in $tasks; do
  "$bin" eval "$@" --task "$task" --episodes "$episodes" --seed "$seed" --json "$out/$task.json" > /dev/null &
  pids+=($!)
  if [ "${#pids[@]}" -ge 2 ]; then
    wait "${pids[0]}"
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p"; done
echo "wrote $out/{${tasks// /,}}.json"
