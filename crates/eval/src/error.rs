//! The crate's one error type. Every variant that touches a file names it.

use std::path::PathBuf;

/// Result with [`EvalError`].
pub type Result<T> = std::result::Result<T, EvalError>;

/// What can go wrong while reading traces, computing metrics or writing figures and reports.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    /// A file could not be read, written or renamed.
    #[error("{action} `{path}`: {source}")]
    Io {
        /// What was being done ("cannot read", "cannot write", ...).
        action: &'static str,
        /// The file concerned.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A trace CSV is malformed.
    #[error("trace `{path}` line {line}: {reason}")]
    TraceFormat {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// A JSON or TOML file could not be parsed or produced.
    #[error("`{path}`: {reason}")]
    Parse {
        /// The file (or the embedded data's name).
        path: PathBuf,
        /// The parser's message.
        reason: String,
    },
    /// The input to a metric or a figure is unusable (empty trace, grid of the wrong size, ...).
    #[error("invalid input: {0}")]
    Input(String),
    /// Drawing a figure failed.
    #[error("cannot draw `{path}`: {reason}")]
    Plot {
        /// The figure file being drawn.
        path: PathBuf,
        /// The backend's message.
        reason: String,
    },
}

impl EvalError {
    /// An [`EvalError::Io`] for `path`.
    pub fn io(action: &'static str, path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io { action, path: path.into(), source }
    }

    /// An [`EvalError::Parse`] for `path`.
    pub fn parse(path: impl Into<PathBuf>, reason: impl ToString) -> Self {
        Self::Parse { path: path.into(), reason: reason.to_string() }
    }
}
