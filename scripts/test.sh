#!/usr/bin/env bash
# Run every test of the workspace (fetches the pinned MuJoCo library first if missing), then the
# Python package's tests (scripts/test-python.sh: a reused venv with the pinned requirements).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/fetch-mujoco.sh
cargo test --workspace --release "$@"
scripts/test-python.sh
