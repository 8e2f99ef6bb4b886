//! What a report is made from.

use crate::figures::{AlgoCurves, HeightGrid};
use crate::obstacle::Obstacle;
use crate::summary::EvalFile;
use crate::trace::Trace;

/// One evaluation (one policy on one task), with an optional representative episode for the figures.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalRun {
    /// Row label in the tables and legend text (e.g. `SAC`, `tripod`).
    pub label: String,
    /// The eval JSON.
    pub eval: EvalFile,
    /// One episode's trace, for Figs. 9–15.
    pub trace: Option<Trace>,
    /// That episode's terrain, for Figs. 13–15.
    pub terrain: Option<HeightGrid>,
    /// That episode's obstacle.
    pub obstacle: Obstacle,
}

/// Everything a report can show; any part may be empty, and only the figures with data are drawn.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReportInputs {
    /// Page title.
    pub title: String,
    /// Training curves per algorithm, for Fig. 8.
    pub training: Vec<AlgoCurves>,
    /// Evaluations.
    pub runs: Vec<EvalRun>,
    /// 3-D replay pages and strips of frames already written next to the report.
    pub replays: Vec<ReplayLink>,
}

/// A replay page of one task (and its strip of frames), as a link from the report.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayLink {
    /// The task.
    pub task: crate::metrics::Task,
    /// Names of the controllers it shows.
    pub controllers: Vec<String>,
    /// The page, relative to the report.
    pub page: String,
    /// The strip of frames (PNG), relative to the report, and the time of each frame [s].
    pub strip: Option<(String, Vec<f64>)>,
}
