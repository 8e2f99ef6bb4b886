//! Body poses of every control step, as recorded while an episode runs, and their CSV form.
//!
//! CSV layout (`bodies.csv` in an eval folder): a first line `# hexapod-bodies v1`, a header
//! `t_s,contact_mask,<body>_x_m,<body>_y_m,<body>_z_m,<body>_qw,<body>_qx,<body>_qy,<body>_qz,…`
//! for every body in MuJoCo order, then one row per frame. `contact_mask` has bit k set when
//! foot k (the environment's leg order) touches the ground. Frame 0 is the state right after
//! reset (t = 0); frame k ≥ 1 follows control step k. Values are f32 written with Rust's
//! shortest round-trip formatting, so write → read is exact.

use std::fmt::Write as _;
use std::path::Path;

use hexapod_sim::Sim;

use crate::error::{ReplayError, Result};

/// Numbers per body and frame: position (x, y, z) [m], quaternion (w, x, y, z).
pub const POSE_LEN: usize = 7;
const MAGIC: &str = "# hexapod-bodies v1";
/// File name of episode 0's body poses in an eval folder.
pub const BODIES_FILE: &str = "bodies.csv";
const SUFFIXES: [&str; POSE_LEN] = ["x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"];

/// The recorded frames of one episode.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BodyFrames {
    /// Body names (MuJoCo order, world left out).
    pub bodies: Vec<String>,
    /// Time of each frame [s].
    pub t: Vec<f64>,
    /// Poses, frame-major: `poses[(f * bodies + b) * 7 ..][..7]`.
    pub poses: Vec<f32>,
    /// Foot-contact bit mask per frame.
    pub contacts: Vec<u8>,
}

impl BodyFrames {
    /// An empty recording for the bodies of `names`.
    pub fn new(bodies: Vec<String>) -> Self {
        Self { bodies, ..Self::default() }
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True when nothing is recorded.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Pose of body `b` in frame `f`.
    pub fn pose(&self, f: usize, b: usize) -> &[f32] {
        let i = (f * self.bodies.len() + b) * POSE_LEN;
        &self.poses[i..i + POSE_LEN]
    }

    /// Append the state of `sim` at time `t` [s] (`xpos`, `xquat` of every body; foot contacts).
    pub fn record(&mut self, sim: &Sim, t: f64) {
        let d = sim.data();
        let (xpos, xquat) = (d.xpos(), d.xquat());
        for b in 1..=self.bodies.len() {
            self.poses.extend(xpos[b].iter().chain(&xquat[b]).map(|v| *v as f32));
        }
        let idx = sim.indices();
        let ground = idx.ground_geom as i32;
        let mut mask = 0u8;
        for c in d.contact() {
            for (k, foot) in idx.foot_geoms.iter().enumerate() {
                let f = *foot as i32;
                if (c.geom[0] == f && c.geom[1] == ground) || (c.geom[1] == f && c.geom[0] == ground) {
                    mask |= 1 << k;
                }
            }
        }
        self.contacts.push(mask);
        self.t.push(t);
    }

    /// Checks the recording is usable: frames present, sizes consistent, numbers finite, time increasing.
    pub fn validate(&self) -> Result<()> {
        if self.is_empty() || self.bodies.is_empty() {
            return Err(ReplayError::Input("body poses hold no frames or no bodies".into()));
        }
        if self.poses.len() != self.len() * self.bodies.len() * POSE_LEN || self.contacts.len() != self.len()
        {
            return Err(ReplayError::Input("body poses: array sizes disagree with the frame count".into()));
        }
        if !self.poses.iter().all(|v| v.is_finite()) || !self.t.windows(2).all(|w| w[1] > w[0]) {
            return Err(ReplayError::Input("body poses: non-finite value or time not increasing".into()));
        }
        Ok(())
    }

    /// The CSV text (see the module doc).
    pub fn to_csv(&self) -> String {
        let mut out = String::with_capacity(64 + self.len() * (8 + self.bodies.len() * POSE_LEN * 11));
        let _ = writeln!(out, "{MAGIC}");
        out.push_str(&header(&self.bodies).join(","));
        out.push('\n');
        let n = self.bodies.len() * POSE_LEN;
        for (f, t) in self.t.iter().enumerate() {
            let _ = write!(out, "{t},{}", self.contacts[f]);
            for v in &self.poses[f * n..(f + 1) * n] {
                let _ = write!(out, ",{v}");
            }
            out.push('\n');
        }
        out
    }

    /// Writes the CSV.
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        std::fs::write(path, self.to_csv()).map_err(|e| ReplayError::io("cannot write", path, e))
    }

