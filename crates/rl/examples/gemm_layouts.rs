//! Forward-product layouts compared on the same shapes (interleaved rounds):
//! `cargo run --release -p hexapod-rl --example gemm_layouts`.
use hexapod_nn::gemm::{GemmKind, GemmShape};
use hexapod_rl::bench::time_shapes;
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let t = hexapod_nn::Threads::new(1)?;
    for (m, n, k) in [(256, 256, 256), (256, 256, 64), (256, 64, 66), (256, 36, 256)] {
        let mut best = [f64::MAX; 3];
        for _ in 0..5 {
            for (i, kind) in [GemmKind::Nt, GemmKind::Nn, GemmKind::Tn].into_iter().enumerate() {
                let s = GemmShape { kind, m, n, k };
                best[i] = best[i].min(time_shapes(
                    std::slice::from_ref(&s),
                    &t,
                    0.05,
                    hexapod_rl::bench::Clock::Wall,
                ));
            }
        }
        let g = |dt: f64| 2.0 * (m * n * k) as f64 / dt / 1e9;
        println!("{m}x{n}x{k}: NT {:.0}  NN {:.0}  TN {:.0} GFLOP/s", g(best[0]), g(best[1]), g(best[2]));
    }
    Ok(())
}
