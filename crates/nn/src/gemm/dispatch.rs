//! Which micro-kernel runs the products, chosen at run time from the CPU's features.
//!
//! The binary is built for the target's baseline (see `.cargo/config.toml`); the wide kernels
//! are `#[target_feature]` functions entered only after `is_x86_feature_detected!` said yes, so
//! one binary runs on every x86-64 host and uses AVX-512 or AVX2/FMA where they exist.
//!
//! Numerics: every packed kernel sums each element of C over `k` in the same order (one
//! accumulator, `p = 0, 1, …`, blocks of [`super::packed::KC`]), so `Avx512`, `Avx2Fma`,
//! `Neon` and `PortableFma` give bit-identical products; `Portable` (no FMA, x86-64 hosts
//! older than Haswell) rounds every product separately and `Matrixmultiply` sums in its own order.

use std::sync::atomic::{AtomicU8, Ordering};

/// A micro-kernel family.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    /// AVX-512F, 12×32 register tile (x86-64).
    Avx512,
    /// AVX2 + FMA, 6×16 register tile (x86-64).
    Avx2Fma,
    /// aarch64 Advanced SIMD: the portable 8×8 tile with fused multiply-add, which LLVM
    /// vectorises to `fmla` (FMA is part of the aarch64 baseline).
    Neon,
    /// The portable 8×8 tile with `f32::mul_add` (hardware FMA needed for speed; used in
    /// tests to check that the wide kernels match it bit for bit).
    PortableFma,
    /// The portable 4×8 tile, separate multiply and add (any CPU).
    Portable,
    /// The `matrixmultiply` crate (its own packing and run-time dispatch; the previous engine).
    Matrixmultiply,
}

/// A kernel name that is unknown or that this CPU cannot run.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum KernelError {
    /// Not one of [`Kernel::ALL`]'s names.
    #[error("unknown kernel `{0}` (expected one of: avx512, avx2-fma, neon, portable-fma, portable, matrixmultiply)")]
    Unknown(String),
    /// The CPU lacks the instructions.
    #[error("kernel `{0}` needs instructions this CPU does not have (available: {1})")]
    Unavailable(&'static str, String),
}

impl Kernel {
    /// Every kernel, fastest first.
    pub const ALL: [Kernel; 6] = [
        Kernel::Avx512,
        Kernel::Avx2Fma,
        Kernel::Neon,
        Kernel::PortableFma,
        Kernel::Portable,
        Kernel::Matrixmultiply,
    ];

    /// Stable lower-case name (`--kernel`, JSON output).
    pub fn name(self) -> &'static str {
        match self {
            Kernel::Avx512 => "avx512",
            Kernel::Avx2Fma => "avx2-fma",
            Kernel::Neon => "neon",
            Kernel::PortableFma => "portable-fma",
            Kernel::Portable => "portable",
            Kernel::Matrixmultiply => "matrixmultiply",
        }
    }

    /// Parses [`Kernel::name`] and checks that this CPU can run it.
    pub fn from_name(s: &str) -> Result<Kernel, KernelError> {
        let k =
            Kernel::ALL.into_iter().find(|k| k.name() == s).ok_or_else(|| KernelError::Unknown(s.into()))?;
        if !k.runs_here() {
            let names: Vec<&str> = Kernel::available().iter().map(|k| k.name()).collect();
            return Err(KernelError::Unavailable(k.name(), names.join(", ")));
        }
        Ok(k)
    }

    /// Whether this CPU has the instructions the kernel needs (and runs them at full speed:
    /// `PortableFma` without hardware FMA would call a software `fmaf`).
    pub fn runs_here(self) -> bool {
        match self {
            Kernel::Avx512 => has_avx512(),
            Kernel::Avx2Fma => has_avx2_fma(),
            Kernel::Neon => cfg!(target_arch = "aarch64"),
            Kernel::PortableFma => cfg!(target_arch = "aarch64") || has_avx2_fma(),
            Kernel::Portable | Kernel::Matrixmultiply => true,
        }
    }

    /// The kernels this CPU runs, fastest first.
    pub fn available() -> Vec<Kernel> {
        Kernel::ALL.into_iter().filter(|k| k.runs_here()).collect()
    }

    /// The fastest kernel this CPU runs.
    pub fn detect() -> Kernel {
        Kernel::ALL.into_iter().find(|k| k.runs_here()).unwrap_or(Kernel::Portable)
    }
}

#[cfg(target_arch = "x86_64")]
fn has_avx512() -> bool {
    std::arch::is_x86_feature_detected!("avx512f")
}

#[cfg(not(target_arch = "x86_64"))]
fn has_avx512() -> bool {
    false
}

#[cfg(target_arch = "x86_64")]
fn has_avx2_fma() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

#[cfg(not(target_arch = "x86_64"))]
fn has_avx2_fma() -> bool {
    false
}

/// 0 = not chosen yet, else 1 + index in [`Kernel::ALL`].
static ACTIVE: AtomicU8 = AtomicU8::new(0);

/// The kernel the products use: the one set by [`set_kernel`], else [`Kernel::detect`].
pub fn active_kernel() -> Kernel {
    match ACTIVE.load(Ordering::Relaxed) {
        0 => {
            let k = Kernel::detect();
            ACTIVE.store(index(k) + 1, Ordering::Relaxed);
            k
        }
        i => Kernel::ALL[usize::from(i - 1)],
    }
}

/// Makes every following product of this process use `k` (benchmarks, `--kernel`). A
/// kernel that [`Kernel::runs_here`] says no to is refused, so no product can fault.
pub fn set_kernel(k: Kernel) -> Result<(), KernelError> {
    if !k.runs_here() {
        return Kernel::from_name(k.name()).map(|_| ());
    }
    ACTIVE.store(index(k) + 1, Ordering::Relaxed);
    Ok(())
}

fn index(k: Kernel) -> u8 {
    Kernel::ALL.iter().position(|&x| x == k).unwrap_or(0) as u8
}
