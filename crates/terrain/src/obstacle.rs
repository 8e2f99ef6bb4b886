//! What a hill and a pit share: a radially symmetric profile at a seeded position, on an optional perlin base
//! that fades to zero towards the obstacle so that its footprint is exactly the profile. A course puts several
//! such profiles on one base, faded out around each.
//!
//! h(x, y) = base(x, y) · Πᵢ s((dᵢ − Rᵢ)/b) + Σᵢ profileᵢ(x, y), with dᵢ the distance to obstacle i's centre, Rᵢ its footprint
//! radius (hill base / pit rim), b = `base_blend_m` and s the smoothstep. The slope limit of the base is enforced
//! on every cell that lies wholly outside the footprint, blend ring included.

use crate::error::{Result, TerrainError};
use crate::grid::GridParams;
use crate::heightmap::Heightmap;
use crate::perlin::{noise_map, NoiseParams};
use crate::range::SeedRange;
use crate::seeds::radial_fade;

/// Where an obstacle may be put, with the worst-case footprint radius it can have.
pub(crate) struct PlacementCheck<'a> {
    /// Dotted key of the obstacle table (`hill` or `pit`).
    pub prefix: &'a str,
    /// Range of the centre's x [m].
    pub centre_x: SeedRange,
    /// Range of the centre's y [m].
    pub centre_y: SeedRange,
    /// Largest footprint radius the size ranges allow [m].
    pub max_radius: f64,
    /// Width of the base's fade ring [m].
    pub blend: f64,
    /// Distance the footprint must keep from the origin [m].
    pub spawn_clear: f64,
}

impl PlacementCheck<'_> {
    /// Every admissible footprint (with its fade ring) lies on the map, and none comes nearer the spawn at the
    /// origin than `spawn_clear`.
    pub fn validate(&self, grid: &GridParams) -> Result<()> {
        let key = |f: &str| format!("{}.{f}", self.prefix);
        self.centre_x.validate(&key("centre_x_m"), -50.0, 50.0)?;
        self.centre_y.validate(&key("centre_y_m"), -25.0, 25.0)?;
        let reach = self.max_radius + self.blend + grid.cell_m;
        for (x, y) in [
            (self.centre_x.min, self.centre_y.min),
            (self.centre_x.min, self.centre_y.max),
            (self.centre_x.max, self.centre_y.min),
            (self.centre_x.max, self.centre_y.max),
        ] {
            if !grid.inside(x, y, reach) {
                let reason = format!(
                    "a footprint of radius {:.3} m (+{:.3} m blend) centred at ({x}, {y}) leaves the map",
                    self.max_radius, self.blend
                );
                let x_fits = x >= grid.x_min_m + reach && x <= grid.x_max_m - reach;
                let (field, range) =
                    if x_fits { ("centre_y_m", self.centre_y) } else { ("centre_x_m", self.centre_x) };
                return Err(TerrainError::param(&key(field), range, reason));
            }
        }
        let nearest = self.centre_x.min_abs().hypot(self.centre_y.min_abs()) - self.max_radius;
        if nearest < self.spawn_clear {
            let reason = format!(
                "the footprint (radius up to {:.3} m) can come within {nearest:.3} m of the spawn at the origin; \
                 keep it ≥ {} m ({}.spawn_clear_m)",
                self.max_radius, self.spawn_clear, self.prefix
            );
            return Err(TerrainError::param(&key("centre_x_m"), self.centre_x, reason));
        }
        Ok(())
    }
}

/// The disc an obstacle occupies, for fading the base noise out around it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Footprint {
    /// World (x, y) of the centre [m].
    pub centre: [f64; 2],
    /// Radius of the disc [m].
    pub radius: f64,
}

impl Footprint {
    fn distance(&self, x: f64, y: f64) -> f64 {
        (x - self.centre[0]).hypot(y - self.centre[1])
    }

    /// Whether `(x, y)` lies strictly inside the disc.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        self.distance(x, y) < self.radius
    }
}

/// The base noise faded out inside `radius + blend` of every footprint, plus `profile`.
pub(crate) fn obstacles_on_base(
    grid: &GridParams,
    base: &NoiseParams,
    seed: u64,
    footprints: &[Footprint],
    blend: f64,
    profile: impl Fn(f64, f64) -> f64,
) -> Result<Heightmap> {
    // A product over one footprint is that footprint's fade exactly (1·f = f), so the single-obstacle kinds
    // keep their maps bit for bit.
    let fade =
        |x: f64, y: f64| footprints.iter().map(|f| radial_fade(f.distance(x, y), f.radius, blend)).product();
    let walkable = |x: f64, y: f64| footprints.iter().all(|f| f.distance(x, y) > f.radius);
    let mut map = noise_map(grid, base, seed, fade, walkable)?;
    let cols = map.cols();
    let xs: Vec<f64> = (0..cols).map(|c| map.x_of_col(c)).collect();
    for r in 0..map.rows() {
        let y = map.y_of_row(r);
        let row = &mut map.heights_mut()[r * cols..(r + 1) * cols];
        for (h, &x) in row.iter_mut().zip(&xs) {
            *h += profile(x, y);
        }
    }
    Ok(map)
}
