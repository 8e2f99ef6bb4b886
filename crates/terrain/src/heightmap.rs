//! A regular grid of terrain heights in metres, laid out exactly like a MuJoCo height field.
//!
//! # Conventions
//! - World frame: x forward (the robot spawns at the origin heading +x), y left, z up; metres.
//! - `heights` is row-major: element `(r, c)` is `heights[r * cols + c]`.
//! - Columns run along **x**, rows along **y**. Row 0 is the **−y** edge, column 0 the **−x** edge:
//!   `x(c) = centre_x − half_x + 2·half_x·c/(cols−1)`, `y(r) = centre_y − half_y + 2·half_y·r/(rows−1)`.
//!   This is MuJoCo's layout (`mj_rayHfield` puts vertex `(r, c)` at `(dx·c − size[0], dy·r − size[1])` in the
//!   geom frame, with `data[r·ncol + c]`), so `(rows, cols, heights)` copy straight into `hfield_data` once
//!   normalised (see [`crate::MujocoHfield`]); `half_x`, `half_y` are `<hfield size>`'s `radius_x`, `radius_y`
//!   and `(centre_x, centre_y)` is the hfield geom's `pos`.
//! - Heights are absolute world z of the surface.
//!
//! Between vertices the surface is interpolated bilinearly by [`Heightmap::height_at`]; MuJoCo itself
//! triangulates each cell along the `(r, c)–(r+1, c+1)` diagonal, which [`Heightmap::height_at_mujoco`] reproduces
//! (use it to compare against `mj_ray`). Slopes are measured as the steepest gradient of the bilinear surface in
//! a cell, which is the steepest of the four corner planes and so bounds both MuJoCo triangles.

use crate::error::{Result, TerrainError};

/// Largest accepted number of rows or of columns (also bounds PNGs that are read).
pub const MAX_SIDE: usize = 8192;
/// Largest accepted number of vertices (rows × cols), 4096².
pub const MAX_VERTICES: usize = 4096 * 4096;

/// Terrain heights on a regular grid; see the module doc for the axis and row conventions.
#[derive(Debug, Clone, PartialEq)]
pub struct Heightmap {
    rows: usize,
    cols: usize,
    centre: [f64; 2],
    half_size: [f64; 2],
    heights: Vec<f64>,
}

/// Minimum, maximum and mean of a height map's vertices, in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeightRange {
    /// Lowest vertex [m].
    pub min: f64,
    /// Highest vertex [m].
    pub max: f64,
    /// Mean over all vertices [m].
    pub mean: f64,
}

impl Heightmap {
    /// A height map from row-major `heights` (`rows × cols`, row 0 at −y), centred at `centre` (world x, y)
    /// with half-extents `half_size` = (`radius_x`, `radius_y`) in metres.
    pub fn new(
        rows: usize,
        cols: usize,
        centre: [f64; 2],
        half_size: [f64; 2],
        heights: Vec<f64>,
    ) -> Result<Self> {
        check_dims(rows, cols)?;
        if !(centre.iter().all(|v| v.is_finite())) {
            return Err(TerrainError::Heightmap(format!("centre {centre:?} is not finite")));
        }
        if !(half_size.iter().all(|v| v.is_finite() && *v > 0.0)) {
            return Err(TerrainError::Heightmap(format!("half size {half_size:?} must be positive")));
        }
        if heights.len() != rows * cols {
            return Err(TerrainError::Heightmap(format!(
                "{} heights for {rows}×{cols} vertices",
                heights.len()
            )));
        }
        if let Some(i) = heights.iter().position(|h| !h.is_finite()) {
            return Err(TerrainError::Heightmap(format!("height at index {i} is not finite")));
        }
        Ok(Self { rows, cols, centre, half_size, heights })
    }

