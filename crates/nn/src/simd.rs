//! Element-wise loops (bias + activation, their derivatives, the bias gradient, Adam, Polyak,
//! the tanh-Gaussian head) compiled twice: for the target's baseline and, on x86-64, with AVX2,
//! entered after `is_x86_feature_detected!` said yes.
//!
//! Why: the binary is built for the x86-64 baseline (see `.cargo/config.toml`), where these
//! loops vectorise with SSE2 only (4 lanes, and `round` becomes a call to `rintf`); they were
//! ≈ 14 % of the blind learner's update in a profile (docs/speed-kernels.md). AVX2 gives 8
//! lanes and `vroundps`.
//!
//! Numerics: both versions perform the same IEEE operations in the same order on each
//! element (Rust never contracts `a * b + c` into an FMA, and sums over rows stay sequential),
//! so they give bit-identical results; `avx2_matches_baseline_bit_for_bit` checks it.

use std::sync::atomic::{AtomicU8, Ordering};

/// Which build of the element-wise loops runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Elementwise {
    /// Compiled with AVX2 (x86-64 hosts that have it).
    Avx2,
    /// The target's baseline (SSE2 on x86-64, Advanced SIMD on aarch64).
    Baseline,
}

impl Elementwise {
    /// Stable lower-case name (JSON output).
    pub fn name(self) -> &'static str {
        match self {
            Elementwise::Avx2 => "avx2",
            Elementwise::Baseline => "baseline",
        }
    }

    /// Whether this CPU runs it.
    pub fn runs_here(self) -> bool {
        match self {
            Elementwise::Avx2 => has_avx2(),
            Elementwise::Baseline => true,
        }
    }

    /// The widest build this CPU runs.
    pub fn detect() -> Elementwise {
        if has_avx2() {
            Elementwise::Avx2
        } else {
            Elementwise::Baseline
        }
    }
}

#[cfg(target_arch = "x86_64")]
fn has_avx2() -> bool {
    std::arch::is_x86_feature_detected!("avx2")
}

#[cfg(not(target_arch = "x86_64"))]
fn has_avx2() -> bool {
    false
}

/// 0 = not chosen yet, 1 = AVX2, 2 = baseline.
static ACTIVE: AtomicU8 = AtomicU8::new(0);

/// The build the element-wise loops use: the one set by [`set_elementwise`], else
/// [`Elementwise::detect`].
pub fn active_elementwise() -> Elementwise {
    match ACTIVE.load(Ordering::Relaxed) {
        1 => Elementwise::Avx2,
        2 => Elementwise::Baseline,
        _ => {
            let e = Elementwise::detect();
            set_elementwise(e);
            e
        }
    }
}

/// Makes every following element-wise loop of this process use `e` (benchmarks). A build
/// this CPU cannot run falls back to the baseline, so nothing can fault.
pub fn set_elementwise(e: Elementwise) {
    let v = if e == Elementwise::Avx2 && has_avx2() { 1 } else { 2 };
    ACTIVE.store(v, Ordering::Relaxed);
}

/// Whether the AVX2 build is active (the dispatch of [`elementwise!`]; x86-64 only, the one
/// target with a second build).
#[cfg(target_arch = "x86_64")]
#[inline]
pub(crate) fn wide() -> bool {
    active_elementwise() == Elementwise::Avx2
}

