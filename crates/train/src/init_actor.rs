//! `[init_actor]`: SAC started from a trained actor's policy file — e.g. a DAgger student, to go
//! on learning under the reward from its own observations (RL fine-tuning after distillation).
//! The critics, α and every counter start fresh; `sac.actor_delay` lets the critics learn the
//! loaded actor's values before its gradient follows them, and `sac.replay.warmup = "policy"`
//! lets it act from the first step instead of random actions.

use hexapod_env::config::ObsConfig;
use hexapod_rl::{ExportedPolicy, Sac};

use crate::adapter::RlEnv;
use crate::config::InitActor;
use crate::TrainError;

/// Loads `init.policy` into `sac` after checking that it reads `env`'s frame under `obs`;
/// errors name the file and `init_actor.policy`.
pub fn apply(sac: &mut Sac, init: &InitActor, env: &RlEnv, obs: &ObsConfig) -> Result<(), TrainError> {
    let path = &init.policy;
    let refused =
        |why: String| TrainError::Config { path: path.clone(), reason: format!("init_actor.policy: {why}") };
    let policy = ExportedPolicy::load(path)?;
    crate::frame_check::same_frame(&policy.meta, env, obs)?.map_err(refused)?;
    sac.init_actor(&policy, init.log_std).map_err(|e| match e {
        hexapod_rl::RlError::Config(why) => refused(why),
        e => refused(e.to_string()),
    })
}