    /// A height map whose vertex at world `(x, y)` has height `f(x, y)`.
    pub fn from_fn(
        rows: usize,
        cols: usize,
        centre: [f64; 2],
        half_size: [f64; 2],
        mut f: impl FnMut(f64, f64) -> f64,
    ) -> Result<Self> {
        check_dims(rows, cols)?;
        let mut map = Self::new(rows, cols, centre, half_size, vec![0.0; rows * cols])?;
        for r in 0..rows {
            let y = map.y_of_row(r);
            for c in 0..cols {
                map.heights[r * cols + c] = f(map.x_of_col(c), y);
            }
        }
        if let Some(i) = map.heights.iter().position(|h| !h.is_finite()) {
            return Err(TerrainError::Heightmap(format!("height at index {i} is not finite")));
        }
        Ok(map)
    }

    /// Number of rows (vertices along y).
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// Number of columns (vertices along x).
    pub fn cols(&self) -> usize {
        self.cols
    }
    /// World (x, y) of the grid centre [m] (the hfield geom's position).
    pub fn centre(&self) -> [f64; 2] {
        self.centre
    }
    /// Half-extents (x, y) [m]: MuJoCo's `radius_x`, `radius_y`.
    pub fn half_size(&self) -> [f64; 2] {
        self.half_size
    }
    /// Row-major heights [m], row 0 at −y.
    pub fn heights(&self) -> &[f64] {
        &self.heights
    }
    /// Mutable heights, for generators and in-place edits.
    pub fn heights_mut(&mut self) -> &mut [f64] {
        &mut self.heights
    }
    /// Vertex spacing along x [m].
    pub fn dx(&self) -> f64 {
        2.0 * self.half_size[0] / (self.cols - 1) as f64
    }
    /// Vertex spacing along y [m].
    pub fn dy(&self) -> f64 {
        2.0 * self.half_size[1] / (self.rows - 1) as f64
    }
    /// Resolution: the coarser of the two spacings [m].
    pub fn resolution(&self) -> f64 {
        self.dx().max(self.dy())
    }
    /// World x of column `c` [m].
    pub fn x_of_col(&self, c: usize) -> f64 {
        self.centre[0] - self.half_size[0] + self.dx() * c as f64
    }
    /// World y of row `r` [m].
    pub fn y_of_row(&self, r: usize) -> f64 {
        self.centre[1] - self.half_size[1] + self.dy() * r as f64
    }
    /// World x range `[min, max]` [m].
    pub fn x_range(&self) -> [f64; 2] {
        [self.centre[0] - self.half_size[0], self.centre[0] + self.half_size[0]]
    }
    /// World y range `[min, max]` [m].
    pub fn y_range(&self) -> [f64; 2] {
        [self.centre[1] - self.half_size[1], self.centre[1] + self.half_size[1]]
    }
    /// Whether world `(x, y)` lies on the map (edges included).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let (xr, yr) = (self.x_range(), self.y_range());
        x >= xr[0] && x <= xr[1] && y >= yr[0] && y <= yr[1]
    }
    /// Height of vertex `(r, c)` [m]. Panics if out of bounds, like slice indexing.
    pub fn get(&self, r: usize, c: usize) -> f64 {
        assert!(r < self.rows && c < self.cols, "vertex ({r}, {c}) outside {}×{}", self.rows, self.cols);
        self.heights[r * self.cols + c]
    }

    /// Lowest, highest and mean vertex height.
    pub fn height_range(&self) -> HeightRange {
        let (mut min, mut max, mut sum) = (f64::INFINITY, f64::NEG_INFINITY, 0.0);
        for &h in &self.heights {
            min = min.min(h);
            max = max.max(h);
            sum += h;
        }
        HeightRange { min, max, mean: sum / self.heights.len() as f64 }
    }

    /// Cell `(r, c)` holding `(x, y)` (clamped onto the map) and the fractions `(u, v)` ∈ [0, 1]² along x, y.
    fn locate(&self, x: f64, y: f64) -> (usize, usize, f64, f64) {
        let fx = ((x - self.x_range()[0]) / self.dx()).clamp(0.0, (self.cols - 1) as f64);
        let fy = ((y - self.y_range()[0]) / self.dy()).clamp(0.0, (self.rows - 1) as f64);
        let c = (fx.floor() as usize).min(self.cols - 2);
        let r = (fy.floor() as usize).min(self.rows - 2);
        (r, c, fx - c as f64, fy - r as f64)
    }

    /// The four corners of cell `(r, c)`: `[h(r,c), h(r,c+1), h(r+1,c), h(r+1,c+1)]`.
    fn corners(&self, r: usize, c: usize) -> [f64; 4] {
        let i = r * self.cols + c;
        [self.heights[i], self.heights[i + 1], self.heights[i + self.cols], self.heights[i + self.cols + 1]]
    }

    /// Bilinearly interpolated height at world `(x, y)` [m]; points off the map take the nearest edge value.
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        let (r, c, u, v) = self.locate(x, y);
        let [h00, h10, h01, h11] = self.corners(r, c);
        (h00 * (1.0 - u) + h10 * u) * (1.0 - v) + (h01 * (1.0 - u) + h11 * u) * v
    }

    /// Height at `(x, y)` on MuJoCo's triangulation (each cell split along the `(r,c)–(r+1,c+1)` diagonal), the
    /// surface `mj_ray` and the collider see. Points off the map are clamped onto it.
    pub fn height_at_mujoco(&self, x: f64, y: f64) -> f64 {
        let (r, c, u, v) = self.locate(x, y);
        let [h00, h10, h01, h11] = self.corners(r, c);
        if u >= v {
            h00 + u * (h10 - h00) + v * (h11 - h10)
        } else {
            h00 + v * (h01 - h00) + u * (h11 - h01)
        }
    }

    /// Gradient `[∂h/∂x, ∂h/∂y]` of the bilinear surface at `(x, y)` (dimensionless).
    pub fn gradient_at(&self, x: f64, y: f64) -> [f64; 2] {
        let (r, c, u, v) = self.locate(x, y);
        let [h00, h10, h01, h11] = self.corners(r, c);
        let gx = ((h10 - h00) * (1.0 - v) + (h11 - h01) * v) / self.dx();
        let gy = ((h01 - h00) * (1.0 - u) + (h11 - h10) * u) / self.dy();
        [gx, gy]
    }

    /// Slope angle of the bilinear surface at `(x, y)` [degrees].
    pub fn slope_deg_at(&self, x: f64, y: f64) -> f64 {
        let [gx, gy] = self.gradient_at(x, y);
        gx.hypot(gy).atan().to_degrees()
    }

    /// Steepest gradient magnitude over cell `(r, c)` (between rows r, r+1 and columns c, c+1). |∇h|² of a
    /// bilinear patch is convex, so its maximum is at a corner: the largest of the four corner planes.
    pub fn cell_max_gradient(&self, r: usize, c: usize) -> f64 {
        let [h00, h10, h01, h11] = self.corners(r, c);
        let (dx, dy) = (self.dx(), self.dy());
        let gx = [(h10 - h00) / dx, (h11 - h01) / dx];
        let gy = [(h01 - h00) / dy, (h11 - h10) / dy];
        let mut g: f64 = 0.0;
        for x in gx {
            for y in gy {
                g = g.max(x.hypot(y));
            }
        }
        g
    }

    /// Steepest slope anywhere on the map [degrees].
    pub fn max_slope_deg(&self) -> f64 {
        self.max_slope_deg_where(|_, _| true)
    }

    /// Steepest slope over the cells whose four corners all satisfy `keep(x, y)` [degrees]; 0 if none does.
    pub fn max_slope_deg_where(&self, keep: impl Fn(f64, f64) -> bool) -> f64 {
        self.max_gradient_where(keep).atan().to_degrees()
    }

    /// Steepest gradient magnitude over the cells whose four corners all satisfy `keep(x, y)`; 0 if none does.
    pub fn max_gradient_where(&self, keep: impl Fn(f64, f64) -> bool) -> f64 {
        let xs: Vec<f64> = (0..self.cols).map(|c| self.x_of_col(c)).collect();
        let mut g: f64 = 0.0;
        for r in 0..self.rows - 1 {
            let (y0, y1) = (self.y_of_row(r), self.y_of_row(r + 1));
            for c in 0..self.cols - 1 {
                let (x0, x1) = (xs[c], xs[c + 1]);
                if keep(x0, y0) && keep(x1, y0) && keep(x0, y1) && keep(x1, y1) {
                    g = g.max(self.cell_max_gradient(r, c));
                }
            }
        }
        g
    }
}

