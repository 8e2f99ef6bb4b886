//! Soft Actor-Critic (paper §3, Algorithm 1).

mod agent;
mod config;
mod head;
mod init;
pub mod update;

pub use agent::{Sac, SacLosses};
pub use config::SacConfig;

#[cfg(test)]
mod tests;
