#!/usr/bin/env bash
# Re-create crates/replay/vendor/three-<version>/ from the npm registry and check it against the
# committed copy (stored gzip-compressed). three 0.170.0 is the last release whose build/three.module.min.js is one file
# (0.171 splits it into three.core.js + three.module.js), which the replay page inlines whole.
set -euo pipefail
version=0.170.0
sha_module=08fd7545d13d2c7fb65ab691530a802dafefd638596501854f267d0fb13c39e7
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dest="$root/crates/replay/vendor/three-$version"
command -v npm >/dev/null || { echo "error: npm is needed to fetch three@$version" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && npm pack --silent "three@$version" >/dev/null && tar xzf "three-$version.tgz")
got="$(sha256sum "$tmp/package/build/three.module.min.js" | cut -d' ' -f1)"
if [ "$got" != "$sha_module" ]; then
  echo "error: three@$version build/three.module.min.js has sha256 $got, expected $sha_module" >&2
  exit 1
fi
mkdir -p "$dest"
gzip -9 -n -c "$tmp/package/build/three.module.min.js" > "$dest/three.module.min.js.gz"
cp "$tmp/package/LICENSE" "$dest/"
echo "three@$version in $dest"
