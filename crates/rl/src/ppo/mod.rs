//! Proximal Policy Optimisation (Schulman et al. 2017) with GAE, many parallel envs.

mod agent;
mod config;
pub mod loss;
mod rollout;

pub use agent::{Ppo, PpoLosses};
pub use config::PpoConfig;
pub use rollout::{PpoTrainer, Rollout};

#[cfg(test)]
mod tests;