/// Rejects grids smaller than 2×2 or larger than [`MAX_SIDE`] / [`MAX_VERTICES`].
pub(crate) fn check_dims(rows: usize, cols: usize) -> Result<()> {
    if rows < 2 || cols < 2 {
        return Err(TerrainError::Heightmap(format!("{rows}×{cols} vertices: need at least 2×2")));
    }
    if rows > MAX_SIDE || cols > MAX_SIDE || rows.saturating_mul(cols) > MAX_VERTICES {
        return Err(TerrainError::Heightmap(format!(
            "{rows}×{cols} vertices: larger than {MAX_SIDE} per side or {MAX_VERTICES} in all"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp() -> Heightmap {
        // h = 0.1·x + 0.2·y over x ∈ [-1, 3], y ∈ [-1, 1]
        Heightmap::from_fn(21, 41, [1.0, 0.0], [2.0, 1.0], |x, y| 0.1 * x + 0.2 * y).expect("valid")
    }

    #[test]
    fn row_zero_is_minus_y_and_col_zero_is_minus_x() {
        let m = ramp();
        assert_eq!(m.x_of_col(0), -1.0);
        assert_eq!(m.y_of_row(0), -1.0);
        assert!((m.x_of_col(40) - 3.0).abs() < 1e-12);
        assert!((m.get(0, 1) - (-0.09 - 0.2)).abs() < 1e-12);
        assert!((m.get(1, 0) - (-0.1 - 0.18)).abs() < 1e-12);
    }

    #[test]
    fn interpolation_is_exact_on_a_plane() {
        let m = ramp();
        for &(x, y) in &[(0.013, 0.377), (2.99, -0.99), (-0.5, 0.5)] {
            let want = 0.1 * x + 0.2 * y;
            assert!((m.height_at(x, y) - want).abs() < 1e-12);
            assert!((m.height_at_mujoco(x, y) - want).abs() < 1e-12);
            let [gx, gy] = m.gradient_at(x, y);
            assert!((gx - 0.1).abs() < 1e-12 && (gy - 0.2).abs() < 1e-12);
        }
        let want = 0.1f64.hypot(0.2).atan().to_degrees();
        assert!((m.max_slope_deg() - want).abs() < 1e-9);
    }

    #[test]
    fn mujoco_triangles_use_the_main_diagonal() {
        // One cell, only corner (r=1, c=0) raised: on the (0,0)-(1,1) diagonal the height is 0.
        let m = Heightmap::new(2, 2, [0.5, 0.5], [0.5, 0.5], vec![0.0, 0.0, 1.0, 0.0]).expect("valid");
        assert!(m.height_at_mujoco(0.5, 0.5).abs() < 1e-12);
        assert!((m.height_at(0.5, 0.5) - 0.25).abs() < 1e-12);
        assert!((m.height_at_mujoco(0.25, 0.75) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn bad_dimensions_are_errors() {
        assert!(Heightmap::new(1, 5, [0.0; 2], [1.0; 2], vec![0.0; 5]).is_err());
        assert!(Heightmap::new(2, 2, [0.0; 2], [1.0; 2], vec![0.0; 3]).is_err());
        assert!(Heightmap::new(2, 2, [0.0; 2], [-1.0, 1.0], vec![0.0; 4]).is_err());
        assert!(Heightmap::new(2, 2, [0.0; 2], [1.0; 2], vec![0.0, f64::NAN, 0.0, 0.0]).is_err());
        assert!(Heightmap::new(MAX_SIDE + 1, 2, [0.0; 2], [1.0; 2], vec![]).is_err());
    }
}
