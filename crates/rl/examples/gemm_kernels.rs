//! Every SGEMM kernel this CPU runs on the products of one SAC update and on 256³, one thread,
//! interleaved rounds, best round per kernel (interference only slows a round). Time is the
//! thread's on-CPU time, so that time sliced away to other processes does not count:
//! `cargo run --release -p hexapod-rl --example gemm_kernels -- [ROUNDS]`.
use hexapod_nn::gemm::{product_with, GemmKind, GemmShape, Kernel};
use hexapod_rl::bench::{sac_update_shapes, thread_cpu_seconds};
use hexapod_rl::compare_kernels;

/// Seconds for one pass over `shapes` with `kernel` (median of 5 passes).
fn pass(kernel: Kernel, shapes: &[GemmShape], bufs: &mut [(Vec<f32>, Vec<f32>, Vec<f32>)]) -> f64 {
    let mut t = Vec::new();
    for _ in 0..5 {
        let t0 = thread_cpu_seconds();
        for (s, (a, b, c)) in shapes.iter().zip(bufs.iter_mut()) {
            product_with(kernel, s.kind, (s.m, s.n, s.k), a, b, 0.0, c).expect("available kernel");
        }
        t.push(thread_cpu_seconds() - t0);
    }
    t.sort_by(f64::total_cmp);
    t[2]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let rounds: usize = std::env::args().nth(1).map_or(Ok(7), |s| s.parse())?;
    let per_shape = std::env::args().nth(2).is_some_and(|s| s == "--per-shape");
    let update = sac_update_shapes()?;
    let cube = vec![GemmShape { kind: GemmKind::Nt, m: 256, n: 256, k: 256 }];
    let mut sets = vec![("sac update".to_string(), update.clone()), ("256^3 nt".into(), cube)];
    if per_shape {
        let mut distinct = update.clone();
        distinct.sort_by_key(|s| (s.kind as u8, s.m, s.n, s.k));
        distinct.dedup();
        sets.extend(distinct.into_iter().map(|s| (format!("{:?} {}x{}x{}", s.kind, s.m, s.n, s.k), vec![s])));
    }
    let kernels = Kernel::available();
    for (label, shapes) in &sets {
        let mut bufs: Vec<_> = shapes
            .iter()
            .map(|s| (vec![0.01f32; s.m * s.k], vec![0.01f32; s.k * s.n], vec![0.0f32; s.m * s.n]))
            .collect();
        let flop: f64 = shapes.iter().map(GemmShape::flop).sum();
        let mut best = vec![f64::MAX; kernels.len()];
        for _ in 0..rounds {
            for (i, &k) in kernels.iter().enumerate() {
                best[i] = best[i].min(pass(k, shapes, &mut bufs));
            }
        }
        for (k, t) in kernels.iter().zip(&best) {
            println!("{label:<18} {:<15} {:8.3} ms  {:6.1} GFLOP/s", k.name(), t * 1e3, flop / t / 1e9);
        }
    }
    let whole = compare_kernels(1, rounds as f64, &[Kernel::detect(), Kernel::Matrixmultiply])?;
    for r in whole {
        println!(
            "whole update (1 thread) {:<15} {:7.1} steps/s  (windows {:.1}–{:.1})",
            r.kernel, r.grad_steps_per_s, r.min_max.0, r.min_max.1
        );
    }
    Ok(())
}