    /// Reads a CSV written by [`BodyFrames::write_csv`].
    pub fn read_csv(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| ReplayError::io("cannot read", path, e))?;
        Self::from_csv(&text, path)
    }

    /// Parses CSV text; `path` only names the source in errors.
    pub fn from_csv(text: &str, path: &Path) -> Result<Self> {
        let bad = |line: usize, reason: String| ReplayError::Format { path: path.into(), line, reason };
        let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim_end_matches('\r')));
        match lines.next() {
            Some((_, l)) if l.trim() == MAGIC => {}
            _ => return Err(bad(1, format!("first line must be `{MAGIC}`"))),
        }
        let (n, head) = lines.next().ok_or_else(|| bad(2, "missing header".into()))?;
        let bodies = bodies_of_header(head).map_err(|r| bad(n, r))?;
        let mut out = Self::new(bodies);
        let width = 2 + out.bodies.len() * POSE_LEN;
        for (n, line) in lines.filter(|(_, l)| !l.trim().is_empty()) {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != width {
                return Err(bad(n, format!("{} columns, expected {width}", cells.len())));
            }
            let num =
                |i: usize| cells[i].parse::<f64>().map_err(|e| bad(n, format!("column {}: {e}", i + 1)));
            out.t.push(num(0)?);
            out.contacts.push(cells[1].parse().map_err(|e| bad(n, format!("contact_mask: {e}")))?);
            for i in 2..width {
                out.poses.push(num(i)? as f32);
            }
        }
        out.validate().map_err(|e| bad(0, e.to_string()))?;
        Ok(out)
    }
}

/// The CSV header for `bodies`.
pub fn header(bodies: &[String]) -> Vec<String> {
    let mut h = vec!["t_s".to_string(), "contact_mask".to_string()];
    for b in bodies {
        h.extend(SUFFIXES.iter().map(|s| format!("{b}_{s}")));
    }
    h
}

fn bodies_of_header(head: &str) -> std::result::Result<Vec<String>, String> {
    let cells: Vec<&str> = head.split(',').map(str::trim).collect();
    if cells.len() < 2 + POSE_LEN
        || cells[..2] != ["t_s", "contact_mask"]
        || !(cells.len() - 2).is_multiple_of(POSE_LEN)
    {
        return Err("header must be `t_s,contact_mask,` then 7 columns per body".into());
    }
    let bodies: Vec<String> =
        cells[2..].chunks(POSE_LEN).map(|c| c[0].strip_suffix("_x_m").unwrap_or(c[0]).to_string()).collect();
    if header(&bodies).iter().map(String::as_str).ne(cells.iter().copied()) {
        return Err(format!("header differs from the expected `{}`", header(&bodies).join(",")));
    }
    Ok(bodies)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> BodyFrames {
        let mut f = BodyFrames::new(vec!["torso".into(), "lf_coxa".into()]);
        for k in 0..3 {
            f.t.push(k as f64 * 0.02);
            f.contacts.push(k as u8 * 5);
            f.poses.extend((0..14).map(|i| (i as f32 + 0.1) * (k as f32 + 1.0) / 7.0));
        }
        f
    }

    #[test]
    fn csv_round_trip_is_exact() {
        let f = sample();
        let back = BodyFrames::from_csv(&f.to_csv(), Path::new("x.csv")).expect("parse");
        assert_eq!(back, f);
    }

    #[test]
    fn bad_header_names_file_and_line() {
        let text = sample().to_csv().replace("lf_coxa_qz", "lf_coxa_qq");
        let e = BodyFrames::from_csv(&text, Path::new("b.csv")).expect_err("bad header").to_string();
        assert!(e.contains("b.csv") && e.contains("line 2"), "{e}");
    }

    #[test]
    fn short_row_is_an_error() {
        let mut text = sample().to_csv();
        text.push_str("0.06,0,1,2\n");
        let e = BodyFrames::from_csv(&text, Path::new("b.csv")).expect_err("short row").to_string();
        assert!(e.contains("line 6") && e.contains("columns"), "{e}");
    }
}
