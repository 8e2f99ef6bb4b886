//! Per-shape SGEMM rates of one SAC update: `cargo run --release --example gemm_shapes`.
use hexapod_rl::bench::{sac_update_shapes, time_shapes};
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let shapes = sac_update_shapes()?;
    let t = hexapod_nn::Threads::new(1)?;
    let mut total = 0.0;
    for s in &shapes {
        let dt = time_shapes(std::slice::from_ref(s), &t, 0.05, hexapod_rl::bench::Clock::Wall);
        total += dt;
        println!(
            "{:?} {:>4}x{:>4}x{:>4}  {:7.1} us  {:6.1} GFLOP/s",
            s.kind,
            s.m,
            s.n,
            s.k,
            dt * 1e6,
            s.flop() / dt / 1e9
        );
    }
    println!("sum {:.2} ms", total * 1e3);
    Ok(())
}
