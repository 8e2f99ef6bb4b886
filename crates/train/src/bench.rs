//! `hexapod bench train`: what a user waits for. SAC training env steps per second on the
//! config's task (one update per env step with `updates_per_step = 1`), against the same
//! learner's update rate alone and the env's step rate alone, interleaved repeats.
//!
//! Each repeat times, back to back on the same objects: (1) `steps` env steps of training with
//! acting, stepping, replay push and updates one after another, (2) `steps` env steps of
//! training with the env stepped on its own thread during the updates
//! (`sac.replay.overlap_env_step`), (3) as many updates alone (batches sampled from the same
//! replay), (4) `steps` env steps alone (zero actions). The serial loop (1) reaches at most
//! 1 / (1/(4) + u/(3)) for `u` updates per step (`serial_bound`); the overlapped one (2) at
//! most the learner's own rate (3)/u.

use std::path::Path;
use std::time::Instant;

pub use hexapod_env::bench::Spread;
use hexapod_rl::offpolicy::OffPolicyAgent;
use hexapod_rl::{Batch, StepBatch, VecEnv};
use serde::Serialize;

use crate::adapter::RlEnv;
use crate::config::{Algo, TrainConfig};
use crate::learner::Learner;
use crate::TrainError;

/// Result of [`bench_train`] (per second of wall-clock time).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrainBench {
    /// Task of the config, by its CLI name (`avoid-pit`).
    pub task: String,
    /// The actor the config builds (`paper`, `config` or `blind`): the blind one adds its history
    /// window and encoder to acting and updating.
    pub actor: String,
    /// Parallel envs.
    pub num_envs: usize,
    /// Env threads.
    pub env_threads: usize,
    /// Learner threads.
    pub learner_threads: usize,
    /// Updates per env step.
    pub updates_per_env_step: f64,
    /// Env steps timed per repeat.
    pub steps: u64,
    /// Repeats.
    pub repeats: usize,
    /// Training env steps/s, the config's loop (`overlap_env_step` as configured: false in the
    /// shipped configs).
    pub train_env_steps_per_s: Spread,
    /// Training env steps/s with the env stepped during the updates.
    pub overlapped_env_steps_per_s: Spread,
    /// The learner's updates/s alone.
    pub learner_updates_per_s: Spread,
    /// Env steps/s alone.
    pub env_steps_per_s: Spread,
    /// Training env steps/s over the learner's updates/s, paired within each repeat.
    pub train_over_learner: Spread,
    /// The same for the overlapped loop.
    pub overlapped_over_learner: Spread,
    /// The rate of strictly serial acting + stepping + updating from the medians.
    pub serial_bound_env_steps_per_s: f64,
}

/// Times training per `cfg` (SAC only) for `repeats` rounds of `steps` env steps, after
/// filling the replay to `learning_starts`.
pub fn bench_train(cfg: &TrainConfig, steps: u64, repeats: usize) -> Result<TrainBench, TrainError> {
    let bad = |reason: &str| TrainError::Config { path: "bench train".into(), reason: reason.into() };
    if cfg.algo != Algo::Sac {
        return Err(bad("`algo`: the training benchmark measures SAC"));
    }
    if steps == 0 || repeats == 0 {
        return Err(bad("`--steps` and `--repeats` must be positive"));
    }
    let (mut env, blind) = crate::driver::build_env(cfg, Path::new("bench train"))?;
    let mut learner = Learner::new(cfg, &mut env, cfg.seed, blind.as_ref())?;
    let warm = cfg.sac.replay.learning_starts + 2 * env.inner().len() as u64;
    let _ = learner.run(&mut env, warm, &mut |_, _| {}, &|| false)?;
    let mut rounds = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        rounds.push(one_round(&mut learner, &mut env, steps, cfg.sac.replay.overlap_env_step)?);
    }
    let col = |f: fn(&Round) -> f64| Spread::of(&rounds.iter().map(f).collect::<Vec<_>>());
    let u = cfg.sac.replay.updates_per_step as f64;
    let (upd, envr) = (col(|r| r.learner), col(|r| r.env));
    Ok(TrainBench {
        task: cfg.env.task.name().to_string(),
        actor: format!("{:?}", cfg.actor).to_lowercase(),
        num_envs: cfg.num_envs,
        env_threads: cfg.env_threads,
        learner_threads: cfg.learner_threads,
        updates_per_env_step: u,
        steps,
        repeats,
        train_env_steps_per_s: col(|r| r.train),
        overlapped_env_steps_per_s: col(|r| r.overlapped),
        serial_bound_env_steps_per_s: 1.0 / (1.0 / envr.median + u / upd.median),
        train_over_learner: col(|r| r.train / r.learner),
        overlapped_over_learner: col(|r| r.overlapped / r.learner),
        learner_updates_per_s: upd,
        env_steps_per_s: envr,
    })
}

/// One repeat's rates [1/s]: training with the config's loop and overlapped, updates alone,
/// env steps alone.
struct Round {
    train: f64,
    overlapped: f64,
    learner: f64,
    env: f64,
}

/// Env steps/s of `steps` training env steps with the env stepped during the updates or not.
fn time_training(
    learner: &mut Learner,
    env: &mut RlEnv,
    steps: u64,
    overlap: bool,
) -> Result<f64, TrainError> {
    if let Learner::Sac(_, tr, _) = learner {
        tr.cfg.overlap_env_step = overlap;
    }
    let (s0, t0) = (learner.env_steps(), Instant::now());
    let _ = learner.run(env, steps, &mut |_, _| {}, &|| false)?;
    Ok((learner.env_steps() - s0) as f64 / t0.elapsed().as_secs_f64())
}

fn one_round(
    learner: &mut Learner,
    env: &mut RlEnv,
    steps: u64,
    configured: bool,
) -> Result<Round, TrainError> {
    let u0 = learner.updates();
    let train = time_training(learner, env, steps, configured)?;
    let du = (learner.updates() - u0).max(1);
    let overlapped = time_training(learner, env, steps, true)?;
    let Learner::Sac(sac, tr, _) = learner else { unreachable!("bench_train checked the algorithm") };
    tr.cfg.overlap_env_step = configured;
    let (o, a, n) = (env.obs_dim(), env.act_dim(), env.num_envs());
    let mut batch = Batch::new(tr.cfg.batch_size.max(1), o, a);
    let t0 = Instant::now();
    for _ in 0..du {
        tr.replay.sample(sac.rng(), &mut batch);
        sac.update(&batch);
    }
    let learner_rate = du as f64 / t0.elapsed().as_secs_f64();
    let (mut out, zeros) = (StepBatch::new(n, o), vec![0.0; n * a]);
    let vector_steps = steps.div_ceil(n as u64);
    let t0 = Instant::now();
    for _ in 0..vector_steps {
        env.step(&zeros, &mut out)?;
    }
    let env_rate = (vector_steps * n as u64) as f64 / t0.elapsed().as_secs_f64();
    Ok(Round { train, overlapped, learner: learner_rate, env: env_rate })
}
