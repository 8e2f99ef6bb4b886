//! `cargo run --release -p hexapod-rl --example bench_learner -- THREADS SECONDS`: the update
//! rate alone (no floor), one JSON line for `bench/compare.sh`.
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let threads = args.next().map_or(Ok(1), |s| s.parse())?;
    let seconds = args.next().map_or(Ok(5.0), |s| s.parse())?;
    let r = hexapod_rl::bench::update_rate(threads, seconds)?;
    let kernel = hexapod_nn::gemm::active_kernel().name();
    println!(
        "{}",
        serde_json::json!({"impl": format!("hexapod-rl ({kernel})"), "threads": threads, "grad_steps_per_s": r.wall})
    );
    Ok(())
}
