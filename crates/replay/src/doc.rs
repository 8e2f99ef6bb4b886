//! The data blob of a replay page: the robot model, the terrains (heights quantised to u16) and,
//! per run, the body poses, foot contacts and the overlay's numbers as base64 arrays.

use hexapod_eval::Trace;
use hexapod_terrain::Heightmap;
use serde::Serialize;

use crate::b64;
use crate::error::{ReplayError, Result};
use crate::frames::BodyFrames;
use crate::model::RobotModel;

/// One recorded episode of one controller.
#[derive(Debug, Clone)]
pub struct ReplayRun {
    /// Controller name shown in the overlay (`sac`, `tripod`, ...).
    pub name: String,
    /// The evaluator's per-step trace (speed, roll, pitch for the overlay).
    pub trace: Trace,
    /// Body poses of every control step.
    pub frames: BodyFrames,
    /// The terrain it ran on.
    pub terrain: Heightmap,
}

/// How several runs share the screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Layout {
    /// Every robot on one terrain in one view (the runs must share the terrain).
    Overlay,
    /// One view per run, side by side, each following its own robot.
    Side,
}

impl Layout {
    /// `overlay` or `side`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "overlay" => Some(Self::Overlay),
            "side" => Some(Self::Side),
            _ => None,
        }
    }
}

/// A height field as the page receives it: vertex (r, c) at (x0 + c·dx, y0 + r·dy, z0 + q·zscale).
#[derive(Debug, Clone, Serialize)]
pub struct TerrainBlob {
    /// Vertex rows (along y).
    pub rows: usize,
    /// Vertex columns (along x).
    pub cols: usize,
    /// World x of column 0 [m].
    pub x0: f64,
    /// World y of row 0 [m].
    pub y0: f64,
    /// Column spacing [m].
    pub dx: f64,
    /// Row spacing [m].
    pub dy: f64,
    /// Height of level 0 [m].
    pub z0: f64,
    /// Metres per level.
    pub zscale: f64,
    /// Row-major u16 levels, base64.
    pub heights: String,
}

impl TerrainBlob {
    /// Quantise `map` to 16 bits over its own height range (error ≤ range / 131070).
    pub fn from_map(map: &Heightmap) -> Self {
        let r = map.height_range();
        let zscale = if r.max > r.min { (r.max - r.min) / 65535.0 } else { 1.0 };
        let q: Vec<u16> =
            map.heights().iter().map(|h| ((h - r.min) / zscale).round().clamp(0.0, 65535.0) as u16).collect();
        Self {
            rows: map.rows(),
            cols: map.cols(),
            x0: map.x_of_col(0),
            y0: map.y_of_row(0),
            dx: map.dx(),
            dy: map.dy(),
            z0: r.min,
            zscale,
            heights: b64::u16s(&q),
        }
    }
}

/// One run as the page receives it.
#[derive(Debug, Clone, Serialize)]
pub struct RunBlob {
    /// Controller name.
    pub name: String,
    /// Index into [`ReplayDoc::terrains`].
    pub terrain: usize,
    /// Whether the episode ended in a fall.
    pub fell: bool,
    /// Number of frames.
    pub frames: usize,
    /// Frame times [s], f32 base64.
    pub t: String,
    /// Poses, frame-major, 7 per body (x, y, z, qw, qx, qy, qz), f32 base64.
    pub poses: String,
    /// Foot-contact masks, one byte per frame, base64.
    pub contacts: String,
    /// Trace times [s], f32 base64.
    pub trace_t: String,
    /// Forward speed [m/s] per trace row, f32 base64.
    pub speed: String,
    /// Roll [rad] per trace row, f32 base64.
    pub roll: String,
    /// Pitch [rad] per trace row, f32 base64.
    pub pitch: String,
}

/// Everything the page shows.
#[derive(Debug, Clone, Serialize)]
pub struct ReplayDoc {
    /// Blob layout version.
    pub version: u32,
    /// Page title.
    pub title: String,
    /// Slider end: the longest run's last frame time [s].
    pub duration: f64,
    /// Control period [s] (the arrow keys' step).
    pub dt: f64,
    /// How the runs share the screen.
    pub layout: Layout,
    /// The robot, from the exported model.
    pub model: RobotModel,
    /// Distinct terrains.
    pub terrains: Vec<TerrainBlob>,
    /// The runs.
    pub runs: Vec<RunBlob>,
}

fn trace_column(trace: &Trace, f: impl Fn(&hexapod_eval::TraceRow) -> f64) -> String {
    b64::f32s(&trace.rows.iter().map(|r| f(r) as f32).collect::<Vec<_>>())
}

fn check_run(model: &RobotModel, run: &ReplayRun) -> Result<()> {
    let ctx = |e: String| ReplayError::Input(format!("run `{}`: {e}", run.name));
    run.frames.validate().map_err(|e| ctx(e.to_string()))?;
    run.trace.validate().map_err(|e| ctx(e.to_string()))?;
    if run.frames.bodies != model.bodies {
        return Err(ctx(format!(
            "recorded bodies {:?} differ from the model's {:?}",
            run.frames.bodies, model.bodies
        )));
    }
    let (tf, tt) = (run.frames.t[run.frames.len() - 1], run.trace.rows[run.trace.rows.len() - 1].t);
    if (tf - tt).abs() > 1e-6 {
        return Err(ctx(format!("last frame at {tf} s but the trace ends at {tt} s: not the same episode")));
    }
    Ok(())
}

impl ReplayDoc {
    /// Assemble the blob. Runs on equal height maps share one terrain; `Overlay` needs them all equal.
    pub fn build(title: &str, model: RobotModel, runs: &[ReplayRun], layout: Layout) -> Result<Self> {
        if runs.is_empty() {
            return Err(ReplayError::Input("no runs to replay".into()));
        }
        let mut maps: Vec<&Heightmap> = Vec::new();
        let mut blobs = Vec::with_capacity(runs.len());
        for run in runs {
            check_run(&model, run)?;
            let terrain = match maps.iter().position(|m| **m == run.terrain) {
                Some(i) => i,
                None => {
                    maps.push(&run.terrain);
                    maps.len() - 1
                }
            };
            let f = &run.frames;
            blobs.push(RunBlob {
                name: run.name.clone(),
                terrain,
                fell: run.trace.fell,
                frames: f.len(),
                t: b64::f32s(&f.t.iter().map(|t| *t as f32).collect::<Vec<_>>()),
                poses: b64::f32s(&f.poses),
                contacts: b64::encode(&f.contacts),
                trace_t: trace_column(&run.trace, |r| r.t),
                speed: trace_column(&run.trace, |r| r.speed),
                roll: trace_column(&run.trace, |r| r.rpy[0]),
                pitch: trace_column(&run.trace, |r| r.rpy[1]),
            });
        }
        if layout == Layout::Overlay && maps.len() > 1 {
            return Err(ReplayError::Input(format!(
                "the runs stand on {} different terrains; overlay needs one (use the side-by-side layout)",
                maps.len()
            )));
        }
        let duration = runs.iter().map(|r| r.frames.t[r.frames.len() - 1]).fold(0.0, f64::max);
        Ok(Self {
            version: 1,
            title: title.to_string(),
            duration,
            dt: runs[0].trace.dt,
            layout,
            model,
            terrains: maps.into_iter().map(TerrainBlob::from_map).collect(),
            runs: blobs,
        })
    }
}
