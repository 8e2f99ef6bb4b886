#!/usr/bin/env bash
# The blind policy's checkpoint-selection protocol on the validation seeds (never the test seed 2·10⁹):
#   scripts/validate-blind.sh OUT POLICY          seed 10⁹ ×10 → OUT/a, 3·10⁹ ×30 → OUT/b (160 episodes)
#   scripts/validate-blind.sh --wide OUT POLICY   seed 4·10⁹ ×100 → OUT/c (400 episodes)
#   scripts/validate-blind.sh --more OUT POLICY   seed 5·10⁹ ×100 → OUT/d (400 episodes), for
#     candidates within one entry or fall episode of each other on the sets above
# per task (walk, avoid-pit, avoid-slope, mixed); table: python3 scripts/blind-val-table.py LABEL=OUT ...
set -euo pipefail
set_flag=""
case "${1:-}" in --wide|--more) set_flag="$1"; shift ;; esac
out="${1:?usage: validate-blind.sh [--wide|--more] OUT POLICY}"
policy="${2:?policy file or folder}"
[ -e "$policy" ] || { echo "validate-blind.sh: no policy at $policy" >&2; exit 2; }
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export TASKS="walk avoid-pit avoid-slope mixed"
case "$set_flag" in
  --wide) "$here/eval-tasks.sh" "$out/c" 4000000000 100 --policy "$policy" ;;
  --more) "$here/eval-tasks.sh" "$out/d" 5000000000 100 --policy "$policy" ;;
  *)
    "$here/eval-tasks.sh" "$out/a" 1000000000 10 --policy "$policy"
    "$here/eval-tasks.sh" "$out/b" 3000000000 30 --policy "$policy"
    ;;
esac
