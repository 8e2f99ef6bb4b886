//! MJCF generation and MuJoCo access for the robot of `hexapod-gait` (re-exported here as
//! [`robot`], [`kinematics`] and [`gait`]), and the scripted gait's rollouts.
//!
//! Data path: [`robot::RobotSpec`] (typed numbers) → [`mjcf`] (scene XML) → [`sim::Sim`]
//! (MuJoCo model + data, indices resolved once) → controllers ([`gait`], [`rollout`]).

pub mod attitude;
pub mod mjcf;
pub mod params;
pub mod rollout;
pub mod scene;
pub mod servo_response;
pub mod sim;

pub use hexapod_gait::tripod as gait;
pub use hexapod_gait::{kinematics, robot};
pub use robot::RobotSpec;
pub use sim::{Sim, SimError};
