//! The MDP the learners train on: blind observation (eq. 12), joint-target action (eq. 13),
//! the paper's rewards (eq. 14–18), the three tasks, and a deterministic vector env.
//!
//! [`HexapodEnv`] follows Gymnasium's semantics: `reset(seed)` → observation;
//! `step(action)` → observation, reward, `terminated` (fall or physics divergence: do not
//! bootstrap) and `truncated` (time limit: bootstrap), and an `info` with every reward term
//! and the measurements the evaluator needs.

pub mod action;
pub mod bench;
pub mod config;
pub mod curriculum;
pub mod detour;
mod env;
pub mod mirror;
pub mod obs;
pub mod privileged;
pub mod randomize;
pub mod reflex;
pub mod reward;
pub mod steering;
mod step;
pub mod task;
pub mod vec_env;
mod vec_worker;
pub mod velocity_check;
pub mod velocity_estimate;

pub use hexapod_gait::prior as gait_prior;
pub use hexapod_gait::{steer, terrain_follow};

pub use config::EnvConfig;
pub use env::HexapodEnv;
pub use step::{Step, StepInfo, StepResult};
pub use task::TaskKind;
pub use vec_env::VecEnv;

/// Errors of the environment.
#[derive(Debug, thiserror::Error)]
pub enum EnvError {
    /// A config value out of range.
    #[error("config field `{field}` = {value} outside [{lo}, {hi}]")]
    Config {
        /// Dotted field name.
        field: &'static str,
        /// Its value.
        value: f64,
        /// Lower bound.
        lo: f64,
        /// Upper bound.
        hi: f64,
    },
    /// An action with a NaN or infinity.
    #[error("action[{index}] = {value} is not finite")]
    NonFiniteAction {
        /// Index of the first bad entry.
        index: usize,
        /// The value.
        value: f32,
    },
    /// An action of the wrong width.
    #[error("action has {got} values, expected {expected}")]
    ActionSize {
        /// Width given.
        got: usize,
        /// The env's action width.
        expected: usize,
    },
    /// Actions for the wrong number of environments.
    #[error("got {got} action values for {envs} environments × {act_dim}")]
    BatchSize {
        /// Values given.
        got: usize,
        /// Environments.
        envs: usize,
        /// The env's action width.
        act_dim: usize,
    },
    /// The terrain could not be generated.
    #[error("terrain: {0}")]
    Terrain(#[from] hexapod_terrain::TerrainError),
    /// The simulation could not be built.
    #[error("simulation: {0}")]
    Sim(#[from] hexapod_sim::SimError),
    /// A bad gait prior (parameter out of range, unreachable target).
    #[error("{0}")]
    Gait(String),
    /// A bad `[env.randomize]` range (the message names the key).
    #[error("{0}")]
    Randomize(String),
    /// A vector-env worker thread died.
    #[error("{0}")]
    Worker(String),
    /// `step` before `reset`.
    #[error("step called before reset")]
    NotReset,
}

impl From<hexapod_gait::GaitError> for EnvError {
    fn from(e: hexapod_gait::GaitError) -> Self {
        EnvError::Gait(e.0)
    }
}
