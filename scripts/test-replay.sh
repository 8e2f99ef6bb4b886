#!/usr/bin/env bash
# The replay page in a real browser: headless Chromium (Debian package, installed with apt-get
# when missing and run as root) driven through puppeteer-core (npm, pinned, installed into
# target/replay-test/). Writes eval folders for the shipped avoid-pit policy and the tripod gait,
# a replay of both, and checks it (crates/replay/browser-test/check.cjs); then proves the check
# fails on broken pages: a blank canvas, a network request, a console error.
#
#   scripts/test-replay.sh            run the check
#   scripts/test-replay.sh --figure   also regenerate docs/figures/replay.png (the README's screenshot)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
PUPPETEER_VERSION=24.40.0
work="$root/target/replay-test"
figure=0
[ "${1:-}" = "--figure" ] && figure=1

die() { echo "test-replay: error: $*" >&2; exit 1; }

# shellcheck source=apt-install.sh
source "$root/scripts/apt-install.sh"

command -v chromium >/dev/null || apt_install chromium
command -v chromium >/dev/null || die "chromium is still missing after installing it"
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then apt_install nodejs npm; fi
command -v node >/dev/null && command -v npm >/dev/null || die "node and npm are needed for the browser test"

mkdir -p "$work"
installed="$(node -p "try{require('$work/node_modules/puppeteer-core/package.json').version}catch(e){''}")"
if [ "$installed" != "$PUPPETEER_VERSION" ]; then
  [ -f "$work/package.json" ] || echo '{"private": true}' > "$work/package.json"
  (cd "$work" && npm install --silent --no-audit --no-fund --save-exact "puppeteer-core@$PUPPETEER_VERSION") \
    || die "npm install puppeteer-core@$PUPPETEER_VERSION failed"
fi

cargo build --release -q -p hexapod-cli
hexapod="$root/target/release/hexapod"
out="$work/run"
rm -rf "$out" && mkdir -p "$out/shots"
"$hexapod" eval --policy policies/avoid-pit --task avoid-pit --episodes 1 --out-dir "$out/sac" >/dev/null
"$hexapod" eval --controller tripod --task avoid-pit --episodes 1 --out-dir "$out/tripod" >/dev/null
"$hexapod" replay --eval-dir "$out/sac" --eval-dir "$out/tripod" --out "$out/replay.html"
# The slider must end at the longer episode's length: the last time in the traces.
duration="$(for d in sac tripod; do tail -n 1 "$out/$d/trace.csv" | cut -d, -f1; done | sort -g | tail -n 1)"
check() { PUPPETEER_DIR="$work" CHROMIUM="$(command -v chromium)" node crates/replay/browser-test/check.cjs "$@"; }

check "$out/replay.html" --duration "$duration" --shots "$out/shots"

# Negative tests: each broken page must fail, for the reason it was broken.
expect_failure() {
  local name="$1" reason="$2" log="$out/$1.log"
  if check "$out/$name.html" --duration "$duration" >"$log" 2>&1; then
    cat "$log"; die "the check passed on the broken page $name.html"
  fi
  grep -q "$reason" "$log" || { cat "$log"; die "$name.html failed, but not with \`$reason\`"; }
  echo "replay check: $name.html fails as it should ($(grep -c '^FAIL' "$log") failure(s), \`$reason\`)"
}
sed 's/renderer\.render(scene, C\.cam);/void C;/' "$out/replay.html" > "$out/blank.html"
cmp -s "$out/replay.html" "$out/blank.html" && die "could not break the render call for the blank-canvas test"
expect_failure blank "robot colour"
sed 's|<div id="view"></div>|<div id="view"></div><img src="http://127.0.0.1:9/x.png" alt="">|' "$out/replay.html" > "$out/network.html"
expect_failure network "network request"
sed 's|<div id="view"></div>|<div id="view"></div><script>console.error("deliberate")</script>|' "$out/replay.html" > "$out/console.html"
expect_failure console "console error"

if [ "$figure" = 1 ]; then
  cp "$out/shots/t5.png" docs/figures/replay.png
  echo "test-replay: wrote docs/figures/replay.png"
fi
echo "test-replay: ok"
