//! A terrain height grid as the figures take it, and its block-averaged display version.

use serde::{Deserialize, Serialize};

use crate::error::{EvalError, Result};

/// Heights on a regular grid of vertices, row-major: row 0 at y = centre_y − half_y, the last row at
/// centre_y + half_y; column 0 at x = centre_x − half_x, the last at centre_x + half_x (MuJoCo's hfield layout).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HeightGrid {
    /// Vertices along y.
    pub rows: usize,
    /// Vertices along x.
    pub cols: usize,
    /// Half extent along x [m].
    pub half_x: f64,
    /// Half extent along y [m].
    pub half_y: f64,
    /// World (x, y) of the grid's centre [m]; (0, 0) for a grid centred on the origin.
    #[serde(default)]
    pub centre: [f64; 2],
    /// Heights [m], `rows × cols`.
    pub z: Vec<f64>,
}

/// Display cells: `ny × nx` block means, cell (i, j) spanning x ∈ [x0 + j·dx, x0 + (j+1)·dx] and likewise y.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayGrid {
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// World x of the left edge [m].
    pub x0: f64,
    /// World y of the bottom edge [m].
    pub y0: f64,
    /// Cell width [m].
    pub dx: f64,
    /// Cell height [m].
    pub dy: f64,
    /// Mean height of each cell [m], NaN where no vertex fell in it.
    pub z: Vec<f64>,
}

impl DisplayGrid {
    /// Cell-centre x coordinates.
    pub fn xs(&self) -> Vec<f64> {
        (0..self.nx).map(|j| self.x0 + (j as f64 + 0.5) * self.dx).collect()
    }

    /// Cell-centre y coordinates.
    pub fn ys(&self) -> Vec<f64> {
        (0..self.ny).map(|i| self.y0 + (i as f64 + 0.5) * self.dy).collect()
    }
}

impl HeightGrid {
    /// Checks the sizes and that every height and extent is finite.
    pub fn validate(&self) -> Result<()> {
        if self.rows < 2 || self.cols < 2 || self.z.len() != self.rows * self.cols {
            return Err(EvalError::Input(format!(
                "height grid needs rows, cols ≥ 2 and rows·cols heights; got {}×{} with {}",
                self.rows,
                self.cols,
                self.z.len()
            )));
        }
        if !(self.half_x > 0.0 && self.half_y > 0.0 && self.half_x.is_finite() && self.half_y.is_finite()) {
            return Err(EvalError::Input(format!(
                "height grid half sizes must be > 0, got {} × {}",
                self.half_x, self.half_y
            )));
        }
        if let Some(k) = self.z.iter().position(|v| !v.is_finite()) {
            return Err(EvalError::Input(format!("height grid value {k} is not finite")));
        }
        Ok(())
    }

    /// (x_min, x_max, y_min, y_max) [m].
    pub fn extent(&self) -> (f64, f64, f64, f64) {
        let [cx, cy] = self.centre;
        (cx - self.half_x, cx + self.half_x, cy - self.half_y, cy + self.half_y)
    }

    /// Lowest and highest height [m].
    pub fn z_range(&self) -> (f64, f64) {
        self.z.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)))
    }

    /// Block means onto at most `max_cells` cells per axis (all vertices when the grid is smaller), so an SVG
    /// holds a bounded number of rectangles.
    pub fn display(&self, max_cells: usize) -> DisplayGrid {
        let (nx, ny) = (self.cols.min(max_cells.max(1)), self.rows.min(max_cells.max(1)));
        let (x0, x1, y0, y1) = self.extent();
        let (dx, dy) = ((x1 - x0) / nx as f64, (y1 - y0) / ny as f64);
        let mut acc = vec![(0.0, 0u32); nx * ny];
        for i in 0..self.rows {
            let ci = (i * ny / self.rows).min(ny - 1);
            for j in 0..self.cols {
                let cj = (j * nx / self.cols).min(nx - 1);
                let a = &mut acc[ci * nx + cj];
                *a = (a.0 + self.z[i * self.cols + j], a.1 + 1);
            }
        }
        let z = acc.iter().map(|&(s, n)| if n > 0 { s / f64::from(n) } else { f64::NAN }).collect();
        DisplayGrid { nx, ny, x0, y0, dx, dy, z }
    }
}
