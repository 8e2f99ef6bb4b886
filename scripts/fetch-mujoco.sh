#!/usr/bin/env bash
# Fetch the pinned MuJoCo 3.17.0 shared library from the official PyPI wheel into
# third_party/mujoco/lib (git-ignored). Idempotent: does nothing when the library is
# already there with the right checksum. Nothing is installed system-wide.
set -euo pipefail

MUJOCO_VERSION=3.17.0
WHEEL=mujoco-3.17.0-cp311-cp311-manylinux_2_27_x86_64.manylinux_2_28_x86_64.whl
WHEEL_SHA256=d66928d86a2d1b601bbaa4dc11db50214d17d5301bb8afd84721313b67ff0874
LIB_SHA256=23496b023ee80fb61ab71167e94bc649f9941710fde96b18bb8204fb332523ad

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dest="$root/third_party/mujoco"
lib="$dest/lib/libmujoco.so.$MUJOCO_VERSION"

have_lib() {
  [ -f "$lib" ] && echo "$LIB_SHA256  $lib" | sha256sum --check --status
}

if have_lib && [ -L "$dest/lib/libmujoco.so" ]; then
  echo "MuJoCo $MUJOCO_VERSION already present in $dest/lib"
  exit 0
fi

pip_cmd=""
for cand in pip3 pip "python3 -m pip"; do
  if $cand --version >/dev/null 2>&1; then pip_cmd="$cand"; break; fi
done
if [ -z "$pip_cmd" ]; then
  echo "error: pip is needed to fetch the MuJoCo wheel (install python3-pip)" >&2
  exit 1
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "Fetching mujoco==$MUJOCO_VERSION wheel with pip ..."
# One exact file whatever Python runs pip, so that its checksum is fixed.
$pip_cmd download --quiet --no-deps --only-binary=:all: \
  --python-version 3.11 --platform manylinux_2_28_x86_64 \
  -d "$tmp" "mujoco==$MUJOCO_VERSION"

whl="$tmp/$WHEEL"
if [ ! -f "$whl" ]; then
  echo "error: pip did not produce $WHEEL (got: $(ls "$tmp"))" >&2
  exit 1
fi
echo "$WHEEL_SHA256  $whl" | sha256sum --check --status || {
  echo "error: sha256 of $WHEEL does not match the pinned $WHEEL_SHA256" >&2
  exit 1
}

python3 - "$whl" "$tmp/x" <<'PY'
import sys, zipfile
whl, out = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(whl) as z:
    names = [n for n in z.namelist()
             if n == "mujoco/libmujoco.so.3.17.0" or n.startswith("mujoco/include/")]
    z.extractall(out, members=names)
PY

mkdir -p "$dest/lib" "$dest/include"
cp "$tmp/x/mujoco/libmujoco.so.$MUJOCO_VERSION" "$lib.part"
mv "$lib.part" "$lib"
rm -rf "$dest/include"
cp -r "$tmp/x/mujoco/include" "$dest/include"
ln -sf "libmujoco.so.$MUJOCO_VERSION" "$dest/lib/libmujoco.so"
have_lib || { echo "error: extracted library has the wrong sha256" >&2; exit 1; }
echo "MuJoCo $MUJOCO_VERSION installed in $dest/lib"
