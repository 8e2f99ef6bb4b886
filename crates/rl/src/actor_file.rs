//! Whether a policy file's actor can be copied into an agent's: the check that SAC and the
//! DAgger student share when they start from a trained actor.

use crate::export::{ExportedPolicy, PolicyHead};
use crate::history::HistoryConfig;
use crate::nets::ActorArch;
use crate::RlError;

/// The agent an actor is copied into: its architecture, window and widths.
pub(crate) struct ActorShape<'a> {
    pub arch: &'a ActorArch,
    pub history: &'a Option<HistoryConfig>,
    pub obs_dim: usize,
    pub act_dim: usize,
}

/// Copies `policy`'s actor weights into `params` (the agent's actor, of `shape`). Refuses, saying
/// what differs, a policy that is not a tanh-Gaussian actor without observation normalisation
/// (neither agent keeps one) of `shape`'s architecture, window and widths: its weights would
/// mean something else in this actor.
pub(crate) fn copy_actor(
    policy: &ExportedPolicy,
    shape: &ActorShape<'_>,
    params: &mut [f32],
) -> Result<(), RlError> {
    let m = &policy.meta;
    let refuse = |why: String| Err(RlError::Config(why));
    if m.head != PolicyHead::TanhGaussian || m.obs_norm {
        return refuse(format!(
            "a `{}` policy ({:?} head{}): the actor it starts is tanh-Gaussian without obs_norm",
            m.algo,
            m.head,
            if m.obs_norm { ", obs_norm" } else { "" }
        ));
    }
    if m.obs_dim != shape.obs_dim || m.act_dim != shape.act_dim {
        return refuse(format!(
            "it maps {} observations to {} actions, this agent {} to {}",
            m.obs_dim, m.act_dim, shape.obs_dim, shape.act_dim
        ));
    }
    if m.actor != *shape.arch || m.history != *shape.history {
        return refuse("its actor architecture or window is not this run's".into());
    }
    params.copy_from_slice(&policy.actor.params);
    Ok(())
}
