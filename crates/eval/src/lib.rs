//! Evaluation of the hexapod's episodes: metrics from per-step traces, statistics over episodes, the paper's
//! figures (PNG + SVG) and a report page that puts our numbers next to the paper's.
//!
//! Pure Rust, no MuJoCo: the environment fills a [`Trace`], everything here works from that.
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
