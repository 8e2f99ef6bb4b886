#!/usr/bin/env bash
# Sourced by the test scripts: `apt_install PKG...` installs Debian packages with apt-get (as root),
# or stops with an error naming the first one. Needs `die` from the sourcing script.
apt_install() {
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "$(basename "$0" .sh): installing $* with apt-get"
    apt-get update -qq >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@" >/dev/null \
      || die "apt-get install $* failed"
  else
    die "$1 is missing and cannot be installed here (needs root and apt-get); install it and rerun"
  fi
}
