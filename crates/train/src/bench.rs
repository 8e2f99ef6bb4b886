//! `hexapod bench train`: what a user waits for. SAC training env steps per second on the
//! config's task (one update per env step with `updates_per_step = 1`), against the same
//! learner's update rate alone and the env's step rate alone, interleaved repeats.
//!
//! Each repeat times, back to back on the same objects: (1) `steps` env steps of training
//! (acting, stepping, replay push, updates), (2) as many updates alone (batches sampled from
//! the same replay), (3) `steps` env steps alone (zero actions). The driver runs acting,
//! stepping and updating one after another, so (1) ≈ 1 / (1/(3) + u/(2)) for `u` updates per
//! step; `serial_bound` is that rate from the medians.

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
    /// Task of the config.
    pub task: String,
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
    /// Training env steps/s.
    pub train_env_steps_per_s: Spread,
    /// The learner's updates/s alone.
    pub learner_updates_per_s: Spread,
    /// Env steps/s alone.
    pub env_steps_per_s: Spread,
    /// Training env steps/s over the learner's updates/s, paired within each repeat.
    pub train_over_learner: Spread,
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
    let mut env = RlEnv::new(&cfg.env, cfg.num_envs, cfg.env_threads)?;
    let mut learner = Learner::new(cfg, &mut env, cfg.seed, None)?;
    let never = || false;
    let warm = cfg.sac.replay.learning_starts + 2 * env.inner().len() as u64;
    let _ = learner.run(&mut env, warm, &mut |_, _| {}, &never)?;
    let (o, a) = (env.obs_dim(), env.act_dim());
    let mut batch = Batch::new(cfg.sac.replay.batch_size.max(1), o, a);
    let (mut out, zeros) = (StepBatch::new(env.num_envs(), o), vec![0.0; env.num_envs() * a]);
    let (mut train, mut upd, mut envr, mut ratio) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for _ in 0..repeats {
        let (s0, u0, t0) = (learner.env_steps(), learner.updates(), Instant::now());
        let _ = learner.run(&mut env, steps, &mut |_, _| {}, &never)?;
        let t_train = t0.elapsed().as_secs_f64();
        let (ds, du) = (learner.env_steps() - s0, (learner.updates() - u0).max(1));
        let Learner::Sac(sac, tr) = &mut learner else { unreachable!("checked above") };
        let t0 = Instant::now();
        for _ in 0..du {
            tr.replay.sample(sac.rng(), &mut batch);
            sac.update(&batch);
        }
        let t_upd = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        for _ in 0..steps.div_ceil(env.num_envs() as u64) {
            env.step(&zeros, &mut out)?;
        }
        let t_env = t0.elapsed().as_secs_f64();
        train.push(ds as f64 / t_train);
        upd.push(du as f64 / t_upd);
        envr.push(steps.div_ceil(env.num_envs() as u64) as f64 * env.num_envs() as f64 / t_env);
        ratio.push(train[train.len() - 1] / upd[upd.len() - 1]);
    }
    let u = cfg.sac.replay.updates_per_step as f64;
    let (train, upd, envr) = (Spread::of(&train), Spread::of(&upd), Spread::of(&envr));
    let serial = 1.0 / (1.0 / envr.median + u / upd.median);
    Ok(TrainBench {
        task: format!("{:?}", cfg.env.task).to_lowercase(),
        num_envs: cfg.num_envs,
        env_threads: cfg.env_threads,
        learner_threads: cfg.learner_threads,
        updates_per_env_step: u,
        steps,
        repeats,
        train_env_steps_per_s: train,
        learner_updates_per_s: upd,
        env_steps_per_s: envr,
        train_over_learner: Spread::of(&ratio),
        serial_bound_env_steps_per_s: serial,
    })
}
