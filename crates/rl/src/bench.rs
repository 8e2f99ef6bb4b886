//! Learner benchmark: SAC gradient steps per second with the paper's networks at batch 256.
//!
//! `floor_fraction` = time of the bare SGEMM products one update executes (the same shapes,
//! recorded from a real update, replayed back to back on the same threads in the same run) /
//! time of a full update. `gflops` is the achieved rate over the recorded products.
//! `nominal_mflop_per_step` is the conventional count of a framework that computes every
//! gradient (8·MAC_actor + 28·MAC_critic FLOP per sample), for comparison with
//! the PyTorch/JAX scripts in `bench/`.

use crate::nets::{paper_critic_hidden, ActorArch};
use crate::replay::Batch;
use crate::{RlError, Sac, SacConfig};
use hexapod_nn::gemm::{record_shapes, GemmShape};
use hexapod_nn::Threads;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::time::Instant;

/// Observation layout assumed by the benchmark: torso `[pose 6, v 3, ω 3]` = 12, legs `[θ 18, ω 18]` = 36.
pub const BENCH_OBS_DIM: usize = 48;
/// Action width (18 joints).
pub const BENCH_ACT_DIM: usize = 18;

/// Benchmark result (`hexapod bench learner --json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LearnerBench {
    /// Threads used.
    pub threads: usize,
    /// Batch size.
    pub batch: usize,
    /// SAC gradient steps per second.
    pub grad_steps_per_s: f64,
    /// Achieved GFLOP/s over the products actually executed.
    pub gflops: f64,
    /// Bare-SGEMM time of the same products / full update time.
    pub floor_fraction: f64,
    /// Gradient steps/s if the update were only its SGEMMs.
    pub floor_grad_steps_per_s: f64,
    /// MFLOP actually executed per update (this engine skips unneeded gradients).
    pub mflop_per_step: f64,
    /// Conventional MFLOP per update (all gradients computed).
    pub nominal_mflop_per_step: f64,
    /// SGEMM 256×256×256 GFLOP/s on the same threads.
    pub sgemm_256_gflops: f64,
    /// Timed updates.
    pub steps: usize,
    /// Updates per second of process CPU time divided by `threads` (Linux `/proc`, 10 ms
    /// ticks). With one thread this is the rate an idle machine would give, even when other
    /// processes share the CPU; with more threads idle workers make it approximate.
    pub cpu_grad_steps_per_s: Option<f64>,
}

