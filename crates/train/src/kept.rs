//! The policies a run keeps of its checkpoints, and the average of the latest few.
//!
//! With `keep_checkpoint_policies` every checkpoint's exported policy is kept as
//! `checkpoints/policy_<env steps>.safetensors`, so that a checkpoint chosen later on validation
//! seeds is a file of the run, reproduced by its command. With `policy_average = N ≥ 2` each
//! checkpoint also writes the element-wise mean of the latest N kept policies
//! (`hexapod_rl::average`) as `checkpoints/policy_avg_<env steps>.safetensors` and
//! `policy_avg.safetensors`: the actor swings from checkpoint to checkpoint, and the mean sits
//! between the swings.

use std::path::{Path, PathBuf};

use hexapod_rl::average::average_policy_files;

use crate::TrainError;

/// Folder of the kept policies inside a run folder.
pub const KEPT_DIR: &str = "checkpoints";

/// The kept policy of the checkpoint at `env_steps` in run folder `dir`.
pub fn kept_policy(dir: &Path, env_steps: u64) -> PathBuf {
    dir.join(KEPT_DIR).join(format!("policy_{env_steps}.safetensors"))
}

/// The average written at the checkpoint at `env_steps` in run folder `dir`.
pub fn kept_average(dir: &Path, env_steps: u64) -> PathBuf {
    dir.join(KEPT_DIR).join(format!("policy_avg_{env_steps}.safetensors"))
}

/// Env steps of every kept checkpoint policy in `dir`, ascending.
pub fn kept_steps(dir: &Path) -> Result<Vec<u64>, TrainError> {
    let folder = dir.join(KEPT_DIR);
    let entries = match std::fs::read_dir(&folder) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(TrainError::io(&folder, e)),
    };
    let mut steps = Vec::new();
    for entry in entries {
        let name = entry.map_err(|e| TrainError::io(&folder, e))?.file_name();
        let name = name.to_string_lossy();
        let digits = name.strip_prefix("policy_").and_then(|n| n.strip_suffix(".safetensors"));
        if let Some(s) = digits.and_then(|d| d.parse::<u64>().ok()) {
            steps.push(s);
        }
    }
    steps.sort_unstable();
    Ok(steps)
}

/// Keeps `policy` (just exported at `env_steps`) and, with `average ≥ 2` and that many kept
/// policies up to `env_steps`, writes their mean to `kept_average` and to `latest_average`.
/// Returns the steps averaged (empty when nothing was averaged).
pub fn keep(
    dir: &Path,
    policy: &Path,
    env_steps: u64,
    average: usize,
    latest_average: &Path,
) -> Result<Vec<u64>, TrainError> {
    let kept = kept_policy(dir, env_steps);
    let folder = dir.join(KEPT_DIR);
    std::fs::create_dir_all(&folder).map_err(|e| TrainError::io(&folder, e))?;
    std::fs::copy(policy, &kept).map_err(|e| TrainError::io(&kept, e))?;
    if average < 2 {
        return Ok(Vec::new());
    }
    let steps: Vec<u64> = kept_steps(dir)?.into_iter().filter(|&s| s <= env_steps).collect();
    if steps.len() < average {
        return Ok(Vec::new());
    }
    let last = steps[steps.len() - average..].to_vec();
    let inputs: Vec<PathBuf> = last.iter().map(|&s| kept_policy(dir, s)).collect();
    let refs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    let out = kept_average(dir, env_steps);
    average_policy_files(&refs, &out)?;
    std::fs::copy(&out, latest_average).map_err(|e| TrainError::io(latest_average, e))?;
    Ok(last)
}
