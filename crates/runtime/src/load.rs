//! Loading a policy for the robot: the file (checksum verified), the action width it may have
//! and the servo mapping its metadata records.

use crate::robot::{JOINTS, STEERING};
use crate::servo::ServoMap;
use hexapod_rl::checkpoint::CheckpointError;
use hexapod_rl::ExportedPolicy;
use std::path::Path;

/// Loading failure.
#[derive(Debug, thiserror::Error)]
pub enum RuntimeError {
    /// The policy file did not load (a missing or wrong checksum included).
    #[error(transparent)]
    Policy(#[from] CheckpointError),
    /// The policy's metadata lacks what the runtime needs.
    #[error("{path}: policy metadata: {reason}")]
    Metadata {
        /// File.
        path: String,
        /// What is missing.
        reason: String,
    },
}

pub(crate) fn metadata(path: &Path, reason: String) -> RuntimeError {
    RuntimeError::Metadata { path: path.display().to_string(), reason }
}

fn kind_scales(policy: &ExportedPolicy, path: &Path) -> Result<[f64; 3], RuntimeError> {
    let a = &policy.meta.extra["env"]["action"];
    let mut s = [0.0; 3];
    for (k, key) in ["coxa_scale", "femur_scale", "tibia_scale"].iter().enumerate() {
        s[k] = a[key]
            .as_f64()
            .filter(|v| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| metadata(path, format!("no finite `extra.env.action.{key}`")))?;
    }
    Ok(s)
}

/// The action width the recorded env config implies: the servos, plus the steering entries
/// when `gait_prior.steer.enabled` (the env appends them after the residuals); the policy's
/// `act_dim` must be that.
fn check_act_dim(policy: &ExportedPolicy, path: &Path) -> Result<(), RuntimeError> {
    const FIELD: &str = "extra.env.gait_prior.steer.enabled";
    let flag = &policy.meta.extra["env"]["gait_prior"]["steer"]["enabled"];
    let steer = match flag {
        serde_json::Value::Null => false,
        v => v.as_bool().ok_or_else(|| metadata(path, format!("`{FIELD}` = {v} is not a boolean")))?,
    };
    let want = if steer { JOINTS + STEERING } else { JOINTS };
    match policy.meta.act_dim {
        a if a == want => Ok(()),
        a => Err(metadata(
            path,
            format!(
                "act_dim {a}, but `{FIELD}` = {steer} means {want} ({JOINTS} servos{})",
                if steer { format!(" + {STEERING} steering entries") } else { String::new() }
            ),
        )),
    }
}

/// Loads a policy file (checksum verified) and its servo mapping for a robot with `ranges` [rad].
pub fn load_policy(
    path: &Path,
    ranges: [[f64; 2]; JOINTS],
) -> Result<(ExportedPolicy, ServoMap), RuntimeError> {
    let policy = ExportedPolicy::load(path)?;
    check_act_dim(&policy, path)?;
    let servo = ServoMap::new(kind_scales(&policy, path)?, ranges);
    Ok((policy, servo))
}
