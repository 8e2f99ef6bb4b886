#!/usr/bin/env bash
# What runs on the robot's own ARM computer — hexapod-nn (the SGEMM kernels, NEON among them),
# -gait and -runtime, none of which links MuJoCo — built for aarch64-unknown-linux-gnu, with their
# tests run under qemu-user (hexapod-rl works too, `-p hexapod-rl`, but its training tests take
# many minutes under emulation). Debian's cross linker (gcc-aarch64-linux-gnu) and
# qemu-user are installed with apt-get when missing (as root). The aarch64 standard library is a
# part of the Rust toolchain (`rustup target add aarch64-unknown-linux-gnu`); without it the
# script says so and skips, or fails with HEXAPOD_REQUIRE_AARCH64=1.
#
#   scripts/test-aarch64.sh [cargo test args, e.g. -p hexapod-nn]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
target=aarch64-unknown-linux-gnu

die() { echo "test-aarch64: error: $*" >&2; exit 1; }

# shellcheck source=apt-install.sh
source "$root/scripts/apt-install.sh"

libdir="$(rustc --print target-libdir --target "$target" 2>/dev/null || true)"
if ! ls "$libdir"/libstd-*.rlib >/dev/null 2>&1; then
  msg="the Rust toolchain has no $target standard library (rustup target add $target)"
  [ "${HEXAPOD_REQUIRE_AARCH64:-0}" = 1 ] && die "$msg"
  echo "test-aarch64: skipped: $msg"
  exit 0
fi
command -v aarch64-linux-gnu-gcc >/dev/null || apt_install gcc-aarch64-linux-gnu
command -v qemu-aarch64 >/dev/null || apt_install qemu-user
command -v aarch64-linux-gnu-gcc >/dev/null && command -v qemu-aarch64 >/dev/null \
  || die "aarch64-linux-gnu-gcc and qemu-aarch64 are still missing after installing them"

export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER="qemu-aarch64 -L /usr/aarch64-linux-gnu"
if [ "$#" = 0 ]; then
  set -- -p hexapod-nn -p hexapod-gait -p hexapod-runtime
fi
# Among them: the build detects the neon kernel, every fused kernel's products hash to the bits the
# x86-64 AVX2/FMA kernel gives (crates/nn/src/gemm/tests_kernels.rs), and the shipped policies'
# actions to the bits of the x86-64 runtime (crates/runtime/tests/bits.rs).
cargo test --release --target "$target" --target-dir target/aarch64 "$@"
echo "test-aarch64: ok ($target under qemu-user)"
