//! The vectorised environment interface the learners train against.
//!
//! Conventions: observations and actions are `f32`, row-major `[num_envs, dim]`; actions are
//! normalised to `[-1, 1]` per dimension (the environment maps them to physical commands).
//! `step` auto-resets every environment whose episode ended: `obs` then holds the first
//! observation of the new episode and `final_obs` the last observation of the old one, which
//! the learner needs to bootstrap through a time-limit truncation.

/// Output of one vectorised step (all buffers sized `num_envs` rows).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepBatch {
    /// Observation after the step (after auto-reset for envs that ended), `[num_envs, obs_dim]`.
    pub obs: Vec<f32>,
    /// Reward of the step, `[num_envs]`.
    pub reward: Vec<f32>,
    /// Episode ended in a terminal state (no bootstrap), `[num_envs]`.
    pub terminated: Vec<bool>,
    /// Episode cut by a time limit (bootstrap from `final_obs`), `[num_envs]`.
    pub truncated: Vec<bool>,
    /// Last observation of the episode for envs that ended, `[num_envs, obs_dim]`; rows of
    /// envs that did not end are unspecified.
    pub final_obs: Vec<f32>,
}

impl StepBatch {
    /// Zeroed buffers for `num_envs` environments with `obs_dim` observations.
    pub fn new(num_envs: usize, obs_dim: usize) -> Self {
        Self {
            obs: vec![0.0; num_envs * obs_dim],
            reward: vec![0.0; num_envs],
            terminated: vec![false; num_envs],
            truncated: vec![false; num_envs],
            final_obs: vec![0.0; num_envs * obs_dim],
        }
    }

    /// Whether env `i`'s episode ended in this step.
    pub fn done(&self, i: usize) -> bool {
        self.terminated[i] || self.truncated[i]
    }
}

/// A batch of environments stepped together.
pub trait VecEnv {
    /// Error of a failed reset or step (e.g. a physics failure).
    type Error: std::error::Error + Send + Sync + 'static;
    /// Number of environments.
    fn num_envs(&self) -> usize;
    /// Observation width.
    fn obs_dim(&self) -> usize;
    /// Action width.
    fn act_dim(&self) -> usize;
    /// Resets every environment (env `i` seeded from `seed` and `i`); writes `[num_envs, obs_dim]`.
    fn reset(&mut self, seed: u64, obs_out: &mut [f32]) -> Result<(), Self::Error>;
    /// Applies `actions` (`[num_envs, act_dim]`, in `[-1, 1]`) and fills `out`.
    fn step(&mut self, actions: &[f32], out: &mut StepBatch) -> Result<(), Self::Error>;
    /// The env's left–right reflection of observations and actions, if it has one (for
    /// [`crate::ReplayConfig::mirror`], which checks it). Default: none.
    fn mirror(&self) -> Option<crate::MirrorMap> {
        None
    }
}
