#!/usr/bin/env bash
# Run every test of the workspace (fetches the pinned MuJoCo library first if missing), then the ONNX,
# browser-replay, aarch64 (the robot's computer, under qemu-user) and Python package tests (each
# script installs what it needs, pinned, and reuses it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/fetch-mujoco.sh
cargo test --workspace --release "$@"
scripts/test-onnx.sh
scripts/test-replay.sh
scripts/test-aarch64.sh
scripts/test-python.sh
