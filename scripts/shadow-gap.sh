#!/usr/bin/env bash
# How closely a split DAgger student follows its near teacher on its own approach to obstacles:
#   scripts/shadow-gap.sh OUT STUDENT [NEAR] [SEED] [EPISODES]
# runs `hexapod eval --controller handover --shadow` (the student drives everywhere; within
# 0.8 m of an obstacle's edge the near teacher's action is computed and compared) on avoid-pit
# and mixed, NEAR default policies/archive/blind-b18 (the near teacher of EXP-blind-30 to -37), SEED default 4·10⁹ (the wide validation set), EPISODES
# default 100; writes OUT/<task>.json (the eval) and OUT/<task>.gap.json (mean squared gap per
# action dimension by distance band). Table: python3 scripts/shadow-gap-table.py LABEL=OUT ...
set -euo pipefail
out="${1:?usage: shadow-gap.sh OUT STUDENT [NEAR] [SEED] [EPISODES]}"
student="${2:?student policy file or folder}"
near="${3:-policies/archive/blind-b18}"
seed="${4:-4000000000}"
episodes="${5:-100}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/target/release/hexapod"
[ -x "$bin" ] || (cd "$root" && cargo build --release -p hexapod-cli)
mkdir -p "$out"
for task in avoid-pit mixed; do
  "$bin" eval --controller handover --shadow --policy "$student" --handover-to "$near" \
    --task "$task" --episodes "$episodes" --seed "$seed" --json "$out/$task.json" \
    > /dev/null 2> "$out/$task.gap.json" &
done
wait
echo "wrote $out/{avoid-pit,mixed}.gap.json"
