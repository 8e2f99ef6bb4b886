//! Training and evaluation runs: typed configs, the learners behind one interface, the
//! training driver (logs, checkpoints, resume, periodic held-out evaluation, best policy),
//! and deterministic evaluation of policies and the tripod baseline.

pub mod adapter;
pub mod artifacts;
pub mod bench;
pub mod blind;
pub mod config;
pub mod distill;
pub mod driver;
pub mod evaluate;
pub mod frame_check;
pub mod guide;
pub mod handover;
pub mod init_actor;
pub mod kept;
pub mod learner;
pub mod runlog;
pub mod sim_robot;
pub mod staged;
pub mod teacher;

pub use config::{Algo, TrainConfig};
pub use driver::{train, RunSummary};
pub use staged::train_staged;

use std::path::{Path, PathBuf};

/// Errors of training and evaluation runs.
#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    /// A config file that does not parse or validate.
    #[error("config `{path}`: {reason}")]
    Config {
        /// The file.
        path: PathBuf,
        /// What is wrong (names the key).
        reason: String,
    },
    /// A file operation failed (the cause follows in the error chain).
    #[error("cannot access `{path}`")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// Serialisation failed.
    #[error("serialise: {0}")]
    Serialize(String),
    /// The environment failed.
    #[error(transparent)]
    Env(#[from] hexapod_env::EnvError),
    /// The learner could not be built.
    #[error(transparent)]
    Rl(#[from] hexapod_rl::RlError),
    /// The off-policy trainer could not start (replay config or env reset).
    #[error(transparent)]
    OffPolicyInit(#[from] hexapod_rl::offpolicy::OffPolicyInitError<hexapod_env::EnvError>),
    /// A checkpoint or policy file problem.
    #[error(transparent)]
    Checkpoint(#[from] hexapod_rl::CheckpointError),
    /// An evaluation problem.
    #[error(transparent)]
    Eval(#[from] hexapod_eval::EvalError),
    /// Logging failed.
    #[error(transparent)]
    Log(#[from] hexapod_log::LogError),
    /// A scripted controller failed.
    #[error("controller: {0}")]
    Controller(String),
}

impl TrainError {
    /// An I/O error on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io { path: path.to_path_buf(), source }
    }
}
