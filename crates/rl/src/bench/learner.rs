//! SAC gradient steps per second with the paper's networks at batch 256.
//!
//! `floor_fraction` = time of the bare SGEMM products one update executes (the same shapes,
//! recorded from a real update, replayed back to back on the same threads and clock in the same
//! run, with the fastest SGEMM found, see [`super::floor`]) / time of a full update. `gflops`
//! is the achieved rate over the recorded products. `nominal_mflop_per_step` is the
//! conventional count of a framework that computes every gradient (8·MAC_actor + 28·MAC_critic
//! FLOP per sample), for comparison with the PyTorch/JAX scripts in `bench/`.

use super::clock::{process_cpu_seconds, Clock};
use super::floor::{cpu_model, machine_floor, Floor};
use crate::nets::{paper_critic_hidden, ActorArch};
use crate::replay::Batch;
use crate::{RlError, Sac, SacConfig};
use hexapod_nn::gemm::{active_kernel, record_shapes, set_kernel, GemmShape, Kernel};
use hexapod_nn::simd::{active_elementwise, set_elementwise, Elementwise};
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
    /// CPU (`/proc/cpuinfo` model name, family, model).
    pub cpu_model: String,
    /// SGEMM kernel the update ran with.
    pub kernel: String,
    /// Kernels this CPU runs.
    pub kernels_available: Vec<String>,
    /// Build of the element-wise loops (bias, activations, Adam, Polyak, the policy head).
    pub elementwise: String,
    /// Threads used.
    pub threads: usize,
    /// Batch size.
    pub batch: usize,
    /// Clock of `floor_fraction` (`thread-cpu` at one thread, else `wall`).
    pub clock: Clock,
    /// SAC gradient steps per second (wall clock, median over 0.25 s windows).
    pub grad_steps_per_s: f64,
    /// SAC gradient steps per second on `clock` (equal to the above for `wall`).
    pub clock_grad_steps_per_s: f64,
    /// Achieved GFLOP/s over the products actually executed (on `clock`).
    pub gflops: f64,
    /// Floor pass time / update time, both on `clock`.
    pub floor_fraction: f64,
    /// Gradient steps/s if the update were only its SGEMMs done by the floor's SGEMM.
    pub floor_grad_steps_per_s: f64,
    /// The floor: every SGEMM timed and the fastest.
    pub floor: Floor,
    /// MFLOP actually executed per update (this engine skips unneeded gradients).
    pub mflop_per_step: f64,
    /// Conventional MFLOP per update (all gradients computed).
    pub nominal_mflop_per_step: f64,
    /// SGEMM 256×256×256 GFLOP/s with `kernel` on the same threads and clock.
    pub sgemm_256_gflops: f64,
    /// Timed updates.
    pub steps: usize,
    /// Updates per second of process CPU time divided by `threads` (Linux `/proc`, 10 ms
    /// ticks); with more than one thread idle workers make it approximate.
    pub cpu_grad_steps_per_s: Option<f64>,
}

/// One build of the element-wise loops' update rate in an interleaved comparison.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ElementwiseRate {
    /// Build name (`avx2`, `baseline`).
    pub elementwise: String,
    /// Median gradient steps/s over its windows (on the comparison's clock).
    pub grad_steps_per_s: f64,
    /// Slowest and fastest window [steps/s].
    pub min_max: (f64, f64),
}

/// One kernel's update rate in an interleaved comparison.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KernelRate {
    /// Kernel name.
    pub kernel: String,
    /// Median gradient steps/s over its windows (on the comparison's clock).
    pub grad_steps_per_s: f64,
    /// Slowest and fastest window [steps/s].
    pub min_max: (f64, f64),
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
/// ~50 ms windows of `clock`.
pub fn time_shapes(shapes: &[GemmShape], threads: &Threads, min_s: f64, clock: Clock) -> f64 {
    let size = |s: &GemmShape| (s.m * s.k, s.k * s.n, s.m * s.n);
    let mut bufs: Vec<_> = shapes
        .iter()
        .map(|s| {
            let (x, y, z) = size(s);
            (vec![0.01f32; x], vec![0.01f32; y], vec![0.0f32; z])
        })
        .collect();
    threads.install(|| {
        let pass = |bufs: &mut Vec<(Vec<f32>, Vec<f32>, Vec<f32>)>| {
            for (s, (a, b, c)) in shapes.iter().zip(bufs.iter_mut()) {
                s.run(a, b, c);
            }
        };
        pass(&mut bufs);
        let origin = Instant::now();
        let (t0, mut windows) = (clock.now(origin), Vec::new());
        while clock.now(origin) - t0 < min_s || windows.len() < 3 {
            let (tw, mut k) = (clock.now(origin), 0);
            while clock.now(origin) - tw < 0.05 || k < 2 {
                pass(&mut bufs);
                k += 1;
            }
            windows.push((clock.now(origin) - tw) / k as f64);
        }
        median(&mut windows)
    })
}

