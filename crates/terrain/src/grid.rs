//! The extent and resolution shared by every generator.

use serde::{Deserialize, Serialize};

use crate::error::{check_range, Result, TerrainError};
use crate::heightmap::{check_dims, Heightmap};

/// Extent and spacing of a generated map [m]. The robot spawns at the origin heading +x, so the default map runs
/// from 1 m behind it to 5 m ahead: a 10 s walk at 0.4 m/s is 4 m, plus 1 m margin; ±2 m sideways covers the
/// paper's ±25 cm path spread and a detour around an obstacle. At 2 cm that is 301 × 201 vertices, fewer than the
/// 400 × 400 field on which ~33 k physics steps/s were measured.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GridParams {
    /// World x of the back edge [m]; default −1.0. Range [−50, 50], below `x_max_m`.
    pub x_min_m: f64,
    /// World x of the front edge [m]; default 5.0. Range [−50, 50].
    pub x_max_m: f64,
    /// Half width along y [m]: the map spans y ∈ [−half_width_m, half_width_m]; default 2.0. Range [0.1, 25].
    pub half_width_m: f64,
    /// Vertex spacing [m]; default 0.02 (≤ 2 cm, so a 12 mm foot sees the relief). Range [0.002, 0.02]. The
    /// vertex count per axis is rounded, so the actual spacing is span/(n−1), within half a cell of this.
    pub cell_m: f64,
}

impl Default for GridParams {
    fn default() -> Self {
        Self { x_min_m: -1.0, x_max_m: 5.0, half_width_m: 2.0, cell_m: 0.02 }
    }
}

impl GridParams {
    /// Checks every field; `prefix` is the dotted key of this table (e.g. `grid`).
    pub fn validate(&self, prefix: &str) -> Result<()> {
        let key = |f: &str| format!("{prefix}.{f}");
        check_range(&key("x_min_m"), self.x_min_m, -50.0, 50.0)?;
        check_range(&key("x_max_m"), self.x_max_m, -50.0, 50.0)?;
        check_range(&key("half_width_m"), self.half_width_m, 0.1, 25.0)?;
        check_range(&key("cell_m"), self.cell_m, 0.002, 0.02)?;
        if self.x_max_m - self.x_min_m < 0.2 {
            return Err(TerrainError::param(
                &key("x_max_m"),
                self.x_max_m,
                "must exceed x_min_m by at least 0.2 m",
            ));
        }
        let (rows, cols) = self.dims();
        check_dims(rows, cols).map_err(|e| TerrainError::param(&key("cell_m"), self.cell_m, e.to_string()))
    }

    /// `(rows, cols)`: vertices along y and along x.
    pub fn dims(&self) -> (usize, usize) {
        let n = |span: f64| (span / self.cell_m).round().max(1.0) as usize + 1;
        (n(2.0 * self.half_width_m), n(self.x_max_m - self.x_min_m))
    }

    /// Map centre in world (x, y) [m].
    pub fn centre(&self) -> [f64; 2] {
        [0.5 * (self.x_min_m + self.x_max_m), 0.0]
    }

    /// Half-extents (x, y) [m].
    pub fn half_size(&self) -> [f64; 2] {
        [0.5 * (self.x_max_m - self.x_min_m), self.half_width_m]
    }

    /// Whether `(x, y)` lies at least `margin` inside the map.
    pub fn inside(&self, x: f64, y: f64, margin: f64) -> bool {
        x >= self.x_min_m + margin && x <= self.x_max_m - margin && y.abs() <= self.half_width_m - margin
    }

    /// A map on this grid with heights `f(x, y)`.
    pub fn build(&self, f: impl FnMut(f64, f64) -> f64) -> Result<Heightmap> {
        let (rows, cols) = self.dims();
        Heightmap::from_fn(rows, cols, self.centre(), self.half_size(), f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_grid_is_301_by_201_at_2_cm() {
        let g = GridParams::default();
        g.validate("grid").expect("defaults are valid");
        assert_eq!(g.dims(), (201, 301));
        let m = g.build(|_, _| 0.0).expect("builds");
        assert!((m.dx() - 0.02).abs() < 1e-12 && (m.dy() - 0.02).abs() < 1e-12);
        assert_eq!(m.x_range(), [-1.0, 5.0]);
        assert_eq!(m.y_range(), [-2.0, 2.0]);
    }

    #[test]
    fn coarse_cells_and_inverted_extent_are_rejected() {
        let g = GridParams { cell_m: 0.05, ..GridParams::default() };
        let e = g.validate("grid").expect_err("too coarse");
        assert!(e.to_string().contains("grid.cell_m"), "{e}");
        let g = GridParams { x_max_m: -2.0, ..GridParams::default() };
        assert!(g.validate("grid").expect_err("inverted").to_string().contains("grid.x_max_m"));
        let g = GridParams { cell_m: 0.002, half_width_m: 25.0, ..GridParams::default() };
        assert!(g.validate("grid").expect_err("too many vertices").to_string().contains("grid.cell_m"));
    }
}
