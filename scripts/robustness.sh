#!/usr/bin/env bash
# Robustness tables and figure of every shipped policy and the tripod gait: `hexapod robustness` at the
# deploy magnitude (1), EPISODES per cell (default 10) on the test seed, into OUT (default
# report/robustness): <label>.json, table.md (scripts/robustness-table.py) and robustness.png/.svg.
#   scripts/robustness.sh [OUT] [EPISODES]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/report/robustness}"
episodes="${2:-10}"
bin="$root/target/release/hexapod"
[ -x "$bin" ] || (cd "$root" && cargo build --release -p hexapod-cli)
mkdir -p "$out"
run() { # label, task, controller args...
  local label="$1" task="$2"
  shift 2
  [ -f "$out/$label.json" ] || "$bin" robustness "$@" --task "$task" --episodes "$episodes" --magnitudes 1 \
    --out "$out/$label.json" > /dev/null
}
run tripod-walk walk --controller tripod
run walk-walk walk --policy "$root/policies/walk"
run blind-walk walk --policy "$root/policies/blind"
run pit-pit avoid-pit --policy "$root/policies/avoid-pit"
run blind-pit avoid-pit --policy "$root/policies/blind"
run slope-slope avoid-slope --policy "$root/policies/avoid-slope"
run blind-slope avoid-slope --policy "$root/policies/blind"
labels=(tripod-walk walk-walk blind-walk pit-pit blind-pit slope-slope blind-slope)
args=()
for l in "${labels[@]}"; do args+=("$l=$out/$l.json"); done
python3 "$root/scripts/robustness-table.py" "${args[@]}" > "$out/table.md"
"$bin" robustness-figure --out "$out" --title "Success at the deploy magnitude, $episodes episodes per bar" "${args[@]}"
