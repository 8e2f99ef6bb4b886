//! PPO hyperparameters.

use crate::nets::ActorArch;
use serde::{Deserialize, Serialize};

/// PPO configuration. Defaults are CleanRL's `ppo_continuous_action.py` (MuJoCo tuned),
/// except `num_envs`-independent rollout length per env.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PpoConfig {
    /// Rollout length per env per iteration \[steps\] (default 2048).
    pub num_steps: usize,
    /// Adam learning rate (default 3e-4).
    pub lr: f32,
    /// Adam ε (default 1e-5, CleanRL).
    pub adam_eps: f32,
    /// Discount γ (default 0.99).
    pub gamma: f32,
    /// GAE λ (default 0.95).
    pub gae_lambda: f32,
    /// Surrogate clip ε (default 0.2).
    pub clip_coef: f32,
    /// Entropy bonus coefficient (default 0.0).
    pub ent_coef: f32,
    /// Value loss coefficient (default 0.5).
    pub vf_coef: f32,
    /// Global gradient-norm clip (default 0.5).
    pub max_grad_norm: f32,
    /// Passes over each rollout (default 10).
    pub update_epochs: usize,
    /// Minibatches per pass (default 32).
    pub num_minibatches: usize,
    /// Normalise advantages per minibatch (default true).
    pub norm_adv: bool,
    /// Normalise observations with running statistics (default true).
    pub normalize_obs: bool,
    /// Clip of normalised observations (default 10).
    pub obs_clip: f32,
    /// Reward multiplier applied before learning (default 1.0; returns are logged unscaled).
    pub reward_scale: f32,
    /// Initial state-independent log-std (default 0.0).
    pub init_log_std: f32,
    /// Policy mean network (default `[64, 64]`).
    pub actor: ActorArch,
    /// Value network hidden widths (default `[64, 64]`).
    pub critic_hidden: Vec<usize>,
    /// Seed.
    pub seed: u64,
}

impl Default for PpoConfig {
    fn default() -> Self {
        Self {
            num_steps: 2048,
            lr: 3e-4,
            adam_eps: 1e-5,
            gamma: 0.99,
            gae_lambda: 0.95,
            clip_coef: 0.2,
            ent_coef: 0.0,
            vf_coef: 0.5,
            max_grad_norm: 0.5,
            update_epochs: 10,
            num_minibatches: 32,
            norm_adv: true,
            normalize_obs: true,
            obs_clip: 10.0,
            reward_scale: 1.0,
            init_log_std: 0.0,
            actor: ActorArch::Mlp { hidden: vec![64, 64] },
            critic_hidden: vec![64, 64],
            seed: 1,
        }
    }
}

impl PpoConfig {
    /// Rejects out-of-range values (named in the error).
    pub fn validate(&self) -> Result<(), crate::RlError> {
        use crate::check_range;
        check_range("num_steps", self.num_steps as f64, 1.0, f64::MAX)?;
        check_range("num_minibatches", self.num_minibatches as f64, 1.0, f64::MAX)?;
        check_range("lr", self.lr.into(), 0.0, 1.0)?;
        check_range("gamma", self.gamma.into(), 0.0, 1.0)?;
        check_range("gae_lambda", self.gae_lambda.into(), 0.0, 1.0)?;
        check_range("clip_coef", self.clip_coef.into(), 0.0, 10.0)?;
        check_range("max_grad_norm", self.max_grad_norm.into(), 0.0, f64::MAX)?;
        check_range("obs_clip", self.obs_clip.into(), 0.0, f64::MAX)
    }
}
