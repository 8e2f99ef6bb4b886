//! An impassable hill: a flat-topped cone (frustum) with a constant, controllable flank slope.
//!
//! Profile above the datum at distance d from the centre: H for d ≤ r_top; H − (d − r_top)·tan θ on the flank;
//! 0 beyond the base radius r_base = r_top + H / tan θ. Defaults are impassable for the JetHexa: flanks of
//! 35–45° (≥ 30°) and 0.18–0.25 m high (≥ 0.15 m, above its ~0.09–0.13 m standing body height).

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::error::{check_range, Result};
use crate::grid::GridParams;
use crate::heightmap::Heightmap;
use crate::obstacle::{obstacles_on_base, Footprint, PlacementCheck};
use crate::perlin::NoiseParams;
use crate::range::SeedRange;
use crate::seeds::{stream_rng, OBSTACLE_STREAM};

/// Shape and placement ranges of the hill; each range is drawn from the seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HillShape {
    /// Height of the flat top above the surrounding ground [m]; default [0.18, 0.25]. Bounds [0.01, 1].
    pub height_m: SeedRange,
    /// Flank slope [deg]; default [35, 45]. Bounds [5, 80].
    pub flank_slope_deg: SeedRange,
    /// Radius of the flat top [m]; default [0.10, 0.25]. Bounds [0, 2].
    pub top_radius_m: SeedRange,
    /// World x of the centre [m]; default [1.0, 1.5]: ahead of the spawn, met after 1.5–3 s at 0.4 m/s.
    pub centre_x_m: SeedRange,
    /// World y of the centre [m]; default [−0.6, 0.6]: across or beside the walking line, wide enough that
    /// no fixed veer clears every draw, so the robot must feel the obstacle to know which way to go.
    pub centre_y_m: SeedRange,
    /// Width of the ring outside the base over which the perlin base fades in [m]; default 0.15. Range [0, 1].
    pub base_blend_m: f64,
    /// The base must stay at least this far from the origin [m]; default 0.35 (half the body plus a stride).
    /// Range [0, 2].
    pub spawn_clear_m: f64,
}

impl Default for HillShape {
    fn default() -> Self {
        Self {
            height_m: SeedRange::new(0.18, 0.25),
            flank_slope_deg: SeedRange::new(35.0, 45.0),
            top_radius_m: SeedRange::new(0.10, 0.25),
            centre_x_m: SeedRange::new(1.0, 1.5),
            centre_y_m: SeedRange::new(-0.6, 0.6),
            base_blend_m: 0.15,
            spawn_clear_m: 0.35,
        }
    }
}

/// The size ranges of a hill without its placement: the `hill` table of a course (fields as in [`HillShape`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HillSize {
    /// Height of the flat top above the surrounding ground [m]; default [0.18, 0.25]. Bounds [0.01, 1].
    pub height_m: SeedRange,
    /// Flank slope [deg]; default [35, 45]. Bounds [5, 80].
    pub flank_slope_deg: SeedRange,
    /// Radius of the flat top [m]; default [0.10, 0.25]. Bounds [0, 2].
    pub top_radius_m: SeedRange,
}

impl Default for HillSize {
    fn default() -> Self {
        HillShape::default().size()
    }
}

impl HillSize {
    /// Checks every field; `prefix` is the dotted key of the table (`hill`).
    pub fn validate(&self, prefix: &str) -> Result<()> {
        let key = |f: &str| format!("{prefix}.{f}");
        self.height_m.validate(&key("height_m"), 0.01, 1.0)?;
        self.flank_slope_deg.validate(&key("flank_slope_deg"), 5.0, 80.0)?;
        self.top_radius_m.validate(&key("top_radius_m"), 0.0, 2.0)
    }

    /// Largest base radius these ranges allow [m].
    pub fn max_base_radius_m(&self) -> f64 {
        self.top_radius_m.max + self.height_m.max / self.flank_slope_deg.min.to_radians().tan()
    }

    /// Smallest base radius these ranges allow [m].
    pub fn min_base_radius_m(&self) -> f64 {
        self.top_radius_m.min + self.height_m.min / self.flank_slope_deg.max.to_radians().tan()
    }
}

impl HillShape {
    /// The size ranges alone.
    pub fn size(&self) -> HillSize {
        HillSize {
            height_m: self.height_m,
            flank_slope_deg: self.flank_slope_deg,
            top_radius_m: self.top_radius_m,
        }
    }
}

/// Parameters of the `hill` terrain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HillParams {
    /// Map extent and resolution.
    pub grid: GridParams,
    /// Perlin ground around the hill; default as [`NoiseParams`] but 0.02 m amplitude; `base.amplitude_m = 0`
    /// gives flat ground.
    pub base: NoiseParams,
    /// The hill.
    pub hill: HillShape,
}

