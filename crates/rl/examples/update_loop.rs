//! SAC updates with the paper's networks, kernels interleaved (also a profiler's target):
//! `cargo run --release -p hexapod-rl --example update_loop -- SECONDS THREADS KERNEL...`;
//! `... -- SECONDS THREADS elementwise` interleaves the element-wise loops' builds instead.
use hexapod_nn::simd::Elementwise;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let seconds: f64 = args.next().map_or(Ok(5.0), |s| s.parse())?;
    let threads: usize = args.next().map_or(Ok(1), |s| s.parse())?;
    let rest: Vec<String> = args.collect();
    let rows: Vec<(String, f64, (f64, f64))> = if rest.first().map(String::as_str) == Some("elementwise") {
        let builds = [Elementwise::detect(), Elementwise::Baseline];
        let rates = hexapod_rl::compare_elementwise(threads, seconds, &builds)?;
        rates.into_iter().map(|r| (r.elementwise, r.grad_steps_per_s, r.min_max)).collect()
    } else {
        let kernels =
            rest.iter().map(|k| hexapod_nn::gemm::Kernel::from_name(k)).collect::<Result<Vec<_>, _>>()?;
        let rates = hexapod_rl::compare_kernels(threads, seconds, &kernels)?;
        rates.into_iter().map(|r| (r.kernel, r.grad_steps_per_s, r.min_max)).collect()
    };
    for (name, rate, (lo, hi)) in rows {
        println!("{name:<15} {rate:7.1} steps/s  (windows {lo:.1}–{hi:.1})");
    }
    Ok(())
}
