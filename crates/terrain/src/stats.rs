//! Summary numbers of a generated terrain, printed as JSON by `hexapod terrain`.

use serde::Serialize;

use crate::spec::{Obstacle, Terrain, TerrainKind};

/// What `hexapod terrain` prints: extent, height range, slopes and the obstacles.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TerrainStats {
    /// Terrain kind.
    pub kind: TerrainKind,
    /// Seed.
    pub seed: u64,
    /// Vertices along y.
    pub rows: usize,
    /// Vertices along x.
    pub cols: usize,
    /// Vertex spacing (x, y) [m].
    pub cell_m: [f64; 2],
    /// World x range [m].
    pub x_range_m: [f64; 2],
    /// World y range [m].
    pub y_range_m: [f64; 2],
    /// Lowest vertex [m].
    pub min_height_m: f64,
    /// Highest vertex [m].
    pub max_height_m: f64,
    /// Mean vertex height [m].
    pub mean_height_m: f64,
    /// Steepest cell anywhere [deg].
    pub max_slope_deg: f64,
    /// Steepest cell wholly outside every obstacle's footprint: the walkable ground [deg].
    pub max_walkable_slope_deg: f64,
    /// Every hill and pit, with its position and size, in order along +x.
    pub obstacles: Vec<Obstacle>,
}

impl Terrain {
    /// The stats of this terrain.
    pub fn stats(&self) -> TerrainStats {
        let m = &self.heightmap;
        let range = m.height_range();
        TerrainStats {
            kind: self.kind,
            seed: self.seed,
            rows: m.rows(),
            cols: m.cols(),
            cell_m: [m.dx(), m.dy()],
            x_range_m: m.x_range(),
            y_range_m: m.y_range(),
            min_height_m: range.min,
            max_height_m: range.max,
            mean_height_m: range.mean,
            max_slope_deg: m.max_slope_deg(),
            max_walkable_slope_deg: m.max_slope_deg_where(|x, y| !self.in_obstacle(x, y)),
            obstacles: self.obstacles.clone(),
        }
    }
}
