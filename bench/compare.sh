#!/usr/bin/env bash
# Side-by-side SAC gradient-step rates on this machine, interleaved rounds:
#   python -m venv .venv && .venv/bin/pip install -r bench/requirements.txt
#   PY=.venv/bin/python bench/compare.sh [SECONDS] [ROUNDS]
# Builds the Rust benchmark example, then runs ROUNDS rounds (default 5); each round runs
# Rust, JAX and PyTorch at 1 and 2 threads, SECONDS each (default 4), one after another, so a
# neighbouring process slows the three alike. Prints each run, then per thread count the
# median and min–max of every rate and of the ratios formed within each round
# (bench/summarize.py).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-python3}
SECS=${1:-4}
ROUNDS=${2:-5}
cargo build --release -q -p hexapod-rl --example bench_learner
BIN=${CARGO_TARGET_DIR:-target}/release/examples/bench_learner
LOG=$(mktemp)
trap 'rm -f "$LOG"' EXIT
for r in $(seq "$ROUNDS"); do
  for t in 1 2; do
    for run in rust jax torch; do
      case $run in
        rust) line=$("$BIN" "$t" "$SECS") ;;
        jax) line=$("$PY" bench/sac_jax.py --threads "$t" --seconds "$SECS" | tail -1) ;;
        torch) line=$("$PY" bench/sac_torch.py --threads "$t" --seconds "$SECS" | tail -1) ;;
      esac
      echo "{\"round\": $r, \"run\": \"$run\", \"result\": $line}" | tee -a "$LOG"
    done
  done
done
"$PY" bench/summarize.py < "$LOG"
