#!/usr/bin/env bash
# ONNX export check: every shipped policy exported with `hexapod export --format onnx`, run by
# onnxruntime (pinned in scripts/onnx-requirements.txt, installed once into the git-ignored
# .venv-onnx) on 1000 random observations and one whole evaluation episode; the largest
# |action difference| against the Rust forward pass must be <= 1e-5. A history policy (memory
# in, memory out), trained here for a few hundred steps from configs/blind.toml, is checked the
# same way over step sequences with resets.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
venv="$root/.venv-onnx"
req="$root/scripts/onnx-requirements.txt"
if ! "$venv/bin/python" -c 'import onnxruntime, numpy' 2>/dev/null \
    || ! cmp -s "$req" "$venv/requirements.txt"; then
    python3 -m venv "$venv" || { echo "error: python3 -m venv failed (Debian: apt-get install python3-venv)" >&2; exit 1; }
    "$venv/bin/pip" install --quiet -r "$req" \
        || { echo "error: pip could not install $req (needs PyPI)" >&2; exit 1; }
    cp "$req" "$venv/requirements.txt"
fi
cargo build --release -p hexapod-cli --quiet
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail=0
for dir in policies/walk policies/avoid-pit policies/avoid-slope; do
    name="$(basename "$dir")"
    target/release/hexapod export --policy "$dir" --format onnx --out "$out/$name.onnx" \
        --reference "$out/$name" > /dev/null
    "$venv/bin/python" scripts/onnx_check.py "$out/$name.onnx" "$out/$name" || fail=1
done
# The blind actor's shapes (25-frame window, temporal convolution), weights barely trained.
target/release/hexapod train --config configs/blind.toml --out "$out/blind-run" \
    --set total_steps=300 --set sac.replay.learning_starts=200 --set sac.replay.buffer_size=1000 \
    --set env.episode_seconds=4 > /dev/null
target/release/hexapod export --policy "$out/blind-run" --format onnx --out "$out/blind.onnx" \
    --reference "$out/blind" > /dev/null
"$venv/bin/python" scripts/onnx_check.py "$out/blind.onnx" "$out/blind" || fail=1
if [ "$fail" -ne 0 ]; then
    echo "onnx check: FAILED" >&2
    exit 1
fi
echo "onnx check: ok (3 shipped policies, 1 history policy)"
