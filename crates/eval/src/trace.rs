//! The per-step trace of one episode, as the environment records it, and its CSV form.
//!
//! CSV layout (one file per episode): a first comment line with the episode constants,
//! `# hexapod-trace v1; dt_s=0.02; v_target_mps=0.4; start_yaw_rad=0; fell=false`, then a header whose every
//! column carries its unit, then one row per control step:
//!
//! | columns | meaning |
//! |---|---|
//! | `t_s` | time since reset [s] |
//! | `x_m, y_m, z_m` | torso position in the world [m] |
//! | `roll_rad, pitch_rad, yaw_rad` | torso attitude [rad] |
//! | `speed_mps` | torso forward speed along the start heading [m/s] |
//! | `vert_acc_mps2` | torso vertical acceleration [m/s²] |
//! | `ground_z_m` | terrain height under the torso [m] |
//! | `foot0_x_m, foot0_y_m … foot5_y_m` | world foot positions, in the environment's leg order [m] |
//! | `q00_rad … q17_rad` | joint angles, in the environment's joint order [rad] |
//!
//! Numbers are written with Rust's shortest round-trip formatting, so write → read is exact.

use std::fmt::Write as _;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{EvalError, Result};
use crate::io::{read_text, write_atomic};

/// Number of legs (and feet).
pub const N_FEET: usize = 6;
/// Number of actuated joints.
pub const N_JOINTS: usize = 18;
/// Columns of one CSV row.
const N_COLS: usize = 10 + 2 * N_FEET + N_JOINTS;
/// First token of the metadata line; bumped when the layout changes.
const MAGIC: &str = "hexapod-trace v1";

/// One control step of an episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TraceRow {
    /// Time since reset [s].
    pub t: f64,
    /// Torso world position (x, y, z) [m].
    pub pos: [f64; 3],
    /// Torso roll, pitch, yaw [rad].
    pub rpy: [f64; 3],
    /// Torso forward speed along the start heading [m/s].
    pub speed: f64,
    /// Torso vertical acceleration [m/s²].
    pub vert_acc: f64,
    /// World (x, y) of each foot [m], in the environment's leg order.
    pub feet_xy: [[f64; 2]; N_FEET],
    /// Terrain height under the torso [m].
    pub ground_z: f64,
    /// Joint angles [rad], in the environment's joint order.
    pub joints: [f64; N_JOINTS],
}

/// A whole episode: the constants and one [`TraceRow`] per control step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// Control period [s].
    pub dt: f64,
    /// Target forward speed [m/s].
    pub v_target: f64,
    /// Torso yaw at reset [rad]; "forward" and "lateral" are measured in this heading.
    pub start_yaw: f64,
    /// The steps, in time order.
    pub rows: Vec<TraceRow>,
    /// Whether the episode ended in a fall.
    pub fell: bool,
}

/// The start-heading frame: origin at the first torso position, x along `start_yaw`, y to its left.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartFrame {
    /// World (x, y) of the origin [m].
    pub origin: [f64; 2],
    /// Heading of the x axis [rad].
    pub yaw: f64,
}

impl StartFrame {
    /// World (x, y) → (along, lateral) [m].
    pub fn to_local(&self, p: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.yaw.sin_cos();
        let (dx, dy) = (p[0] - self.origin[0], p[1] - self.origin[1]);
        [c * dx + s * dy, -s * dx + c * dy]
    }
}

impl Trace {
    /// Checks that the trace can be measured: at least one row, `dt` > 0, every number finite.
    pub fn validate(&self) -> Result<()> {
        if self.rows.is_empty() {
            return Err(EvalError::Input("trace has no rows".into()));
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(EvalError::Input(format!("trace dt must be > 0, got {}", self.dt)));
        }
        for (i, row) in self.rows.iter().enumerate() {
            if !row_values(row).iter().all(|v| v.is_finite()) {
                return Err(EvalError::Input(format!("trace row {i} holds a non-finite value")));
            }
        }
        Ok(())
    }

    /// The start-heading frame (origin at the first row's torso). `None` for an empty trace.
    pub fn start_frame(&self) -> Option<StartFrame> {
        let first = self.rows.first()?;
        Some(StartFrame { origin: [first.pos[0], first.pos[1]], yaw: self.start_yaw })
    }

    /// The CSV text (see the module doc).
    pub fn to_csv(&self) -> String {
        let mut out = String::with_capacity(64 + self.rows.len() * N_COLS * 12);
        let _ = writeln!(
            out,
            "# {MAGIC}; dt_s={}; v_target_mps={}; start_yaw_rad={}; fell={}",
            self.dt, self.v_target, self.start_yaw, self.fell
        );
        out.push_str(&header().join(","));
        out.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = row_values(row).iter().map(|v| v.to_string()).collect();
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }

