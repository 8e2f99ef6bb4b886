//! Where the off-policy loop's wall-clock time goes: choosing actions, stepping the envs,
//! storing transitions, gradient steps. The "report where the time went" for a
//! training run; the totals go into the run's summary (`crates/train`).
//!
//! Clock reads cost tens of nanoseconds against milliseconds per env step, and nothing here
//! feeds back into training, so timing leaves every learned bit unchanged.

use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Seconds spent in each part of [`crate::OffPolicyTrainer::run`] since the trainer was built.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LoopTime {
    /// Choosing actions: the actor's forward pass with exploration noise, or uniform random
    /// actions before `learning_starts` \[s\].
    pub act_s: f64,
    /// Stepping the envs while nothing else runs \[s\].
    pub env_s: f64,
    /// Gradient steps while nothing else runs (minibatch sampling and the update hook's
    /// logging included) \[s\].
    pub update_s: f64,
    /// Env steps and gradient steps running at once (`overlap_env_step`) \[s\].
    pub overlapped_s: f64,
    /// Storing transitions in the replay buffer and reporting ended episodes \[s\].
    pub store_s: f64,
}

impl LoopTime {
    /// The sum of every part \[s\].
    pub fn total_s(&self) -> f64 {
        self.act_s + self.env_s + self.update_s + self.overlapped_s + self.store_s
    }

    /// Part-wise sum, for totals over a run's resumptions.
    pub fn plus(&self, o: &Self) -> Self {
        Self {
            act_s: self.act_s + o.act_s,
            env_s: self.env_s + o.env_s,
            update_s: self.update_s + o.update_s,
            overlapped_s: self.overlapped_s + o.overlapped_s,
            store_s: self.store_s + o.store_s,
        }
    }
}

/// Runs `f` and adds its wall-clock time to `slot`.
pub(crate) fn timed<T>(slot: &mut f64, f: impl FnOnce() -> T) -> T {
    let t0 = Instant::now();
    let out = f();
    *slot += t0.elapsed().as_secs_f64();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn timed_adds_the_elapsed_time_and_passes_the_value_through() {
        let mut slot = 1.0;
        let v = timed(&mut slot, || {
            std::thread::sleep(std::time::Duration::from_millis(20));
            7
        });
        assert_eq!(v, 7);
        assert!((1.02..2.0).contains(&slot), "slot {slot}");
    }

    #[test]
    fn plus_and_total_add_part_by_part() {
        let a = LoopTime { act_s: 1.0, env_s: 2.0, update_s: 3.0, overlapped_s: 0.5, store_s: 0.25 };
        let b = a.plus(&a);
        assert_eq!(b.env_s, 4.0);
        assert_eq!(b.total_s(), 2.0 * a.total_s());
        assert_eq!(a.total_s(), 6.75);
    }
}
