//! SAC updates with the paper's networks, kernels interleaved (also a profiler's target):
//! `cargo run --release -p hexapod-rl --example update_loop -- SECONDS THREADS KERNEL...`;
//! `... -- SECONDS THREADS elementwise` interleaves the element-wise loops' builds instead.
use hexapod_nn::simd::Elementwise;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let seconds: f64 = args.next().map_or(Ok(5.0), |s| s.parse())?;
    let threads: usize = args.next().map_or(Ok(1), |s| s.parse())?;
    let rest: Vec<String> = args.collect();
    if rest.first().map(String::as_str) == Some("elementwise") {
        for r in hexapod_rl::compare_elementwise(
            threads,
            seconds,
            &[Elementwise::detect(), Elementwise::Baseline],
        )? {
            println!(
                "{:<15} {:7.1} steps/s  (windows {:.1}–{:.1})",
                r.elementwise, r.grad_steps_per_s, r.min_max.0, r.min_max.1
            );
        }
        return Ok(());
    }
    let kernels =
        rest.iter().map(|k| hexapod_nn::gemm::Kernel::from_name(k)).collect::<Result<Vec<_>, _>>()?;
    for r in hexapod_rl::compare_kernels(threads, seconds, &kernels)? {
        println!(
            "{:<15} {:7.1} steps/s  (windows {:.1}–{:.1})",
            r.kernel, r.grad_steps_per_s, r.min_max.0, r.min_max.1
        );
    }
    Ok(())
}
