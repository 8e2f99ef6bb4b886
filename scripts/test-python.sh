#!/usr/bin/env bash
# Python package tests: install the pinned test requirements (python/requirements-test.txt) into
# a virtual environment reused across runs and checkouts on this machine, build and install the
# package from python/ (maturin, through pip), run pytest on python/tests.
#
# The venv lives in ${HEXAPOD_TEST_VENV:-~/.cache/hexapod/venv-test-<hash of the requirements>}:
# PyTorch from PyPI brings several GB of CUDA libraries, so it is installed once per machine and
# requirements change, not once per clone. pytest's own exit code is the script's: any failure,
# and also exit code 5 (no test collected), fails the run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
req=python/requirements-test.txt

py="${PYTHON:-python3}"
if ! "$py" -c 'import sys, venv; sys.exit(sys.version_info < (3, 10))' 2>/dev/null; then
  echo "error: Python >= 3.10 with the venv module is needed (set PYTHON=...; Debian: apt-get install python3-venv)" >&2
  exit 1
fi
hash="$(sha256sum "$req" | cut -c1-12)"
venv="${HEXAPOD_TEST_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/hexapod/venv-test-$hash}"
if [ ! -f "$venv/.installed" ]; then
  echo "Creating the Python test environment in $venv (once per machine; PyTorch is large) ..."
  rm -rf "$venv"
  "$py" -m venv "$venv"
  "$venv/bin/python" -m pip install --quiet --upgrade pip==25.3
  "$venv/bin/python" -m pip install --quiet -r "$req"
  touch "$venv/.installed"
fi

echo "Building and installing python/ (hexapod) ..."
"$venv/bin/python" -m pip install --quiet --no-deps --force-reinstall ./python

# The test comparing the Gymnasium env with `hexapod eval` runs the release binary.
cargo build --release --quiet -p hexapod-cli
export HEXAPOD_BIN="$root/target/release/hexapod"

set +e
"$venv/bin/python" -m pytest python/tests "$@"
status=$?
set -e
if [ "$status" -eq 5 ]; then
  echo "error: pytest collected no test" >&2
fi
exit "$status"