fn paper_sac(threads: usize) -> Result<Sac, RlError> {
    let cfg = SacConfig {
        actor: ActorArch::paper(vec![0..12], vec![12..BENCH_OBS_DIM]),
        critic_hidden: paper_critic_hidden(),
        ..SacConfig::default()
    };
    Sac::new(cfg, BENCH_OBS_DIM, BENCH_ACT_DIM, threads)
}

fn batches() -> Vec<Batch> {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    (0..4).map(|_| random_batch(256, BENCH_OBS_DIM, BENCH_ACT_DIM, &mut rng)).collect()
}

/// The products of one SAC update with the paper's networks (batch 256).
pub fn sac_update_shapes() -> Result<Vec<GemmShape>, RlError> {
    let mut sac = paper_sac(1)?;
    Ok(record_shapes(|| sac.update(&batches()[0])).1)
}

/// Seconds per update in one window of at least `window_s` on `clock` (≥ 2 updates), and
/// the number of updates.
fn window(sac: &mut Sac, b: &[Batch], step0: usize, window_s: f64, clock: Clock) -> (f64, f64, usize) {
    let origin = Instant::now();
    let (c0, mut k) = (clock.now(origin), 0);
    while clock.now(origin) - c0 < window_s || k < 2 {
        sac.update(&b[(step0 + k) % b.len()]);
        k += 1;
    }
    ((clock.now(origin) - c0) / k as f64, origin.elapsed().as_secs_f64() / k as f64, k)
}

/// Update rates of one measurement.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct UpdateRate {
    /// Gradient steps/s, wall clock (median over 0.25 s windows).
    pub wall: f64,
    /// Gradient steps/s on `clock`.
    pub on_clock: f64,
    /// The clock of `on_clock`.
    pub clock: Clock,
    /// Timed updates.
    pub steps: usize,
    /// Updates per second of process CPU time divided by the threads.
    pub cpu: Option<f64>,
}

/// Times the paper-network update for about `seconds` on `threads` threads (after 4 warm-up
/// updates); returns the rates and the products one update executes.
fn measure(threads: usize, seconds: f64) -> Result<(UpdateRate, Vec<GemmShape>, Sac), RlError> {
    let mut sac = paper_sac(threads)?;
    let b = batches();
    for x in &b {
        sac.update(x);
    }
    let (_, shapes) = record_shapes(|| sac.update(&b[0]));
    let clock = Clock::for_threads(threads);
    // Median over ~0.25 s windows: robust to other processes on a shared machine.
    let (t0, mut steps, mut on_clock, mut wall) = (Instant::now(), 0, Vec::new(), Vec::new());
    let cpu0 = process_cpu_seconds();
    while t0.elapsed().as_secs_f64() < seconds || wall.len() < 3 {
        let (c, w, k) = window(&mut sac, &b, steps, 0.25, clock);
        steps += k;
        on_clock.push(c);
        wall.push(w);
    }
    let cpu = process_cpu_seconds().zip(cpu0).map(|(c1, c0)| c1 - c0).filter(|c| *c > 0.0);
    let cpu = cpu.map(|c| steps as f64 / (c / threads.max(1) as f64));
    let rate = UpdateRate {
        wall: 1.0 / median(&mut wall),
        on_clock: 1.0 / median(&mut on_clock),
        clock,
        steps,
        cpu,
    };
    Ok((rate, shapes, sac))
}

/// The update rate alone (no floor), for side-by-side scripts.
pub fn update_rate(threads: usize, seconds: f64) -> Result<UpdateRate, RlError> {
    Ok(measure(threads, seconds)?.0)
}