impl Default for HillParams {
    fn default() -> Self {
        Self {
            grid: GridParams::default(),
            base: NoiseParams { amplitude_m: 0.02, ..NoiseParams::default() },
            hill: HillShape::default(),
        }
    }
}

impl HillParams {
    /// Checks every field, naming it by its dotted key.
    pub fn validate(&self) -> Result<()> {
        self.grid.validate("grid")?;
        self.base.validate("base")?;
        let h = &self.hill;
        h.size().validate("hill")?;
        check_range("hill.base_blend_m", h.base_blend_m, 0.0, 1.0)?;
        check_range("hill.spawn_clear_m", h.spawn_clear_m, 0.0, 2.0)?;
        let max_radius = h.size().max_base_radius_m();
        PlacementCheck {
            prefix: "hill",
            centre_x: h.centre_x_m,
            centre_y: h.centre_y_m,
            max_radius,
            blend: h.base_blend_m,
            spawn_clear: h.spawn_clear_m,
        }
        .validate(&self.grid)
    }
}

/// Ground truth of a generated hill, in world coordinates, heights relative to the surrounding ground (z = 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hill {
    /// World (x, y) of the centre [m].
    pub centre_m: [f64; 2],
    /// Height of the flat top [m].
    pub height_m: f64,
    /// Flank slope [deg].
    pub flank_slope_deg: f64,
    /// Radius of the flat top [m].
    pub top_radius_m: f64,
    /// Radius of the footprint, where the flank meets the ground [m].
    pub base_radius_m: f64,
}

impl Hill {
    /// Draws a hill from the shape's ranges (order: centre x, centre y, height, slope, top radius).
    pub fn draw(shape: &HillShape, rng: &mut impl Rng) -> Self {
        let centre_m = [shape.centre_x_m.sample(rng), shape.centre_y_m.sample(rng)];
        Self::draw_at(&shape.size(), centre_m, rng)
    }

    /// Draws a hill of `size` centred at `centre_m` (order: height, slope, top radius).
    pub fn draw_at(size: &HillSize, centre_m: [f64; 2], rng: &mut impl Rng) -> Self {
        let height_m = size.height_m.sample(rng);
        let flank_slope_deg = size.flank_slope_deg.sample(rng);
        let top_radius_m = size.top_radius_m.sample(rng);
        let base_radius_m = top_radius_m + height_m / flank_slope_deg.to_radians().tan();
        Self { centre_m, height_m, flank_slope_deg, top_radius_m, base_radius_m }
    }

    /// The disc the hill occupies.
    pub(crate) fn footprint(&self) -> Footprint {
        Footprint { centre: self.centre_m, radius: self.base_radius_m }
    }

    /// Distance from `(x, y)` to the centre [m].
    pub fn distance(&self, x: f64, y: f64) -> f64 {
        (x - self.centre_m[0]).hypot(y - self.centre_m[1])
    }

    /// The hill's own height above the ground at `(x, y)` [m] (0 outside the footprint).
    pub fn profile(&self, x: f64, y: f64) -> f64 {
        let d = self.distance(x, y);
        if d <= self.top_radius_m {
            self.height_m
        } else if d < self.base_radius_m {
            self.height_m - (d - self.top_radius_m) * self.flank_slope_deg.to_radians().tan()
        } else {
            0.0
        }
    }

    /// Whether `(x, y)` lies on the footprint (strictly inside the base radius).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        self.distance(x, y) < self.base_radius_m
    }

    /// Radius within which the hill stands at least `z` above the ground [m] (the base radius for z ≤ 0, none —
    /// a negative value — above the top).
    pub fn radius_at_height(&self, z: f64) -> f64 {
        if z > self.height_m {
            return -1.0;
        }
        self.top_radius_m + (self.height_m - z.max(0.0)) / self.flank_slope_deg.to_radians().tan()
    }

    /// Whether `(x, y)` is over the part of the hill at least `z_threshold` above the ground: "climbed the hill".
    pub fn on_hill(&self, x: f64, y: f64, z_threshold: f64) -> bool {
        self.distance(x, y) <= self.radius_at_height(z_threshold)
    }
}

/// The `hill` terrain and its ground truth.
pub fn generate_hill(params: &HillParams, seed: u64) -> Result<(Heightmap, Hill)> {
    params.validate()?;
    let hill = Hill::draw(&params.hill, &mut stream_rng(seed, OBSTACLE_STREAM));
    let map = obstacles_on_base(
        &params.grid,
        &params.base,
        seed,
        &[hill.footprint()],
        params.hill.base_blend_m,
        |x, y| hill.profile(x, y),
    )?;
    Ok((map, hill))
}
