#!/usr/bin/env bash
# The main job: build hexapod, run the demo (shipped policies and the tripod baseline),
# write the report, and print where it is.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/fetch-mujoco.sh
cargo run --release -p hexapod-cli -- demo "$@"
