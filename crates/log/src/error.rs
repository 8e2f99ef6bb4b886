//! The crate's one error type. Every variant names the file it concerns.

use std::path::PathBuf;

/// Result with [`LogError`].
pub type Result<T> = std::result::Result<T, LogError>;

/// What can go wrong while writing or reading run logs.
#[derive(Debug, thiserror::Error)]
pub enum LogError {
    /// A file or folder could not be created, opened, written or read.
    #[error("cannot {action} `{path}`: {source}")]
    Io {
        /// What was being done ("create", "append to", "read", ...).
        action: &'static str,
        /// The file or folder concerned.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A fresh (non-resumed) run was pointed at a folder that already holds scalars; nothing was touched.
    #[error("`{path}` already holds logged scalars; resume the run or choose another folder")]
    AlreadyExists {
        /// The existing scalar file.
        path: PathBuf,
    },
    /// A line of a CSV or JSON-lines file is malformed (other than a truncated last line, which is skipped).
    #[error("`{path}` line {line}: {reason}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong with it.
        reason: String,
    },
    /// A record of a TensorBoard event file is corrupt (bad checksum or undecodable protobuf).
    #[error("`{path}` record at byte {offset}: {reason}")]
    Record {
        /// The event file.
        path: PathBuf,
        /// Byte offset of the record's length header.
        offset: u64,
        /// What is wrong with it.
        reason: String,
    },
}

impl LogError {
    /// A [`LogError::Io`] for `path`.
    pub fn io(action: &'static str, path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io { action, path: path.into(), source }
    }

    /// A [`LogError::Parse`] for line `line` (1-based) of `path`.
    pub fn parse(path: impl Into<PathBuf>, line: usize, reason: impl ToString) -> Self {
        Self::Parse { path: path.into(), line, reason: reason.to_string() }
    }
}