/// Runs the benchmark for about `seconds` of timed updates on `threads` threads.
pub fn bench_learner(threads: usize, seconds: f64) -> Result<LearnerBench, RlError> {
    let (rate, shapes, sac) = measure(threads, seconds)?;
    let (clock, per_step) = (rate.clock, 1.0 / rate.on_clock);
    let floor = machine_floor(&shapes, threads, clock, (seconds / 3.0).max(0.2))?;
    let pool = Threads::new(threads)?;
    let cube = [GemmShape { kind: hexapod_nn::gemm::GemmKind::Nt, m: 256, n: 256, k: 256 }];
    let cube_t = time_shapes(&cube, &pool, 0.2, clock);
    let flop: f64 = shapes.iter().map(GemmShape::flop).sum();
    let (ma, mc) = (sac.actor.macs_per_row() as f64, sac.critics.q[0].net.macs_per_row() as f64);
    Ok(LearnerBench {
        cpu_model: cpu_model(),
        kernel: active_kernel().name().into(),
        kernels_available: Kernel::available().iter().map(|k| k.name().to_string()).collect(),
        elementwise: active_elementwise().name().into(),
        threads: pool.count(),
        batch: 256,
        clock,
        grad_steps_per_s: rate.wall,
        clock_grad_steps_per_s: rate.on_clock,
        gflops: flop / per_step / 1e9,
        floor_fraction: floor.pass_s / per_step,
        floor_grad_steps_per_s: 1.0 / floor.pass_s,
        floor,
        mflop_per_step: flop / 1e6,
        nominal_mflop_per_step: (8.0 * ma + 28.0 * mc) * 256.0 / 1e6,
        sgemm_256_gflops: cube[0].flop() / cube_t / 1e9,
        steps: rate.steps,
        cpu_grad_steps_per_s: rate.cpu,
    })
}

/// The whole update with each of `kernels`, windows of ~0.25 s interleaved round-robin for
/// about `seconds` in all (neighbouring processes slow every kernel alike), on `threads`.
/// The active kernel is restored afterwards.
pub fn compare_kernels(threads: usize, seconds: f64, kernels: &[Kernel]) -> Result<Vec<KernelRate>, RlError> {
    let chosen = active_kernel();
    let rates = interleave(threads, seconds, kernels.len(), |i| {
        set_kernel(kernels[i]).map_err(|e| RlError::Config(e.to_string()))
    });
    set_kernel(chosen).map_err(|e| RlError::Config(e.to_string()))?;
    Ok(kernels
        .iter()
        .zip(rates?)
        .map(|(k, (m, min_max))| KernelRate { kernel: k.name().into(), grad_steps_per_s: m, min_max })
        .collect())
}

/// As [`compare_kernels`], for the builds of the element-wise loops (the active kernel
/// throughout). The active build is restored afterwards.
pub fn compare_elementwise(
    threads: usize,
    seconds: f64,
    builds: &[Elementwise],
) -> Result<Vec<ElementwiseRate>, RlError> {
    let chosen = active_elementwise();
    let rates = interleave(threads, seconds, builds.len(), |i| {
        set_elementwise(builds[i]);
        Ok(())
    });
    set_elementwise(chosen);
    Ok(builds
        .iter()
        .zip(rates?)
        .map(|(b, (m, min_max))| ElementwiseRate {
            elementwise: b.name().into(),
            grad_steps_per_s: m,
            min_max,
        })
        .collect())
}

/// Median and (slowest, fastest) window of one variant [steps/s].
type Spread = (f64, (f64, f64));

/// Median and (min, max) gradient steps/s of `n` variants, `select(i)` switching to the
/// i-th before each of its ~0.25 s windows, round-robin for about `seconds`.
fn interleave(
    threads: usize,
    seconds: f64,
    n: usize,
    mut select: impl FnMut(usize) -> Result<(), RlError>,
) -> Result<Vec<Spread>, RlError> {
    let mut sac = paper_sac(threads)?;
    let b = batches();
    let clock = Clock::for_threads(threads);
    let mut rates = vec![Vec::new(); n];
    let (t0, mut step) = (Instant::now(), 0);
    while n > 0 && (t0.elapsed().as_secs_f64() < seconds || rates[0].len() < 3) {
        for (i, r) in rates.iter_mut().enumerate() {
            select(i)?;
            sac.update(&b[step % b.len()]);
            let (c, _, k) = window(&mut sac, &b, step, 0.25, clock);
            step += k + 1;
            r.push(1.0 / c);
        }
    }
    Ok(rates
        .iter_mut()
        .map(|r| {
            let m = median(r);
            (m, (r[0], r[r.len() - 1]))
        })
        .collect())
}