    /// Writes the CSV atomically.
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        write_atomic(path, self.to_csv().as_bytes())
    }

    /// Reads a CSV written by [`Trace::write_csv`].
    pub fn read_csv(path: &Path) -> Result<Self> {
        Self::from_csv(&read_text(path)?, path)
    }

    /// Parses CSV text; `path` only names the source in errors.
    pub fn from_csv(text: &str, path: &Path) -> Result<Self> {
        let bad = |line: usize, reason: String| EvalError::TraceFormat { path: path.into(), line, reason };
        let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim_end_matches('\r')));
        let (n, meta) = lines.next().ok_or_else(|| bad(1, "empty file".into()))?;
        let mut trace = parse_meta(meta).map_err(|r| bad(n, r))?;
        let (n, head) = lines.next().ok_or_else(|| bad(2, "missing header".into()))?;
        if head.split(',').map(str::trim).ne(header().iter().map(String::as_str)) {
            return Err(bad(n, format!("header differs from the expected `{}`", header().join(","))));
        }
        for (n, line) in lines.filter(|(_, l)| !l.trim().is_empty()) {
            trace.rows.push(parse_row(line).map_err(|r| bad(n, r))?);
        }
        Ok(trace)
    }
}

/// The CSV header, units in the names.
pub fn header() -> Vec<String> {
    let mut h: Vec<String> = [
        "t_s",
        "x_m",
        "y_m",
        "z_m",
        "roll_rad",
        "pitch_rad",
        "yaw_rad",
        "speed_mps",
        "vert_acc_mps2",
        "ground_z_m",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for i in 0..N_FEET {
        h.push(format!("foot{i}_x_m"));
        h.push(format!("foot{i}_y_m"));
    }
    h.extend((0..N_JOINTS).map(|j| format!("q{j:02}_rad")));
    h
}

/// A row's numbers in header order.
fn row_values(r: &TraceRow) -> Vec<f64> {
    let mut v = vec![r.t, r.pos[0], r.pos[1], r.pos[2], r.rpy[0], r.rpy[1], r.rpy[2], r.speed, r.vert_acc];
    v.push(r.ground_z);
    v.extend(r.feet_xy.iter().flatten());
    v.extend(r.joints);
    v
}

fn parse_row(line: &str) -> std::result::Result<TraceRow, String> {
    let v: Vec<f64> = line
        .split(',')
        .enumerate()
        .map(|(i, c)| c.trim().parse::<f64>().map_err(|e| format!("column {} `{}`: {e}", i + 1, c.trim())))
        .collect::<std::result::Result<_, _>>()?;
    if v.len() != N_COLS {
        return Err(format!("{} columns, expected {N_COLS}", v.len()));
    }
    let mut feet_xy = [[0.0; 2]; N_FEET];
    for (i, f) in feet_xy.iter_mut().enumerate() {
        *f = [v[10 + 2 * i], v[11 + 2 * i]];
    }
    let mut joints = [0.0; N_JOINTS];
    joints.copy_from_slice(&v[10 + 2 * N_FEET..]);
    Ok(TraceRow {
        t: v[0],
        pos: [v[1], v[2], v[3]],
        rpy: [v[4], v[5], v[6]],
        speed: v[7],
        vert_acc: v[8],
        ground_z: v[9],
        feet_xy,
        joints,
    })
}

fn parse_meta(line: &str) -> std::result::Result<Trace, String> {
    let body =
        line.strip_prefix('#').map(str::trim).ok_or("first line must be the `# hexapod-trace` line")?;
    let mut parts = body.split(';').map(str::trim);
    if parts.next() != Some(MAGIC) {
        return Err(format!("first line must start with `# {MAGIC}`"));
    }
    let mut t = Trace { dt: f64::NAN, v_target: f64::NAN, start_yaw: 0.0, rows: Vec::new(), fell: false };
    for kv in parts.filter(|p| !p.is_empty()) {
        let (k, v) = kv.split_once('=').ok_or_else(|| format!("`{kv}` is not key=value"))?;
        let num = || v.parse::<f64>().map_err(|e| format!("`{k}`: {e}"));
        match k {
            "dt_s" => t.dt = num()?,
            "v_target_mps" => t.v_target = num()?,
            "start_yaw_rad" => t.start_yaw = num()?,
            "fell" => t.fell = v.parse().map_err(|e| format!("`fell`: {e}"))?,
            _ => return Err(format!("unknown key `{k}`")),
        }
    }
    if t.dt.is_nan() || t.v_target.is_nan() {
        return Err("`dt_s` and `v_target_mps` are required".into());
    }
    Ok(t)
}
