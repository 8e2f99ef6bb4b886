//! Evaluation of the hexapod's episodes: metrics from per-step traces, statistics over episodes, the paper's
//! figures (PNG + SVG) and a report page that puts the measured numbers next to the paper's.
//!
//! Pure Rust, no MuJoCo: the environment fills a [`Trace`], everything here works from that.
//!
//! The data path: [`Trace`] (one per episode, CSV via [`Trace::write_csv`]) + [`Obstacle`] →
//! [`episode_metrics`] → [`EvalFile`] (episodes + [`summarise`]d statistics, the eval JSON) →
//! [`report::write_report`] (figures + `report.md`, next to [`paper::PaperResults`]).
//!
//! Conventions: SI units everywhere except `vertical_std_mm`; key names carry their unit; "along" / "lateral"
//! are measured in the start-heading frame (origin at the first torso position, x along `start_yaw`); every
//! file is written atomically (temp + rename, [`io::write_atomic`]); figures use the shipped DejaVu Sans, so no
//! system fonts are needed.
#![warn(missing_docs)]

pub mod error;
pub mod figures;
pub mod io;
pub mod metrics;
pub mod obstacle;
pub mod paper;
pub mod report;
pub mod stats;
pub mod summary;
pub mod trace;

pub use error::{EvalError, Result};
pub use metrics::{episode_metrics, EpisodeMetrics, MetricParams, Task};
pub use obstacle::Obstacle;
pub use summary::{summarise, EvalFile, Stat, Summary};
pub use trace::{Trace, TraceRow};
