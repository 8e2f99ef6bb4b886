//! `hexapod bench runtime`: µs per control step of the runtime (policy forward pass, checks and
//! servo mapping; a robot that answers at once), for the allocation-free actor the robot runs
//! and for the learner's engine.

use std::path::Path;

use anyhow::{anyhow, Result};
use hexapod_runtime::bench::bench_steps;
use hexapod_runtime::{load_policy, Controller, FlatActor, JOINTS};
use serde_json::{json, Value};

/// Runs `steps` control steps with each actor.
pub fn run(policy: &Path, steps: usize) -> Result<Value> {
    let file = crate::cmd_eval::policy_file(policy)?;
    let (exact, servo) = load_policy(&file, [[-3.0, 3.0]; JOINTS])?;
    let mut flat = Controller::with_actor(FlatActor::new(&exact), servo.clone());
    let mut engine = Controller::with_actor(exact, servo);
    let (flat_mean, flat_median) = bench_steps(&mut flat, steps).map_err(|e| anyhow!(e))?;
    let (eng_mean, eng_median) = bench_steps(&mut engine, steps).map_err(|e| anyhow!(e))?;
    Ok(json!({
        "policy": file,
        "steps": steps,
        "flat_actor_us_per_step": { "mean": flat_mean, "median_of_100_step_blocks": flat_median },
        "engine_us_per_step": { "mean": eng_mean, "median_of_100_step_blocks": eng_median },
        "control_period_us": 20_000,
    }))
}
