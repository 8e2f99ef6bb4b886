//! Starting SAC from a trained actor (a policy file, e.g. a DAgger student): its weights are
//! copied into the actor, the critics and α start fresh.

use super::Sac;
use crate::export::ExportedPolicy;
use crate::RlError;
use hexapod_nn::tanh_gaussian::raw_log_std;

impl Sac {
    /// Copies `policy`'s actor into this one. The policy must be a tanh-Gaussian actor of the
    /// same architecture, widths and window, without observation normalisation (SAC keeps
    /// none). With `log_std`, the exploration restarts from that log-std in every action
    /// dimension: the log-std rows of the output layer are set to a constant (zero weights), so
    /// that an actor whose log-std was never trained (an imitation loss fits the mean only)
    /// explores as asked.
    pub fn init_actor(&mut self, policy: &ExportedPolicy, log_std: Option<f32>) -> Result<(), RlError> {
        let shape = crate::actor_file::ActorShape {
            arch: &self.cfg.actor,
            history: &self.cfg.history,
            obs_dim: self.obs_dim(),
            act_dim: self.act_dim(),
        };
        crate::actor_file::copy_actor(policy, &shape, &mut self.actor.params)?;
        if let Some(ls) = log_std {
            let h = raw_log_std(ls).ok_or_else(|| {
                RlError::Config(format!("`log_std` = {ls} outside the head's open range (−5, 2)"))
            })?;
            self.set_log_std_rows(h);
        }
        Ok(())
    }

    /// Output rows `A..2A` (the raw log-std `h`) become the constant `h`.
    fn set_log_std_rows(&mut self, h: f32) {
        let a = self.act_dim();
        let tensors = self.actor.named_tensors();
        let [.., (_, w_shape, w), (_, _, b)] = tensors.as_slice() else { return };
        let inp = w_shape[1];
        self.actor.params[w.start + a * inp..w.start + 2 * a * inp].fill(0.0);
        self.actor.params[b.start + a..b.start + 2 * a].fill(h);
    }
}
