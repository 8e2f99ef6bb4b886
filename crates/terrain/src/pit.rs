//! A pit too deep to step into and out of: an inverted flat-bottomed cone with controllable wall steepness.
//!
//! Profile below the datum at distance d from the centre: −D for d ≤ r_bottom; −(R − d)·tan θ on the wall;
//! 0 beyond the rim radius R, with r_bottom = R − D / tan θ ≥ 0. Defaults: 0.15–0.25 m deep (deeper than the
//! JetHexa's ~0.09–0.13 m standing body height, so a leg cannot reach the bottom and climb back), walls 55–70°,
//! rim radius 0.30–0.45 m (about the robot's 0.40 × 0.43 m body, so it would fall in).

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::error::{check_range, Result, TerrainError};
use crate::grid::GridParams;
use crate::heightmap::Heightmap;
use crate::obstacle::{obstacles_on_base, Footprint, PlacementCheck};
use crate::perlin::NoiseParams;
use crate::range::SeedRange;
use crate::seeds::{stream_rng, OBSTACLE_STREAM};

/// Shape and placement ranges of the pit; each range is drawn from the seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PitShape {
    /// Depth of the flat bottom below the rim [m]; default [0.15, 0.25]. Bounds [0.01, 1].
    pub depth_m: SeedRange,
    /// Radius of the rim [m]; default [0.30, 0.45]. Bounds [0.05, 2].
    pub rim_radius_m: SeedRange,
    /// Wall slope [deg]; default [55, 70]. Bounds [5, 85]; the wall must fit inside the rim.
    pub wall_slope_deg: SeedRange,
    /// Width of the approach ring outside the rim where the ground slopes down towards it [m]; default 0.25.
    /// Range [0, 1]. A valley, not a cliff: a blind robot can only notice the pit through its body (Sect. 3 of
    /// the paper: "its stance angle ... falls sharply"), and with a bare cliff the first cue is a foot already
    /// over the rim. 0 gives the cliff.
    pub approach_width_m: f64,
    /// Slope of the approach ring [deg]; default 15 (the steepest slope of the walk terrain's perlin, so
    /// walkable, but sustained). Range [0, 45].
    pub approach_slope_deg: f64,
    /// World x of the centre [m]; default [1.1, 1.6]: ahead of the spawn, the approach ring clear of it.
    pub centre_x_m: SeedRange,
    /// World y of the centre [m]; default [−0.6, 0.6]: across or beside the walking line, wide enough that
    /// no fixed veer clears every draw, so the robot must feel the obstacle to know which way to go.
    pub centre_y_m: SeedRange,
    /// Width of the ring outside the rim over which the perlin base fades in [m]; default 0.15. Range [0, 1].
    pub base_blend_m: f64,
    /// The rim must stay at least this far from the origin [m]; default 0.35. Range [0, 2].
    pub spawn_clear_m: f64,
}

impl Default for PitShape {
    fn default() -> Self {
        Self {
            depth_m: SeedRange::new(0.15, 0.25),
            rim_radius_m: SeedRange::new(0.30, 0.45),
            wall_slope_deg: SeedRange::new(55.0, 70.0),
            approach_width_m: 0.25,
            approach_slope_deg: 15.0,
            centre_x_m: SeedRange::new(1.1, 1.6),
            centre_y_m: SeedRange::new(-0.6, 0.6),
            base_blend_m: 0.15,
            spawn_clear_m: 0.35,
        }
    }
}

/// The size ranges of a pit without its placement: the `pit` table of a course (fields as in [`PitShape`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PitSize {
    /// Depth of the flat bottom below the rim [m]; default [0.15, 0.25]. Bounds [0.01, 1].
    pub depth_m: SeedRange,
    /// Radius of the rim [m]; default [0.30, 0.45]. Bounds [0.05, 2].
    pub rim_radius_m: SeedRange,
    /// Wall slope [deg]; default [55, 70]. Bounds [5, 85]; the wall must fit inside the rim.
    pub wall_slope_deg: SeedRange,
    /// Width of the sloped approach ring outside the rim [m]; default 0.25. Range [0, 1].
    pub approach_width_m: f64,
    /// Slope of the approach ring [deg]; default 15. Range [0, 45].
    pub approach_slope_deg: f64,
}

