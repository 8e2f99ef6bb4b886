//! `[init_actor]`: a run started from a trained actor's policy file.
//! - SAC: e.g. from a DAgger student, to go on learning under the reward from its own
//!   observations (RL fine-tuning after distillation). The critics, α and every counter start
//!   fresh; `sac.actor_delay` lets the critics learn the loaded actor's values before its
//!   gradient follows them, and `sac.replay.warmup = "policy"` lets it act from the first step
//!   instead of random actions.
//! - DAgger: the student starts as a blind policy (e.g. the shipped SAC one) instead of random
//!   weights, so that it begins knowing what that policy does and the labels only have to move
//!   it where they differ.

use hexapod_env::config::ObsConfig;
use hexapod_rl::{Dagger, ExportedPolicy, RlError, Sac};

use crate::adapter::RlEnv;
use crate::config::InitActor;
use crate::TrainError;

/// Loads `init.policy` into `sac` after checking that it reads `env`'s frame under `obs`;
/// errors name the file and `init_actor.policy`.
pub fn apply(sac: &mut Sac, init: &InitActor, env: &RlEnv, obs: &ObsConfig) -> Result<(), TrainError> {
    let policy = load(init, env, obs)?;
    sac.init_actor(&policy, init.log_std).map_err(|e| refused(init, e))
}

/// Loads `init.policy` into the DAgger student, checked as in [`apply`]. `init.log_std` is
/// refused: the student acts by its mean, and its log-std rows are never trained.
pub fn apply_dagger(
    student: &mut Dagger,
    init: &InitActor,
    env: &RlEnv,
    obs: &ObsConfig,
) -> Result<(), TrainError> {
    if init.log_std.is_some() {
        return Err(TrainError::Config {
            path: init.policy.clone(),
            reason: "init_actor.log_std: the DAgger student acts by its mean; leave log_std out".into(),
        });
    }
    let policy = load(init, env, obs)?;
    student.init_actor(&policy).map_err(|e| refused(init, e))
}

fn load(init: &InitActor, env: &RlEnv, obs: &ObsConfig) -> Result<ExportedPolicy, TrainError> {
    let policy = ExportedPolicy::load(&init.policy)?;
    let why = crate::frame_check::same_frame(&policy.meta, env, obs)?;
    why.map_err(|why| refused(init, RlError::Config(why)))?;
    Ok(policy)
}

fn refused(init: &InitActor, e: RlError) -> TrainError {
    let why = match e {
        RlError::Config(why) => why,
        e => e.to_string(),
    };
    TrainError::Config { path: init.policy.clone(), reason: format!("init_actor.policy: {why}") }
}
