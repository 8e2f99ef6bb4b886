//! `hexapod bench learner`: the learner benchmark with a chosen SGEMM kernel, optionally
//! with an interleaved comparison of the kernels on the whole update.

use anyhow::{Context, Result};
use hexapod_nn::gemm::{set_kernel, Kernel};
use hexapod_nn::simd::Elementwise;
use serde_json::Value;

/// Runs the benchmark; `kernel` by name (default: detected), `compare` adds
/// `kernel_comparison` (the detected kernel against `matrixmultiply`, ~`seconds` each) and
/// `elementwise_comparison` (the element-wise loops' AVX2 build against the baseline).
pub fn run(threads: usize, seconds: f64, kernel: Option<&str>, compare: bool) -> Result<Value> {
    if let Some(name) = kernel {
        set_kernel(Kernel::from_name(name).context("--kernel")?)?;
    }
    let mut v = serde_json::to_value(hexapod_rl::bench_learner(threads, seconds)?)?;
    if compare {
        let mut kernels = vec![Kernel::detect()];
        if Kernel::detect() != Kernel::Matrixmultiply {
            kernels.push(Kernel::Matrixmultiply);
        }
        let rates = hexapod_rl::compare_kernels(threads, seconds * kernels.len() as f64, &kernels)?;
        v["kernel_comparison"] = serde_json::to_value(rates)?;
        let builds = [Elementwise::detect(), Elementwise::Baseline];
        let builds = if builds[0] == builds[1] { &builds[..1] } else { &builds[..] };
        let rates = hexapod_rl::compare_elementwise(threads, seconds * builds.len() as f64, builds)?;
        v["elementwise_comparison"] = serde_json::to_value(rates)?;
    }
    Ok(v)
}
