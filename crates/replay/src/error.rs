//! The crate's one error type; every variant that touches a file names it.

use std::path::PathBuf;

/// Result with [`ReplayError`].
pub type Result<T> = std::result::Result<T, ReplayError>;

/// What can go wrong while recording, reading or writing a replay.
#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    /// A file could not be read or written.
    #[error("{action} `{path}`: {source}")]
    Io {
        /// What was being done.
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A body-pose CSV is malformed.
    #[error("body poses `{path}` line {line}: {reason}")]
    Format {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// The inputs do not fit together (no frames, body names that differ from the model, ...).
    #[error("invalid replay input: {0}")]
    Input(String),
    /// A lower layer failed (trace, terrain, model, PNG encoding).
    #[error("{0}")]
    Other(String),
}

impl ReplayError {
    /// An I/O error on `path`.
    pub fn io(action: &'static str, path: &std::path::Path, source: std::io::Error) -> Self {
        Self::Io { action, path: path.to_path_buf(), source }
    }
}
