//! Whether a policy file was trained on the frame this run's env writes: the same observation
//! layout and the same `[env.obs]` (noise, privileged reach). Shared by the DAgger teacher and
//! `init_actor`, whose errors name their own config key.

use hexapod_env::config::ObsConfig;
use hexapod_rl::PolicyMeta;

use crate::adapter::RlEnv;
use crate::TrainError;

/// `Ok`, or why `meta`'s policy reads another frame than `env`'s under `obs`.
pub fn same_frame(meta: &PolicyMeta, env: &RlEnv, obs: &ObsConfig) -> Result<Result<(), String>, TrainError> {
    let ser = |v: serde_json::Result<serde_json::Value>| v.map_err(|e| TrainError::Serialize(e.to_string()));
    let layout = ser(serde_json::to_value(env.inner().first().layout()))?;
    if meta.extra.get("obs_layout").is_some_and(|l| *l != layout) {
        return Ok(Err("its observation layout is not this env's (train it with the same [env.obs])".into()));
    }
    // Same layout, other contents (noise, the privileged reach): the policy would read a frame
    // it was not trained on.
    let obs = ser(serde_json::to_value(obs))?;
    if meta.extra.get("env").and_then(|e| e.get("obs")).is_some_and(|o| *o != obs) {
        return Ok(Err("it was trained with another [env.obs]; run this one with the policy's".into()));
    }
    Ok(Ok(()))
}
