#!/usr/bin/env bash
# Side-by-side SAC gradient-step rates on this machine, one run:
#   python -m venv .venv && .venv/bin/pip install -r bench/requirements.txt
#   PY=.venv/bin/python bench/compare.sh [SECONDS]
# Builds the Rust benchmark example, then runs Rust, JAX and PyTorch at 1 and 2 threads.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-python3}
SECS=${1:-8}
cargo build --release -q -p hexapod-rl --example bench_learner
BIN=${CARGO_TARGET_DIR:-target}/release/examples/bench_learner
for t in 1 2; do
  "$BIN" "$t" "$SECS"
  "$PY" bench/sac_jax.py --threads "$t" --seconds "$SECS"
  "$PY" bench/sac_torch.py --threads "$t" --seconds "$SECS"
done
