//! The JSON sidecar beside a height-map PNG (`map.json` for `map.png`): the physical scale, in MuJoCo's terms.
//!
//! ```json
//! { "size": [3.0, 2.0, 0.27, 0.1], "pos": [2.0, 0.0, -0.22], "rows": 201, "cols": 301 }
//! ```
//! `size` is exactly `<hfield size="radius_x radius_y elevation_z base_z">` and `pos` the hfield geom's position,
//! so grey level g of a b-bit image is the world height `pos[2] + g / (2^b − 1) · size[2]` and the map spans
//! `pos[0] ± size[0]` by `pos[1] ± size[1]`. Image row 0 (the top) is the +y edge and column 0 the −x edge: the
//! picture is a top view with x to the right and y up, which is also how MuJoCo reads a PNG given as
//! `<hfield file=...>` (it flips the image rows into its row-0-at-−y data). `rows`/`cols` are optional (a
//! hand-written sidecar for the paper's images may omit them); when present they must match the image.
//! `obstacles` lists the generated terrain's hills and pits (their ground truth, as [`crate::Obstacle`]
//! serialises it: `{"kind": "pit", "centre_m": [1.2, 0.1], ...}`), in order along +x; absent without any.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{Result, TerrainError};
use crate::heightmap::Heightmap;
use crate::spec::{Obstacle, Terrain};

/// What the sidecar's `convention` field says, for a reader without this crate.
pub const CONVENTION: &str = "height = pos[2] + grey/(2^bits-1)*size[2]; size = MuJoCo <hfield size> \
[radius_x, radius_y, elevation_z, base_z]; pos = hfield geom pos; image top row = +y edge, left column = -x edge";

/// Physical scale of a height-map image; see the module doc.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sidecar {
    /// MuJoCo `<hfield size>`: `[radius_x, radius_y, elevation_z, base_z]` [m], all positive.
    pub size: [f64; 4],
    /// World position of the hfield geom [m]: map centre (x, y) and the height of grey level 0.
    pub pos: [f64; 3],
    /// Image height in pixels (vertices along y), if recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rows: Option<usize>,
    /// Image width in pixels (vertices along x), if recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cols: Option<usize>,
    /// Free-text statement of the convention (informational).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub convention: Option<String>,
    /// Ground truth of the terrain's hills and pits, in order along +x; empty (and not written) without any.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub obstacles: Vec<Obstacle>,
}

impl Sidecar {
    /// The scale that stores `map` with its full height range over the grey levels (that of
    /// [`Heightmap::to_mujoco_hfield`]).
    pub fn for_heightmap(map: &Heightmap) -> Self {
        let f = map.to_mujoco_hfield();
        Self {
            size: f.size,
            pos: f.geom_pos,
            rows: Some(map.rows()),
            cols: Some(map.cols()),
            convention: Some(CONVENTION.to_string()),
            obstacles: Vec::new(),
        }
    }

    /// The scale of [`Sidecar::for_heightmap`] plus the terrain's obstacles.
    pub fn for_terrain(terrain: &Terrain) -> Self {
        Self { obstacles: terrain.obstacles.clone(), ..Self::for_heightmap(&terrain.heightmap) }
    }

    /// The sidecar path for a PNG path: `map.png` → `map.json`.
    pub fn path_for(png: &Path) -> PathBuf {
        png.with_extension("json")
    }

    /// Checks the fields; errors name `path` and the field.
    pub fn validate(&self, path: &Path) -> Result<()> {
        let names = ["size[0] (radius_x)", "size[1] (radius_y)", "size[2] (elevation_z)", "size[3] (base_z)"];
        for (v, name) in self.size.iter().zip(names) {
            if !(v.is_finite() && *v > 0.0 && *v <= 1e4) {
                return Err(sidecar_error(path, name, format!("{v} must be a positive size in metres")));
            }
        }
        for (i, v) in self.pos.iter().enumerate() {
            if !v.is_finite() || v.abs() > 1e6 {
                return Err(sidecar_error(
                    path,
                    &format!("pos[{i}]"),
                    format!("{v} is not a finite position"),
                ));
            }
        }
        for (field, n) in [("rows", self.rows), ("cols", self.cols)] {
            if n.is_some_and(|n| n < 2) {
                return Err(sidecar_error(path, field, "needs at least 2 pixels"));
            }
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            let [x, y] = o.centre_m();
            let r = o.footprint_radius_m();
            if !(x.is_finite() && y.is_finite() && r.is_finite() && r > 0.0) {
                let reason = format!("centre ({x}, {y}) and footprint radius {r} must be finite, radius > 0");
                return Err(sidecar_error(path, &format!("obstacles[{i}]"), reason));
            }
        }
        Ok(())
    }

    /// Parses and validates sidecar JSON; `path` is used in errors.
    pub fn from_json(text: &str, path: &Path) -> Result<Self> {
        let sidecar: Sidecar =
            serde_json::from_str(text).map_err(|e| sidecar_error(path, "-", e.to_string()))?;
        sidecar.validate(path)?;
        Ok(sidecar)
    }

    /// Reads and validates a sidecar file.
    pub fn read(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| TerrainError::Io {
            action: "read sidecar",
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_json(&text, path)
    }

    /// Pretty JSON text.
    pub fn to_json(&self) -> String {
        // Serialising plain numbers and strings cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

fn sidecar_error(path: &Path, field: &str, reason: impl Into<String>) -> TerrainError {
    TerrainError::Sidecar { path: path.to_path_buf(), field: field.to_string(), reason: reason.into() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_and_missing_sizes_are_named() {
        let p = Path::new("maps/a.json");
        let e = Sidecar::from_json(r#"{"size": [1, -2, 0.3, 0.1], "pos": [0, 0, 0]}"#, p).expect_err("neg");
        let msg = e.to_string();
        assert!(msg.contains("maps/a.json") && msg.contains("size[1]"), "{msg}");
        let e = Sidecar::from_json(r#"{"size": [1, 2, 0, 0.1], "pos": [0, 0, 0]}"#, p).expect_err("zero");
        assert!(e.to_string().contains("elevation_z"), "{e}");
        let e = Sidecar::from_json(r#"{"pos": [0, 0, 0]}"#, p).expect_err("missing");
        assert!(e.to_string().contains("size"), "{e}");
        let e = Sidecar::from_json(r#"{"size": [1, 2, 1, 1], "pos": [0, 0, 0], "scale": 2}"#, p)
            .expect_err("unk");
        assert!(e.to_string().contains("scale"), "{e}");
        let ok =
            Sidecar::from_json(r#"{"size": [1.84, 1.2, 0.6, 0.1], "pos": [0, 0, -0.3]}"#, p).expect("ok");
        assert_eq!(ok.rows, None);
    }
}
