//! `cargo run --release -p hexapod-rl --example bench_learner -- THREADS SECONDS`
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let threads = args.next().map_or(Ok(1), |s| s.parse())?;
    let seconds = args.next().map_or(Ok(5.0), |s| s.parse())?;
    let r = hexapod_rl::bench_learner(threads, seconds)?;
    println!("{}", serde_json::to_string(&r)?);
    Ok(())
}
