//! The crate's one error type. Every variant names what it concerns: the parameter (as the dotted key that
//! `--set` takes), the file, or the sidecar field.

use std::path::PathBuf;

/// Everything that can go wrong while generating, converting, reading or writing terrain.
#[derive(Debug, thiserror::Error)]
pub enum TerrainError {
    /// A parameter is outside its documented range (`field` is the dotted key, e.g. `hill.height_m`).
    #[error("invalid parameter `{field}` = {value}: {reason}")]
    Param {
        /// Dotted parameter key, as accepted by [`crate::apply_overrides`].
        field: String,
        /// The offending value, formatted.
        value: String,
        /// What the allowed range is.
        reason: String,
    },
    /// A `key=value` override could not be parsed or applied.
    #[error("invalid override `{key}`: {reason}")]
    Override {
        /// The key as given on the command line.
        key: String,
        /// Why it was rejected.
        reason: String,
    },
    /// A height map's dimensions, extent or data are inconsistent.
    #[error("invalid height map: {0}")]
    Heightmap(String),
    /// A PNG file could not be decoded or is not a usable height map.
    #[error("height-map PNG {}: {reason}", path.display())]
    Png {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// A sidecar file is unreadable or one of its fields is out of range.
    #[error("sidecar {}: field `{field}`: {reason}", path.display())]
    Sidecar {
        /// The sidecar file.
        path: PathBuf,
        /// The field (or `-` where the JSON itself is malformed).
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// An I/O operation on a file failed.
    #[error("cannot {action} {}: {source}", path.display())]
    Io {
        /// What was being done (`read`, `write`, `rename`, ...).
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
}

/// Result alias for this crate.
pub type Result<T> = std::result::Result<T, TerrainError>;

impl TerrainError {
    /// A [`TerrainError::Param`] for `field` holding `value`.
    pub(crate) fn param(field: &str, value: impl std::fmt::Display, reason: impl Into<String>) -> Self {
        TerrainError::Param { field: field.to_string(), value: value.to_string(), reason: reason.into() }
    }
}

/// Checks that a finite `value` lies in `[lo, hi]`, naming `field` otherwise.
pub(crate) fn check_range(field: &str, value: f64, lo: f64, hi: f64) -> Result<()> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(TerrainError::param(field, value, format!("must be a finite number in [{lo}, {hi}]")))
    }
}
