//! The MuJoCo height-field form of a [`Heightmap`].
//!
//! MuJoCo's `<hfield size="radius_x radius_y elevation_z base_z"/>` spans `[-radius_x, radius_x] ×
//! [-radius_y, radius_y]` around the referencing geom's frame; its data are normalised to [0, 1] and the surface
//! of vertex `(r, c)` sits at `z = data[r·ncol + c] · elevation_z` in that frame (so 0 is the geom's z); `base_z`
//! is the depth of the solid box below z = 0. All four sizes must be positive. MuJoCo puts vertex `(r, c)` at
//! `x = −radius_x + 2·radius_x·c/(ncol−1)`, `y = −radius_y + 2·radius_y·r/(nrow−1)` (`mj_rayHfield`), which is the
//! [`Heightmap`] layout, so the data are copied in order, without a flip or transpose.
//!
//! To reproduce world heights, place the geom at [`MujocoHfield::geom_pos`]: the map centre in x, y and the
//! height of normalised 0 in z.

use crate::error::{Result, TerrainError};
use crate::heightmap::Heightmap;

/// Default depth of the solid base below the lowest point [m]: deep enough that a foot pushed through a thin
/// surface still meets solid, small enough to keep the broad phase tight.
pub const DEFAULT_BASE_Z: f64 = 0.1;
/// Smallest elevation range written out [m]; a flat map uses it (MuJoCo rejects `elevation_z = 0`).
pub const MIN_ELEVATION: f64 = 1e-3;

/// Everything an `<hfield>` and its geom need: `nrow`, `ncol`, `size`, normalised `data` and the geom position.
#[derive(Debug, Clone, PartialEq)]
pub struct MujocoHfield {
    /// Rows (along y); MuJoCo's `nrow`.
    pub nrow: usize,
    /// Columns (along x); MuJoCo's `ncol`.
    pub ncol: usize,
    /// `[radius_x, radius_y, elevation_z, base_z]` [m], MuJoCo's `<hfield size>` / `hfield_size`.
    pub size: [f64; 4],
    /// Row-major elevation in [0, 1], row 0 at −y; MuJoCo's `hfield_data`.
    pub data: Vec<f32>,
    /// Where the hfield geom goes [m]: map centre (x, y) and the world z of normalised height 0.
    pub geom_pos: [f64; 3],
}

impl MujocoHfield {
    /// World height [m] that vertex `(r, c)` has once loaded at [`Self::geom_pos`].
    pub fn world_height(&self, r: usize, c: usize) -> f64 {
        self.geom_pos[2] + f64::from(self.data[r * self.ncol + c]) * self.size[2]
    }
}

impl Heightmap {
    /// The hfield form with the tightest elevation range: normalised 0 at the lowest vertex, 1 at the highest
    /// (a flat map gets [`MIN_ELEVATION`]), base depth [`DEFAULT_BASE_Z`].
    pub fn to_mujoco_hfield(&self) -> MujocoHfield {
        let range = self.height_range();
        let elevation = (range.max - range.min).max(MIN_ELEVATION);
        self.normalise(range.min, elevation, DEFAULT_BASE_Z)
    }

    /// The hfield form for a fixed vertical range `[z_min, z_min + elevation_z]` [m], so that one compiled model
    /// can take many terrains by rewriting `hfield_data` in place (with the geom at `z_min`). Fails, naming the
    /// offending bound, if a height lies outside the range or a size is not positive.
    pub fn to_mujoco_hfield_in_range(
        &self,
        z_min: f64,
        elevation_z: f64,
        base_z: f64,
    ) -> Result<MujocoHfield> {
        crate::error::check_range("elevation_z", elevation_z, MIN_ELEVATION, 1e3)?;
        crate::error::check_range("base_z", base_z, 1e-6, 1e3)?;
        crate::error::check_range("z_min", z_min, -1e3, 1e3)?;
        let range = self.height_range();
        let tol = 1e-9;
        if range.min < z_min - tol || range.max > z_min + elevation_z + tol {
            return Err(TerrainError::Heightmap(format!(
                "heights span [{:.4}, {:.4}] m, outside the hfield range [{z_min:.4}, {:.4}] m",
                range.min,
                range.max,
                z_min + elevation_z
            )));
        }
        Ok(self.normalise(z_min, elevation_z, base_z))
    }

    fn normalise(&self, z_min: f64, elevation: f64, base_z: f64) -> MujocoHfield {
        let data = self.heights().iter().map(|h| ((h - z_min) / elevation).clamp(0.0, 1.0) as f32).collect();
        let [hx, hy] = self.half_size();
        let [cx, cy] = self.centre();
        MujocoHfield {
            nrow: self.rows(),
            ncol: self.cols(),
            size: [hx, hy, elevation, base_z],
            data,
            geom_pos: [cx, cy, z_min],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hfield_reproduces_world_heights_in_order() {
        let m = Heightmap::from_fn(5, 7, [2.0, 0.5], [3.0, 1.0], |x, y| 0.01 * x - 0.03 * y).expect("valid");
        let f = m.to_mujoco_hfield();
        assert_eq!((f.nrow, f.ncol), (5, 7));
        assert_eq!(f.geom_pos[..2], [2.0, 0.5]);
        assert_eq!(f.size[..2], [3.0, 1.0]);
        for r in 0..5 {
            for c in 0..7 {
                assert!((f.world_height(r, c) - m.get(r, c)).abs() < 1e-7, "({r}, {c})");
            }
        }
        let lo = f.data.iter().cloned().fold(f32::INFINITY, f32::min);
        let hi = f.data.iter().cloned().fold(f32::NEG_INFINITY, f32::max);
        assert_eq!((lo, hi), (0.0, 1.0));
    }

    #[test]
    fn flat_map_gets_a_positive_elevation() {
        let m = Heightmap::new(2, 2, [0.0; 2], [1.0; 2], vec![0.25; 4]).expect("valid");
        let f = m.to_mujoco_hfield();
        assert!(f.size.iter().all(|s| *s > 0.0));
        assert_eq!(f.geom_pos[2], 0.25);
    }

    #[test]
    fn fixed_range_rejects_heights_outside_it() {
        let m = Heightmap::new(2, 2, [0.0; 2], [1.0; 2], vec![-0.1, 0.0, 0.1, 0.2]).expect("valid");
        let f = m.to_mujoco_hfield_in_range(-0.5, 1.0, 0.1).expect("inside");
        assert!((f.world_height(1, 1) - 0.2).abs() < 1e-7);
        assert!(m.to_mujoco_hfield_in_range(0.0, 1.0, 0.1).is_err());
        assert!(m.to_mujoco_hfield_in_range(-0.5, -1.0, 0.1).is_err());
    }
}
