//! `hexapod-rl`: replay and rollout buffers, SAC, TD3, PPO, checkpoints, the pendulum test
//! task and the learner benchmark.
//!
//! The learners train against the [`VecEnv`] trait (f32, actions in `[-1, 1]`, auto-reset with
//! the final observation kept for bootstrapping truncations). Training loops are library
//! functions driven in chunks by the caller ([`OffPolicyTrainer::run`], [`ppo::PpoTrainer`]),
//! with a hook receiving episode ends and per-update losses.
//!
//! A training run as a CLI would drive it (SAC on the pendulum, tiny budget):
//!
//! ```
//! use hexapod_rl::{checkpoint, evaluate, ActorArch, OffPolicyTrainer, Pendulum, ReplayConfig, Sac, SacConfig, TrainEvent, VecEnv};
//! use std::ops::ControlFlow;
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let mut env = Pendulum::new(2);
//! let cfg = SacConfig {
//!     replay: ReplayConfig { buffer_size: 10_000, batch_size: 32, learning_starts: 100, ..ReplayConfig::default() },
//!     actor: ActorArch::Mlp { hidden: vec![32, 32] },
//!     critic_hidden: vec![32, 32],
//!     ..SacConfig::default()
//! };
//! let mut sac = Sac::new(cfg.clone(), env.obs_dim(), env.act_dim(), 1)?;
//! let mut trainer = OffPolicyTrainer::new(cfg.replay.clone(), &mut env, cfg.seed)?;
//! for _chunk in 0..2 {
//!     trainer.run(&mut sac, &mut env, 100, &mut |ev| {
//!         if let TrainEvent::Update { updates, losses, .. } = ev {
//!             if updates % 50 == 0 {
//!                 let _scalars = losses.scalars(); // log "losses/qf1_loss", ...
//!             }
//!         }
//!         ControlFlow::Continue(())
//!     })?;
//!     let path = std::env::temp_dir().join("hexapod-rl-doc.safetensors");
//!     checkpoint::save(&path, &[&sac, &trainer, &trainer.replay], Default::default())?;
//! }
//! let score = evaluate(&mut sac, &mut Pendulum::new(2), 2, 99)?;
//! assert_eq!(score.returns.len(), 2);
//! # Ok(())
//! # }
//! ```

// Index loops over several parallel row-major buffers read clearer than zipped iterators;
// one-element lists of column ranges are the branch-input API, not a typo.
#![allow(clippy::needless_range_loop, clippy::single_range_in_vec_init)]

mod actor_file;
pub mod average;
pub mod bench;
pub mod checkpoint;
pub mod checksum;
pub mod colored_noise;
pub mod critic;
pub mod dagger;
pub mod env;
pub mod export;
pub mod history;
pub mod loop_time;
pub mod mirror;
pub mod nets;
pub mod normalize;
pub mod offpolicy;
pub mod pendulum;
pub mod ppo;
pub mod replay;
pub mod replay_config;
pub mod sac;
pub mod seal;
pub mod symmetric;
pub mod td3;

pub use bench::{bench_learner, compare_elementwise, compare_kernels, LearnerBench};
pub use checkpoint::{Checkpoint, CheckpointError};
pub use dagger::{Dagger, DaggerConfig, DaggerLosses, DaggerTrainer, Labeller};
pub use env::{StepBatch, VecEnv};
pub use export::{export_policy, ExportedPolicy, PolicyHead, PolicyMeta};
pub use history::{FrameStack, HistoryConfig, HistoryPolicy};
pub use loop_time::LoopTime;
pub use mirror::{Mirror, MirrorMap, SignedPerm};
pub use nets::{ActorArch, BranchConfig, ConvConfig};
pub use normalize::RunningNorm;
pub use offpolicy::{
    evaluate, EvalResult, OffPolicyAgent, OffPolicyTrainer, Policy, ReplayConfig, TrainEvent, Warmup,
};
pub use pendulum::Pendulum;
pub use ppo::{Ppo, PpoConfig, PpoLosses, PpoTrainer};
pub use replay::{Batch, ReplayBuffer};
pub use sac::{Sac, SacConfig, SacLosses};
pub use td3::{Td3, Td3Config, Td3Losses};

/// Errors of building or running a learner.
#[derive(Debug, thiserror::Error)]
pub enum RlError {
    /// Invalid network specification.
    #[error("network: {0}")]
    Net(#[from] hexapod_nn::NetError),
    /// The thread pool could not start.
    #[error("thread pool: {0}")]
    Threads(#[from] rayon::ThreadPoolBuildError),
    /// Invalid configuration value.
    #[error("config: {0}")]
    Config(String),
}

/// Checks that `value` of the config field `name` lies in `[lo, hi]`.
pub(crate) fn check_range(name: &str, value: f64, lo: f64, hi: f64) -> Result<(), RlError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(RlError::Config(format!("`{name}` = {value} outside [{lo}, {hi}]")))
    }
}