/// Defines a function whose body is compiled for the baseline and, on x86-64, with AVX2;
/// each call takes the build [`active_elementwise`] names. The body is an `#[inline(always)]`
/// inner function, so the iterator closures in it are compiled inside the AVX2 frame.
macro_rules! elementwise {
    ($(#[$m:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? $body:block) => {
        $(#[$m])*
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            #[inline(always)]
            fn body($($arg: $ty),*) $(-> $ret)? $body
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx2")]
                unsafe fn avx2($($arg: $ty),*) $(-> $ret)? {
                    body($($arg),*)
                }
                if $crate::simd::wide() {
                    // SAFETY: `wide()` is true only where the CPU has AVX2.
                    return unsafe { avx2($($arg),*) };
                }
            }
            body($($arg),*)
        }
    };
}
pub(crate) use elementwise;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::activation::{act_backward, bias_act_forward, bias_grad, Activation};
    use crate::optim::{polyak, Adam, AdamConfig};
    use crate::tanh_gaussian::{backward_row_aux, sample_row_aux, RowAux};
    use std::sync::Mutex;

    /// The tests below switch the process-wide build; one at a time.
    static SWITCH: Mutex<()> = Mutex::new(());

    fn values(n: usize, seed: u64) -> Vec<f32> {
        let mut x = seed;
        (0..n)
            .map(|i| {
                x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                let v = ((x >> 40) as f32 / (1u64 << 24) as f32 - 0.5) * 6.0;
                if i % 11 == 0 {
                    0.0
                } else {
                    v
                }
            })
            .collect()
    }

    /// Every element-wise loop of the crate, on odd lengths (vector bodies and scalar tails).
    fn run_all() -> Vec<u32> {
        let (n, out) = (37, 23);
        let mut bits = Vec::new();
        let bias = values(out, 1);
        for act in [Activation::Identity, Activation::Relu, Activation::Tanh] {
            let mut y = values(n * out, 2);
            bias_act_forward(&mut y, &bias, act);
            let mut dy = values(n * out, 3);
            act_backward(&mut dy, &y, act);
            let mut db = vec![0.0; out];
            bias_grad(&dy, &mut db);
            bits.extend(y.iter().chain(&dy).chain(&db).map(|v| v.to_bits()));
        }
        let (mut p, g) = (values(1001, 4), values(1001, 5));
        let mut adam = Adam::new(p.len(), AdamConfig::with_lr(3e-4));
        for _ in 0..3 {
            adam.step(&mut p, &g);
        }
        let mut t = values(1001, 6);
        polyak(&mut t, &p, 0.005);
        bits.extend(p.iter().chain(&adam.m).chain(&adam.v).chain(&t).map(|v| v.to_bits()));
        let d = 21;
        let (head, eps, g_a) = (values(2 * d, 7), values(d, 8), values(d, 9));
        let (mut a, mut std, mut dls, mut terms) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
        let lp = sample_row_aux(
            &head,
            &eps,
            &mut a,
            RowAux { std: &mut std, dls_dh: &mut dls, terms: &mut terms },
        );
        let mut d_head = vec![0.0; 2 * d];
        backward_row_aux(&eps, &a, &std, &dls, &g_a, 0.3, &mut d_head);
        bits.push(lp.to_bits());
        bits.extend(a.iter().chain(&std).chain(&dls).chain(&terms).chain(&d_head).map(|v| v.to_bits()));
        bits
    }

    #[test]
    fn avx2_matches_baseline_bit_for_bit() {
        let _one = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
        let before = active_elementwise();
        if !Elementwise::Avx2.runs_here() {
            eprintln!("no AVX2 on this CPU: only the baseline build runs");
            return;
        }
        set_elementwise(Elementwise::Baseline);
        let base = run_all();
        set_elementwise(Elementwise::Avx2);
        let wide = run_all();
        set_elementwise(before);
        assert_eq!(base.len(), wide.len());
        let differ = base.iter().zip(&wide).filter(|(a, b)| a != b).count();
        assert_eq!(
            differ,
            0,
            "{differ} of {} values differ between the AVX2 and baseline builds",
            base.len()
        );
    }

    #[test]
    fn a_build_this_cpu_lacks_falls_back_to_the_baseline() {
        let _one = SWITCH.lock().unwrap_or_else(|e| e.into_inner());
        let before = active_elementwise();
        set_elementwise(Elementwise::Avx2);
        let expect = if has_avx2() { Elementwise::Avx2 } else { Elementwise::Baseline };
        assert_eq!(active_elementwise(), expect);
        set_elementwise(before);
        assert!(Elementwise::Baseline.runs_here());
        assert!(Elementwise::detect().runs_here());
    }
}