impl Default for PitSize {
    fn default() -> Self {
        PitShape::default().size()
    }
}

impl PitSize {
    /// Checks every field; `prefix` is the dotted key of the table (`pit`).
    pub fn validate(&self, prefix: &str) -> Result<()> {
        let key = |f: &str| format!("{prefix}.{f}");
        self.depth_m.validate(&key("depth_m"), 0.01, 1.0)?;
        self.rim_radius_m.validate(&key("rim_radius_m"), 0.05, 2.0)?;
        self.wall_slope_deg.validate(&key("wall_slope_deg"), 5.0, 85.0)?;
        check_range(&key("approach_width_m"), self.approach_width_m, 0.0, 1.0)?;
        check_range(&key("approach_slope_deg"), self.approach_slope_deg, 0.0, 45.0)?;
        let wall_width = self.depth_m.max / self.wall_slope_deg.min.to_radians().tan();
        if wall_width > self.rim_radius_m.min {
            let reason = format!(
                "a wall {:.3} m wide (deepest pit at the gentlest wall) does not fit inside the smallest rim \
                 radius {} m",
                wall_width, self.rim_radius_m.min
            );
            return Err(TerrainError::param(&key("depth_m"), self.depth_m, reason));
        }
        Ok(())
    }

    /// Largest footprint radius these ranges allow, approach ring included [m].
    pub fn max_outer_radius_m(&self) -> f64 {
        self.rim_radius_m.max + self.approach_width_m
    }

    /// Smallest footprint radius these ranges allow, approach ring included [m].
    pub fn min_outer_radius_m(&self) -> f64 {
        self.rim_radius_m.min + self.approach_width_m
    }
}

impl PitShape {
    /// The size ranges alone.
    pub fn size(&self) -> PitSize {
        PitSize {
            depth_m: self.depth_m,
            rim_radius_m: self.rim_radius_m,
            wall_slope_deg: self.wall_slope_deg,
            approach_width_m: self.approach_width_m,
            approach_slope_deg: self.approach_slope_deg,
        }
    }
}

/// Parameters of the `pit` terrain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PitParams {
    /// Map extent and resolution.
    pub grid: GridParams,
    /// Perlin ground around the pit; default as [`NoiseParams`] but 0.02 m amplitude; 0 gives flat ground.
    pub base: NoiseParams,
    /// The pit.
    pub pit: PitShape,
}

impl Default for PitParams {
    fn default() -> Self {
        Self {
            grid: GridParams::default(),
            base: NoiseParams { amplitude_m: 0.02, ..NoiseParams::default() },
            pit: PitShape::default(),
        }
    }
}

impl PitParams {
    /// Checks every field, naming it by its dotted key.
    pub fn validate(&self) -> Result<()> {
        self.grid.validate("grid")?;
        self.base.validate("base")?;
        let p = &self.pit;
        p.size().validate("pit")?;
        check_range("pit.base_blend_m", p.base_blend_m, 0.0, 1.0)?;
        check_range("pit.spawn_clear_m", p.spawn_clear_m, 0.0, 2.0)?;
        PlacementCheck {
            prefix: "pit",
            centre_x: p.centre_x_m,
            centre_y: p.centre_y_m,
            max_radius: p.size().max_outer_radius_m(),
            blend: p.base_blend_m,
            spawn_clear: p.spawn_clear_m,
        }
        .validate(&self.grid)
    }
}

/// Ground truth of a generated pit, in world coordinates, depths relative to the surrounding ground (z = 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pit {
    /// World (x, y) of the centre [m].
    pub centre_m: [f64; 2],
    /// Depth of the bottom below the rim [m].
    pub depth_m: f64,
    /// Wall slope [deg].
    pub wall_slope_deg: f64,
    /// Radius of the rim [m]: the pit is the open disc inside it.
    pub rim_radius_m: f64,
    /// Radius of the flat bottom [m].
    pub bottom_radius_m: f64,
    /// Width of the sloped approach ring outside the rim [m].
    pub approach_width_m: f64,
    /// Slope of the approach ring [deg].
    pub approach_slope_deg: f64,
}

