//! `hexapod-runtime`: a shipped policy driving a robot through the [`Robot`] trait, one control
//! step at a time (50 Hz on the JetHexa).
//!
//! Per step: read the sensors as the policy's observation and the centre the action is mapped
//! around (the neutral pose, or the gait's targets with the gait prior); run the actor
//! (deterministic action; a history policy keeps its window of past frames, forgotten at
//! [`Controller::reset`]); with steering entries after the 18 residuals, let the robot move its
//! gait by them and hand back the moved centre ([`Robot::steer`]); map the residuals to servo
//! targets with eq. 13, `target_j = clip(centre_j + clip(a_j, −1, 1)·scale_kind(j), range_j)`;
//! send them. Nothing is allocated (with the robot's [`FlatActor`]) and nothing is read from or
//! written to disk inside [`Controller::step`], and every failure is a value ([`StepError`]),
//! never a panic. The crate depends on `hexapod-rl` (and through it `hexapod-nn`) and on
//! `hexapod-gait`, not on MuJoCo: the simulator implements [`Robot`] in `hexapod-train`, which
//! is how a simulated episode tests this loop. A hardware driver implements the smaller
//! [`Body`] (sensors and servos) and lets [`GaitRobot`] run the policy's gait prior, steering
//! filter and terrain following with the code the environment runs.

pub mod actor;
pub mod bench;
pub mod controller;
pub mod gait;
mod layers;
pub mod load;
pub mod robot;
pub mod servo;

pub use actor::{Actor, FlatActor};
pub use controller::{Controller, StepError};
pub use gait::{Body, GaitRobot, GaitRobotError};
pub use hexapod_gait::{Feet, GaitDriver};
pub use load::{load_policy, RuntimeError};
pub use robot::{Robot, JOINTS, STEERING};
pub use servo::ServoMap;
