//! `hexapod bench sim`: environment throughput against a bare `mj_step` loop on the same
//! scene and frame skip, and 1- vs 2-thread scaling of the vector env.

use std::time::Instant;

use hexapod_sim::gait::{TripodGait, TripodParams};
use hexapod_sim::robot::RobotSpec;
use serde::Serialize;

use crate::vec_env::VecStep;
use crate::{EnvConfig, EnvError, HexapodEnv, VecEnv};

/// Benchmark results (per second of wall-clock time).
#[derive(Debug, Clone, Serialize)]
pub struct SimBench {
    /// Control steps measured per run.
    pub steps: usize,
    /// Physics steps per control step.
    pub frame_skip: usize,
    /// Environment steps/s, one env on one thread.
    pub env_steps_per_s_1t: f64,
    /// Environment steps/s, two envs on two threads: the best of [`SCALING_REPEATS`] runs.
    pub env_steps_per_s_2t: f64,
    /// Environment steps/s, two envs on one thread (the same work as the 2-thread run): the best
    /// of [`SCALING_REPEATS`] runs.
    pub env_steps_per_s_2envs_1t: f64,
    /// Environment steps/s, two envs each stepped by its own thread with no per-step hand-over
    /// (what the machine gives two threads; a batched step also waits for the slower env): the
    /// best of [`SCALING_REPEATS`] runs.
    pub env_steps_per_s_2t_free: f64,
    /// The vector env's 2-thread throughput over the free-running one, best over best.
    pub sync_efficiency_2t: f64,
    /// Bare `mj_step` physics steps/s on the same scene, one thread.
    pub bare_physics_steps_per_s_1t: f64,
    /// Physics steps/s inside the env, one thread.
    pub env_physics_steps_per_s_1t: f64,
    /// Env time over bare-loop time for the same physics steps (1 thread); 1.0 = no overhead.
    pub overhead_ratio: f64,
    /// 2-thread over 1-thread throughput of the same 2-env batch, best over best.
    pub scaling_2t: f64,
    /// The same ratio for each of the [`SCALING_REPEATS`] back-to-back pairs of runs.
    pub scaling_2t_runs: Vec<f64>,
    /// Rewriting the height field in place [ms] (an episode's terrain swap).
    pub hfield_swap_ms: f64,
    /// Generating a new terrain [ms].
    pub terrain_generate_ms: f64,
}

/// Triples of (2 envs on 1 thread, 2 envs on 2 threads, 2 free-running threads) runs. On a shared 2-core VM a single pair
/// varied 1.5–2.0× between runs minutes apart; interference only ever slows a run, so the best
/// of several estimates the machine's own speed (as `timeit` takes the minimum).
pub const SCALING_REPEATS: usize = 5;

fn gait_actions(env: &HexapodEnv, steps: usize) -> Result<Vec<[f32; 18]>, EnvError> {
    let gait = TripodGait::new(RobotSpec::jethexa(), TripodParams::default());
    (0..steps)
        .map(|k| {
            let q = gait.targets((k + 1) as f64 * env.dt()).map_err(hexapod_sim::SimError::from)?;
            Ok(env.action_map().action_for(&q))
        })
        .collect()
}

fn time_vec(cfg: &EnvConfig, n: usize, threads: usize, acts: &[[f32; 18]]) -> Result<f64, EnvError> {
    let mut v = VecEnv::new(cfg, n, threads)?;
    let mut obs = vec![0.0; n * v.obs_dim()];
    v.reset(1, &mut obs)?;
    let mut out = VecStep::default();
    let batch: Vec<Vec<f32>> = acts.iter().map(|a| a.repeat(n)).collect();
    let t0 = Instant::now();
    for a in &batch {
        v.step(a, &mut out)?;
    }
    Ok((acts.len() * n) as f64 / t0.elapsed().as_secs_f64())
}

