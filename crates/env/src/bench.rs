//! `hexapod bench sim`: environment throughput against a bare `mj_step` loop on the same
//! scene and frame skip, and 1- vs 2-thread scaling of the vector env.

use std::time::Instant;

use hexapod_sim::gait::{TripodGait, TripodParams};
use hexapod_sim::robot::RobotSpec;
use serde::Serialize;

use crate::vec_env::VecStep;
use crate::{EnvConfig, EnvError, HexapodEnv, VecEnv};

/// Median and range of the interleaved repeats of one figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spread {
    /// Median.
    pub median: f64,
    /// Smallest.
    pub min: f64,
    /// Largest.
    pub max: f64,
}

impl Spread {
    /// Of at least one value.
    pub fn of(v: &[f64]) -> Self {
        let mut s = v.to_vec();
        s.sort_by(f64::total_cmp);
        Self { median: s[s.len() / 2], min: s[0], max: s[s.len() - 1] }
    }
}

/// Benchmark results (per second of wall-clock time). Every figure is measured in each of
/// [`REPEATS`] rounds, one round running all the measurements back to back, so that a
/// neighbouring process slows every figure of a round alike; ratios are formed within a
/// round, then summarised.
#[derive(Debug, Clone, Serialize)]
pub struct SimBench {
    /// Control steps measured per run.
    pub steps: usize,
    /// Physics steps per control step.
    pub frame_skip: usize,
    /// Rounds.
    pub repeats: usize,
    /// Environment steps/s, one env on one thread.
    pub env_steps_per_s_1t: Spread,
    /// Environment steps/s, two envs on two threads.
    pub env_steps_per_s_2t: Spread,
    /// Environment steps/s, two envs on one thread (the same work as the 2-thread run).
    pub env_steps_per_s_2envs_1t: Spread,
    /// Environment steps/s, two envs each stepped by its own thread with no per-step hand-over
    /// (what the machine gives two threads; a batched step also waits for the slower env).
    pub env_steps_per_s_2t_free: Spread,
    /// The vector env's 2-thread throughput over the free-running one, per round.
    pub sync_efficiency_2t: Spread,
    /// Bare `mj_step` physics steps/s on the same scene, one thread.
    pub bare_physics_steps_per_s_1t: Spread,
    /// Env time over bare-loop time for the same physics steps (1 thread), per round;
    /// 1.0 = no overhead.
    pub overhead_ratio: Spread,
    /// 2-thread over 1-thread throughput of the same 2-env batch, per round.
    pub scaling_2t: Spread,
    /// Rewriting the height field in place [ms] (an episode's terrain swap).
    pub hfield_swap_ms: f64,
    /// Generating a new terrain [ms].
    pub terrain_generate_ms: f64,
}

/// Rounds of every measurement. On a shared 2-core VM single runs of the env/bare ratio gave
/// 1.09–1.44 and of the 2-thread scaling 1.17–1.48; the median of interleaved rounds with its
/// range tells a regression from a neighbour.
pub const REPEATS: usize = 5;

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

/// One env on one thread through `acts`, and the bare `mj_step` loop with the same targets:
/// (env seconds, bare seconds).
fn time_env_and_bare(
    env: &mut HexapodEnv,
    acts: &[[f32; 18]],
    frame_skip: usize,
) -> Result<(f64, f64), EnvError> {
    env.reset(1)?;
    let mut obs = vec![0.0; env.obs_dim()];
    let t0 = Instant::now();
    for a in acts {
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
    Ok((env_s, t0.elapsed().as_secs_f64()))
}

/// Run the benchmark for `steps` control steps per measurement, [`REPEATS`] rounds.
pub fn bench_sim(steps: usize) -> Result<SimBench, EnvError> {
    // Long episodes so that no reset (terrain generation) falls inside a timed loop.
    let cfg = EnvConfig { episode_seconds: Some(3600.0), ..EnvConfig::default() };
    let mut env = HexapodEnv::new(cfg.clone())?;
    env.reset(1)?;
    let acts = gait_actions(&env, steps)?;
    let frame_skip = (env.dt() / env.sim_mut().timestep()).round() as usize;

    let hf = env.terrain().heightmap.to_mujoco_hfield_in_range(-0.4, 0.8, 0.1)?;
    let t0 = Instant::now();
    env.sim_mut().set_hfield(&hf.data)?;
    let hfield_swap_ms = t0.elapsed().as_secs_f64() * 1e3;
    let spec = cfg.task.default_terrain();
    let t0 = Instant::now();
    spec.generate(7)?;
    let terrain_generate_ms = t0.elapsed().as_secs_f64() * 1e3;

    let mut r: [Vec<f64>; 8] = Default::default();
    for _ in 0..REPEATS {
        let (env_s, bare_s) = time_env_and_bare(&mut env, &acts, frame_skip)?;
        let (one, two, free) =
            (time_vec(&cfg, 2, 1, &acts)?, time_vec(&cfg, 2, 2, &acts)?, time_free(&cfg, &acts)?);
        let round = [
            steps as f64 / env_s,
            (steps * frame_skip) as f64 / bare_s,
            env_s / bare_s,
            one,
            two,
            free,
            two / one,
            two / free,
        ];
        r.iter_mut().zip(round).for_each(|(v, x)| v.push(x));
    }
    Ok(SimBench {
        steps,
        frame_skip,
        repeats: REPEATS,
        env_steps_per_s_1t: Spread::of(&r[0]),
        bare_physics_steps_per_s_1t: Spread::of(&r[1]),
        overhead_ratio: Spread::of(&r[2]),
        env_steps_per_s_2envs_1t: Spread::of(&r[3]),
        env_steps_per_s_2t: Spread::of(&r[4]),
        env_steps_per_s_2t_free: Spread::of(&r[5]),
        scaling_2t: Spread::of(&r[6]),
        sync_efficiency_2t: Spread::of(&r[7]),
        hfield_swap_ms,
        terrain_generate_ms,
    })
}

#[cfg(test)]
mod tests {
    use super::Spread;

    #[test]
    fn spread_is_median_and_range_of_any_order() {
        let s = Spread::of(&[3.0, 1.0, 2.0, 5.0, 4.0]);
        assert_eq!(s, Spread { median: 3.0, min: 1.0, max: 5.0 });
        assert_eq!(Spread::of(&[7.0]), Spread { median: 7.0, min: 7.0, max: 7.0 });
    }
}
