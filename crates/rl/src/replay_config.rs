//! The replay buffer's size and the update schedule of the off-policy loop.

use serde::{Deserialize, Serialize};

/// What acts before `learning_starts`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Warmup {
    /// Uniform random actions in `[-1, 1]` (Algorithm 1; CleanRL/SB3).
    #[default]
    Uniform,
    /// The agent's own exploration: for a run whose actor starts trained
    /// (`init_actor`), so that the first transitions are its walk, not a random stagger.
    Policy,
}

/// Replay buffer and update schedule.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ReplayConfig {
    /// Replay capacity \[transitions\] (default 10⁶, Haarnoja et al. 2018).
    pub buffer_size: usize,
    /// Minibatch size \[transitions\] (default 256).
    pub batch_size: usize,
    /// Env transitions before the first update (default 10⁴), acted as `warmup` says.
    pub learning_starts: u64,
    /// Who acts before `learning_starts` (default `"uniform"`: random actions).
    pub warmup: Warmup,
    /// Gradient steps per env transition (default 1, Algorithm 1).
    pub updates_per_step: usize,
    /// Also store the left–right mirror image of every transition (default false; not in the paper,
    /// see [`crate::mirror`]). Needs an env with [`VecEnv::mirror`]; the buffer then fills twice as
    /// fast, while `learning_starts` and `updates_per_step` still count env transitions.
    pub mirror: bool,
    /// Step the envs on their own thread while the step's gradient steps run (default false).
    /// The action is still chosen by the policy after every earlier update; the minibatches of
    /// a step are then sampled before that step's transitions are stored (the newest
    /// transition waits one step to become eligible), which is what lets the two run at once.
    /// Results stay deterministic for a seed, but differ from the serial loop's.
    pub overlap_env_step: bool,
}

impl Default for ReplayConfig {
    fn default() -> Self {
        Self {
            buffer_size: 1_000_000,
            batch_size: 256,
            learning_starts: 10_000,
            warmup: Warmup::Uniform,
            updates_per_step: 1,
            mirror: false,
            overlap_env_step: false,
        }
    }
}

impl ReplayConfig {
    /// Rejects zero sizes.
    pub fn validate(&self) -> Result<(), crate::RlError> {
        crate::check_range("replay.buffer_size", self.buffer_size as f64, 1.0, f64::MAX)?;
        crate::check_range("replay.batch_size", self.batch_size as f64, 1.0, f64::MAX)
    }
}
