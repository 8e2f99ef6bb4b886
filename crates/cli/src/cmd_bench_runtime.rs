//! `hexapod bench runtime`: µs per control step of the runtime (policy forward pass, checks and
//! servo mapping; a robot that answers at once), for the allocation-free actor the robot runs
//! and for the learner's engine, and for the allocation-free actor with the policy's gait prior
//! run by the runtime (`GaitRobot`: inverse kinematics, steering filter, terrain following), one
//! row per policy (by default the walk policy and the blind
//! history policy with its steering entries).
//!
//! JSON: the first policy's row at the top level (the format of a single-policy run), and every
//! row under `policies`.

use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Result};
use hexapod_rl::ExportedPolicy;
use hexapod_runtime::bench::{bench_obs, bench_on, bench_steps, FixedBody};
use hexapod_runtime::{load_policy, Controller, FlatActor, GaitRobot, JOINTS};
use serde_json::{json, Value};

/// One policy's row.
fn row(policy: &Path, steps: usize) -> Result<Value> {
    let file = crate::cmd_eval::policy_file(policy)?;
    let (exact, servo) = load_policy(&file, [[-3.0, 3.0]; JOINTS])?;
    let (history, act_dim) = (exact.meta.history.is_some(), exact.meta.act_dim);
    let mut flat = Controller::with_actor(FlatActor::new(&exact), servo.clone());
    let gait = gait_robot(&exact, &file, flat.obs_dim())?;
    let mut engine = Controller::with_actor(exact, servo);
    let (flat_mean, flat_median) = bench_steps(&mut flat, steps).map_err(|e| anyhow!(e))?;
    let (eng_mean, eng_median) = bench_steps(&mut engine, steps).map_err(|e| anyhow!(e))?;
    // The gait prior run by the runtime (policies trained with one: every shipped policy).
    let with_gait = match gait {
        Some(mut robot) => {
            let (mean, median) = bench_on(&mut flat, &mut robot, steps).map_err(|e| anyhow!(e))?;
            json!({ "mean": mean, "median_of_100_step_blocks": median })
        }
        None => Value::Null,
    };
    Ok(json!({
        "policy": file,
        "steps": steps,
        "obs_dim": flat.obs_dim(),
        "act_dim": act_dim,
        "history": history,
        "flat_actor_us_per_step": { "mean": flat_mean, "median_of_100_step_blocks": flat_median },
        "engine_us_per_step": { "mean": eng_mean, "median_of_100_step_blocks": eng_median },
        "flat_actor_with_gait_us_per_step": with_gait,
        "control_period_us": 20_000,
    }))
}

/// A `GaitRobot` over a body that answers at once with `obs_dim`-wide frames, when `policy`
/// (loaded from `file`) was trained with a gait prior; a gait prior its metadata cannot run is
/// an error.
fn gait_robot(policy: &ExportedPolicy, file: &Path, obs_dim: usize) -> Result<Option<GaitRobot<FixedBody>>> {
    if policy.meta.extra["env"]["gait_prior"]["enabled"] != Value::Bool(true) {
        return Ok(None);
    }
    let body = FixedBody { obs: bench_obs(obs_dim), reads: 0, sent: 0 };
    Ok(Some(GaitRobot::new(body, policy, file)?))
}

/// Runs `steps` control steps with each actor of each policy.
pub fn run(policies: &[PathBuf], steps: usize) -> Result<Value> {
    if policies.is_empty() {
        bail!("--policy: no policy given");
    }
    let rows = policies.iter().map(|p| row(p, steps)).collect::<Result<Vec<_>>>()?;
    let mut out = rows[0].clone();
    out["policies"] = Value::Array(rows);
    Ok(out)
}