/// CPU seconds (user + system) of this process so far, from `/proc/self/stat` (ticks of 10 ms).
fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name: state is field 3, utime 14, stime 15.
    let rest = &stat[stat.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn random_batch(n: usize, o: usize, a: usize, rng: &mut ChaCha8Rng) -> Batch {
    let mut b = Batch::new(n, o, a);
    b.obs.iter_mut().chain(b.next_obs.iter_mut()).for_each(|v| *v = rng.gen_range(-1.0..1.0));
    b.act.iter_mut().for_each(|v| *v = rng.gen_range(-1.0..1.0));
    b.rew.iter_mut().for_each(|v| *v = rng.gen_range(-1.0..1.0));
    b
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Times `shapes` back to back on `threads`; returns the median seconds per pass over
/// ~50 ms windows.
pub fn time_shapes(shapes: &[GemmShape], threads: &Threads, min_s: f64) -> f64 {
    let size = |s: &GemmShape| (s.m * s.k, s.k * s.n, s.m * s.n);
    let bufs: Vec<_> = shapes
        .iter()
        .map(|s| {
            let (x, y, z) = size(s);
            (vec![0.01f32; x], vec![0.01f32; y], vec![0.0f32; z])
        })
        .collect();
    let mut bufs = bufs;
    threads.install(|| {
        let pass = |bufs: &mut Vec<(Vec<f32>, Vec<f32>, Vec<f32>)>| {
            for (s, (a, b, c)) in shapes.iter().zip(bufs.iter_mut()) {
                s.run(a, b, c);
            }
        };
        pass(&mut bufs);
        let (t0, mut windows) = (Instant::now(), Vec::new());
        while t0.elapsed().as_secs_f64() < min_s || windows.len() < 3 {
            let (tw, mut k) = (Instant::now(), 0);
            while tw.elapsed().as_secs_f64() < 0.05 || k < 2 {
                pass(&mut bufs);
                k += 1;
            }
            windows.push(tw.elapsed().as_secs_f64() / k as f64);
        }
        median(&mut windows)
    })
}

/// The products of one SAC update with the paper's networks (batch 256).
pub fn sac_update_shapes() -> Result<Vec<GemmShape>, RlError> {
    let cfg = SacConfig { actor: ActorArch::paper(vec![0..12], vec![12..48]), ..SacConfig::default() };
    let mut sac = Sac::new(cfg, BENCH_OBS_DIM, BENCH_ACT_DIM, 1)?;
    let b = random_batch(256, BENCH_OBS_DIM, BENCH_ACT_DIM, &mut ChaCha8Rng::seed_from_u64(3));
    Ok(record_shapes(|| sac.update(&b)).1)
}

/// Runs the benchmark for about `seconds` of timed updates on `threads` threads.
pub fn bench_learner(threads: usize, seconds: f64) -> Result<LearnerBench, RlError> {
    let (o, a, n) = (BENCH_OBS_DIM, BENCH_ACT_DIM, 256);
    let cfg = SacConfig {
        actor: ActorArch::paper(vec![0..12], vec![12..48]),
        critic_hidden: paper_critic_hidden(),
        ..SacConfig::default()
    };
    let mut sac = Sac::new(cfg, o, a, threads)?;
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let batches: Vec<Batch> = (0..4).map(|_| random_batch(n, o, a, &mut rng)).collect();
    for b in &batches {
        sac.update(b);
    }
    let (_, shapes) = record_shapes(|| sac.update(&batches[0]));
    // Median over ~0.25 s windows: robust to other processes on a shared machine.
    let (t0, mut steps, mut windows) = (Instant::now(), 0, Vec::new());
    let cpu0 = process_cpu_seconds();
    while t0.elapsed().as_secs_f64() < seconds || windows.len() < 3 {
        let (tw, mut k) = (Instant::now(), 0);
        while tw.elapsed().as_secs_f64() < 0.25 || k < 2 {
            sac.update(&batches[steps % batches.len()]);
            (steps, k) = (steps + 1, k + 1);
        }
        windows.push(tw.elapsed().as_secs_f64() / k as f64);
    }
    let cpu = process_cpu_seconds().zip(cpu0).map(|(c1, c0)| c1 - c0).filter(|c| *c > 0.0);
    let cpu_rate = cpu.map(|c| steps as f64 / (c / threads.max(1) as f64));
    let per_step = median(&mut windows);
    let pool = Threads::new(threads)?;
    let floor = time_shapes(&shapes, &pool, (seconds / 3.0).max(0.2));
    let cube = [hexapod_nn::gemm::GemmShape { kind: hexapod_nn::gemm::GemmKind::Nt, m: 256, n: 256, k: 256 }];
    let cube_t = time_shapes(&cube, &pool, 0.2);
    let flop: f64 = shapes.iter().map(GemmShape::flop).sum();
    let (ma, mc) = (sac.actor.macs_per_row() as f64, sac.critics.q[0].net.macs_per_row() as f64);
    Ok(LearnerBench {
        threads: pool.count(),
        batch: n,
        grad_steps_per_s: 1.0 / per_step,
        gflops: flop / per_step / 1e9,
        floor_fraction: floor / per_step,
        floor_grad_steps_per_s: 1.0 / floor,
        mflop_per_step: flop / 1e6,
        nominal_mflop_per_step: (8.0 * ma + 28.0 * mc) * n as f64 / 1e6,
        sgemm_256_gflops: cube[0].flop() / cube_t / 1e9,
        steps,
        cpu_grad_steps_per_s: cpu_rate,
    })
}