impl Pit {
    /// Draws a pit from the shape's ranges (order: centre x, centre y, depth, rim radius, wall slope).
    pub fn draw(shape: &PitShape, rng: &mut impl Rng) -> Self {
        let centre_m = [shape.centre_x_m.sample(rng), shape.centre_y_m.sample(rng)];
        Self::draw_at(&shape.size(), centre_m, rng)
    }

    /// Draws a pit of `size` centred at `centre_m` (order: depth, rim radius, wall slope).
    pub fn draw_at(size: &PitSize, centre_m: [f64; 2], rng: &mut impl Rng) -> Self {
        let depth_m = size.depth_m.sample(rng);
        let rim_radius_m = size.rim_radius_m.sample(rng);
        let wall_slope_deg = size.wall_slope_deg.sample(rng);
        let bottom_radius_m = (rim_radius_m - depth_m / wall_slope_deg.to_radians().tan()).max(0.0);
        let (approach_width_m, approach_slope_deg) = (size.approach_width_m, size.approach_slope_deg);
        Self {
            centre_m,
            depth_m,
            wall_slope_deg,
            rim_radius_m,
            bottom_radius_m,
            approach_width_m,
            approach_slope_deg,
        }
    }

    /// The disc the pit occupies, approach ring included.
    pub(crate) fn footprint(&self) -> Footprint {
        Footprint { centre: self.centre_m, radius: self.outer_radius_m() }
    }

    /// How far the rim lies below the surrounding ground [m]: the approach ring's drop.
    pub fn rim_drop_m(&self) -> f64 {
        self.approach_width_m * self.approach_slope_deg.to_radians().tan()
    }

    /// Radius of the whole depression, approach ring included [m].
    pub fn outer_radius_m(&self) -> f64 {
        self.rim_radius_m + self.approach_width_m
    }

    /// Distance from `(x, y)` to the centre [m].
    pub fn distance(&self, x: f64, y: f64) -> f64 {
        (x - self.centre_m[0]).hypot(y - self.centre_m[1])
    }

    /// The pit's own height at `(x, y)` [m]: 0 outside the approach ring, sloping down across it to
    /// −`rim_drop_m` at the rim, then the steep wall down to `depth_m` below the rim.
    pub fn profile(&self, x: f64, y: f64) -> f64 {
        let d = self.distance(x, y);
        let drop = self.rim_drop_m();
        if d <= self.bottom_radius_m {
            -drop - self.depth_m
        } else if d < self.rim_radius_m {
            -drop - ((self.rim_radius_m - d) * self.wall_slope_deg.to_radians().tan()).min(self.depth_m)
        } else if d < self.outer_radius_m() {
            -(self.outer_radius_m() - d) * self.approach_slope_deg.to_radians().tan()
        } else {
            0.0
        }
    }

    /// Whether `(x, y)` lies inside the rim: "entered the pit".
    pub fn contains(&self, x: f64, y: f64) -> bool {
        self.distance(x, y) < self.rim_radius_m
    }

    /// The rim as a closed polygon of `n` vertices (counter-clockwise, first vertex at +x; `n` ≥ 3), inscribed in
    /// the rim circle.
    pub fn rim_polygon(&self, n: usize) -> Vec<[f64; 2]> {
        let n = n.max(3);
        (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                [
                    self.centre_m[0] + self.rim_radius_m * a.cos(),
                    self.centre_m[1] + self.rim_radius_m * a.sin(),
                ]
            })
            .collect()
    }
}

/// The `pit` terrain and its ground truth.
pub fn generate_pit(params: &PitParams, seed: u64) -> Result<(Heightmap, Pit)> {
    params.validate()?;
    let pit = Pit::draw(&params.pit, &mut stream_rng(seed, OBSTACLE_STREAM));
    let map = obstacles_on_base(
        &params.grid,
        &params.base,
        seed,
        &[pit.footprint()],
        params.pit.base_blend_m,
        |x, y| pit.profile(x, y),
    )?;
    Ok((map, pit))
}
