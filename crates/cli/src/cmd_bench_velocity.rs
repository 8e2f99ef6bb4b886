//! `hexapod bench velocity`: the leg-odometry velocity estimate against the true torso velocity,
//! on nominal physics and under the `deploy` randomisation, with the config's gait prior.

use std::path::Path;

use anyhow::Result;
use hexapod_env::randomize::RandomizeConfig;
use hexapod_env::velocity_check::velocity_error;
use hexapod_env::TaskKind;
use hexapod_train::TrainConfig;
use serde_json::{json, Value};

/// Runs `episodes` episodes of `task` from `seed` with `config`'s env (curriculum cleared), once
/// nominal and once under `deploy`.
pub fn run(config: &Path, task: TaskKind, episodes: usize, seed: u64) -> Result<Value> {
    let mut env = TrainConfig::load(config)?.env;
    env.task = task;
    env.curriculum = Default::default();
    let nominal = velocity_error(&env, episodes, seed)?;
    env.randomize = RandomizeConfig::deploy();
    let deploy = velocity_error(&env, episodes, seed)?;
    Ok(json!({
        "config": config.display().to_string(),
        "task": task,
        "seed": seed,
        "tau_s": env.obs.velocity_estimate.tau_s,
        "controller": "gait prior, zero residuals",
        "nominal": nominal,
        "deploy": deploy,
    }))
}
