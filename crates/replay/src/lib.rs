//! A 3-D replay of recorded episodes in the browser.
//!
//! Data path: the compiled model of the exported MJCF ([`model::RobotModel`]: geom types, sizes,
//! colours per body) + the body poses recorded at every control step ([`frames::BodyFrames`]) +
//! the evaluator's trace and the episode's height field → [`doc::ReplayDoc`] (a compact data
//! blob) → [`html::page`] (one self-contained HTML file with three.js inlined). The same scene
//! gives the report's strip of frames ([`strip`]). The crate knows the trace and the recorded
//! poses; it knows nothing of training.

pub mod b64;
pub mod doc;
pub mod error;
pub mod frames;
pub mod html;
pub mod model;
pub mod raster;
pub mod strip;

pub use doc::{Layout, ReplayDoc, ReplayRun};
pub use error::{ReplayError, Result};
pub use frames::BodyFrames;
pub use model::RobotModel;

/// Largest page a 10-s episode may give [bytes] (the limit).
pub const MAX_PAGE_BYTES: usize = 5_000_000;
