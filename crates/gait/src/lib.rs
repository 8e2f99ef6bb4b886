//! The JetHexa's geometry and its gait, with no simulator: what the environment centres its
//! actions on and what a robot's control loop must run to drive a policy trained on it.
//!
//! Data path: [`robot::RobotSpec`] (typed numbers) → [`kinematics`] (leg IK) → [`tripod`] (the
//! scripted tripod gait) → [`prior`] (the gait as an action centre, eq. 13 with a moving
//! centre) with [`steer`] (learned steering) and [`terrain_follow`] (remembered footholds) →
//! [`driver`] (one episode's state, as the env and a robot run it). `hexapod-sim` and
//! `hexapod-env` re-export these modules under their old paths.

pub mod driver;
pub mod kinematics;
pub mod prior;
pub mod robot;
pub mod steer;
pub mod terrain_follow;
pub mod tripod;

pub use driver::{Feet, GaitDriver};
pub use prior::{GaitPrior, GaitPriorConfig};
pub use robot::RobotSpec;

/// A bad gait prior: a parameter out of range or an unreachable target (the message names the
/// `gait_prior` key).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct GaitError(pub String);
