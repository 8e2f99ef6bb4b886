//! Robot model, MJCF generation, MuJoCo access and the scripted tripod gait.
//!
//! Data path: [`robot::RobotSpec`] (typed numbers) → [`mjcf`] (scene XML) → [`sim::Sim`]
//! (MuJoCo model + data, indices resolved once) → controllers ([`gait`], [`rollout`]).

pub mod attitude;
pub mod gait;
pub mod kinematics;
pub mod mjcf;
pub mod params;
pub mod robot;
pub mod rollout;
pub mod scene;
pub mod servo_response;
pub mod sim;

pub use robot::RobotSpec;
pub use sim::{Sim, SimError};