/// Two envs, each stepped through `acts` by its own thread with no synchronisation between steps.
fn time_free(cfg: &EnvConfig, acts: &[[f32; 18]]) -> Result<f64, EnvError> {
    let mut envs = [HexapodEnv::new(cfg.clone())?, HexapodEnv::new(cfg.clone())?];
    for (i, env) in envs.iter_mut().enumerate() {
        env.reset(crate::vec_env::episode_seed(1, i, 0))?;
    }
    let t0 = Instant::now();
    let results: Vec<Result<(), EnvError>> = std::thread::scope(|s| {
        let handles: Vec<_> = envs
            .iter_mut()
            .map(|env| {
                s.spawn(move || {
                    let mut obs = vec![0.0; env.obs_dim()];
                    acts.iter().try_for_each(|a| env.step_into(a, &mut obs).map(|_| ()))
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or(Err(EnvError::Worker("bench thread panicked".into()))))
            .collect()
    });
    let secs = t0.elapsed().as_secs_f64();
    results.into_iter().collect::<Result<(), _>>()?;
    Ok((2 * acts.len()) as f64 / secs)
}

/// Run the benchmark for `steps` control steps per measurement.
pub fn bench_sim(steps: usize) -> Result<SimBench, EnvError> {
    // Long episodes so that no reset (terrain generation) falls inside a timed loop.
    let cfg = EnvConfig { episode_seconds: Some(3600.0), ..EnvConfig::default() };
    let mut env = HexapodEnv::new(cfg.clone())?;
    env.reset(1)?;
    let acts = gait_actions(&env, steps)?;
    let frame_skip = (env.dt() / env.sim_mut().timestep()).round() as usize;
    let mut obs = vec![0.0; env.obs_dim()];
    let t0 = Instant::now();
    for a in &acts {
        env.step_into(a, &mut obs)?;
    }
    let env_s = t0.elapsed().as_secs_f64();

    env.reset(1)?;
    let targets: Vec<[f64; 18]> =
        acts.iter().map(|a| env.action_map().targets(a)).collect::<Result<_, _>>()?;
    let sim = env.sim_mut();
    let t0 = Instant::now();
    for q in &targets {
        sim.set_targets(q);
        sim.step_n(frame_skip);
    }
    let bare_s = t0.elapsed().as_secs_f64();

    let hf = env.terrain().heightmap.to_mujoco_hfield_in_range(-0.4, 0.8, 0.1)?;
    let t0 = Instant::now();
    env.sim_mut().set_hfield(&hf.data)?;
    let hfield_swap_ms = t0.elapsed().as_secs_f64() * 1e3;
    let spec = cfg.task.default_terrain();
    let t0 = Instant::now();
    spec.generate(7)?;
    let terrain_generate_ms = t0.elapsed().as_secs_f64() * 1e3;

    let mut runs = Vec::with_capacity(SCALING_REPEATS);
    for _ in 0..SCALING_REPEATS {
        runs.push((time_vec(&cfg, 2, 1, &acts)?, time_vec(&cfg, 2, 2, &acts)?, time_free(&cfg, &acts)?));
    }
    let two_1t = runs.iter().map(|r| r.0).fold(0.0, f64::max);
    let two_2t = runs.iter().map(|r| r.1).fold(0.0, f64::max);
    let free_2t = runs.iter().map(|r| r.2).fold(0.0, f64::max);
    let phys = (steps * frame_skip) as f64;
    Ok(SimBench {
        steps,
        frame_skip,
        env_steps_per_s_1t: steps as f64 / env_s,
        env_steps_per_s_2t: two_2t,
        env_steps_per_s_2envs_1t: two_1t,
        env_steps_per_s_2t_free: free_2t,
        sync_efficiency_2t: two_2t / free_2t,
        bare_physics_steps_per_s_1t: phys / bare_s,
        env_physics_steps_per_s_1t: phys / env_s,
        overhead_ratio: env_s / bare_s,
        scaling_2t: two_2t / two_1t,
        scaling_2t_runs: runs.iter().map(|r| r.1 / r.0).collect(),
        hfield_swap_ms,
        terrain_generate_ms,
    })
}
