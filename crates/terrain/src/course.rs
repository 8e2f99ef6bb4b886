//! A course: two or three obstacles, each a pit or a hill, one after the other along the start heading (+x) on
//! perlin ground.
//!
//! Layout, drawn from the seed: the number of obstacles n ∈ [`min_count`, `max_count`]; then for each obstacle
//! in turn its kind (a pit with probability `pit_probability`), its size (the pit and hill profiles of
//! [`crate::Pit`] and [`crate::Hill`]), the lateral position y of its centre and the gap to the next. The first
//! footprint's near edge lies `first_edge_m` ahead of the spawn; each next one starts `gap_m` beyond the far
//! edge of the one before (footprint = pit rim plus approach ring, or hill base), so the footprints never come
//! closer than the smallest gap and there is room to go around one before meeting the next. |y| stays within
//! the smallest footprint radius, so a straight walk from the spawn meets every obstacle in turn.
//!
//! Defaults: a 3-obstacle course ends at most ≈ 5.5 m ahead (≈ 4.4 m typical), which a walk at 0.4 m/s passes
//! within the mixed task's 15 s episode (6 m) with room for detours; the default map therefore runs to x = 7 m
//! (6 m walk plus 1 m margin) instead of the other kinds' 5 m.
//!
//! [`min_count`]: CourseLayout::min_count
//! [`max_count`]: CourseLayout::max_count

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::error::{check_range, Result, TerrainError};
use crate::grid::GridParams;
use crate::heightmap::Heightmap;
use crate::hill::{Hill, HillSize};
use crate::obstacle::{obstacles_on_base, Footprint};
use crate::perlin::NoiseParams;
use crate::pit::{Pit, PitSize};
use crate::range::SeedRange;
use crate::seeds::{stream_rng, OBSTACLE_STREAM};
use crate::spec::Obstacle;

/// Largest number of obstacles on a course.
pub const MAX_COURSE_OBSTACLES: u32 = 6;

/// How many obstacles a course has and where they go; each range is drawn from the seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CourseLayout {
    /// Fewest obstacles; default 2. Range 1..=6.
    pub min_count: u32,
    /// Most obstacles; default 3. Range `min_count`..=6.
    pub max_count: u32,
    /// Probability that an obstacle is a pit rather than a hill [-]; default 0.5. Range [0, 1].
    pub pit_probability: f64,
    /// Distance along +x from the spawn to the near edge of the first footprint [m]; default [0.45, 0.7]: the
    /// first obstacle is met after 1–2 s at 0.4 m/s. Bounds [`spawn_clear_m`, 10].
    ///
    /// [`spawn_clear_m`]: CourseLayout::spawn_clear_m
    pub first_edge_m: SeedRange,
    /// Gap along +x between one footprint's far edge and the next one's near edge [m]; default [0.5, 0.75]:
    /// longer than the 0.40 m body, so the robot can turn back towards the line between two obstacles. Bounds
    /// [0.2, 5].
    pub gap_m: SeedRange,
    /// World y of each obstacle's centre [m]; default [−0.3, 0.3], so that no fixed veer clears every draw and
    /// a straight walk meets every obstacle. Bounds: |y| at most the smallest footprint radius.
    pub lateral_m: SeedRange,
    /// Width of the ring outside each footprint over which the perlin base fades in [m]; default 0.15. Range
    /// [0, 1].
    pub base_blend_m: f64,
    /// Every footprint stays at least this far from the origin [m]; default 0.35 (half the body plus a stride).
    /// Range [0, 2].
    pub spawn_clear_m: f64,
}

impl Default for CourseLayout {
    fn default() -> Self {
        Self {
            min_count: 2,
            max_count: 3,
            pit_probability: 0.5,
            first_edge_m: SeedRange::new(0.45, 0.7),
            gap_m: SeedRange::new(0.5, 0.75),
            lateral_m: SeedRange::new(-0.3, 0.3),
            base_blend_m: 0.15,
            spawn_clear_m: 0.35,
        }
    }
}

/// Parameters of the `course` terrain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CourseParams {
    /// Map extent and resolution; default as [`GridParams`] but to x = 7 m (see the module doc).
    pub grid: GridParams,
    /// Perlin ground around the obstacles; default as [`NoiseParams`] but 0.02 m amplitude, as under a pit.
    pub base: NoiseParams,
    /// Count and placement.
    pub course: CourseLayout,
    /// Size of each pit; default as the pit terrain's but smaller, so three obstacles fit one episode: rim
    /// radius [0.25, 0.35] m, approach ring 0.15 m (depth [0.15, 0.25] m and walls [55, 70]° as there).
    pub pit: PitSize,
    /// Size of each hill; default as the hill terrain's but a top radius of [0.13, 0.20] m, for a base radius
    /// of 0.31–0.56 m (height [0.18, 0.25] m and flanks [35, 45]° as there: impassable).
    pub hill: HillSize,
}

impl Default for CourseParams {
    fn default() -> Self {
        Self {
            grid: GridParams { x_max_m: 7.0, ..GridParams::default() },
            base: NoiseParams { amplitude_m: 0.02, ..NoiseParams::default() },
            course: CourseLayout::default(),
            pit: PitSize {
                rim_radius_m: SeedRange::new(0.25, 0.35),
                approach_width_m: 0.15,
                ..PitSize::default()
            },
            hill: HillSize { top_radius_m: SeedRange::new(0.13, 0.20), ..HillSize::default() },
        }
    }
}

impl CourseParams {
    /// Checks every field, naming it by its dotted key.
    pub fn validate(&self) -> Result<()> {
        self.grid.validate("grid")?;
        self.base.validate("base")?;
        self.pit.validate("pit")?;
        self.hill.validate("hill")?;
        let c = &self.course;
        if !(1..=MAX_COURSE_OBSTACLES).contains(&c.min_count) {
            let reason = format!("must be in 1..={MAX_COURSE_OBSTACLES}");
            return Err(TerrainError::param("course.min_count", c.min_count, reason));
        }
        if !(c.min_count..=MAX_COURSE_OBSTACLES).contains(&c.max_count) {
            let reason = format!("must be in course.min_count..={MAX_COURSE_OBSTACLES} ({}..)", c.min_count);
            return Err(TerrainError::param("course.max_count", c.max_count, reason));
        }
        check_range("course.pit_probability", c.pit_probability, 0.0, 1.0)?;
        check_range("course.base_blend_m", c.base_blend_m, 0.0, 1.0)?;
        check_range("course.spawn_clear_m", c.spawn_clear_m, 0.0, 2.0)?;
        c.first_edge_m.validate("course.first_edge_m", c.spawn_clear_m, 10.0)?;
        c.gap_m.validate("course.gap_m", 0.2, 5.0)?;
        c.lateral_m.validate("course.lateral_m", -25.0, 25.0)?;
        let smallest = self.smallest_radius();
        if c.lateral_m.min.abs().max(c.lateral_m.max.abs()) > smallest {
            let reason = format!(
                "|y| must stay within the smallest footprint radius {smallest:.3} m, so that a straight walk \
                 meets every obstacle"
            );
            return Err(TerrainError::param("course.lateral_m", c.lateral_m, reason));
        }
        self.check_fits_map()
    }

    /// The footprint radii the kinds drawn with nonzero probability can have, `[smallest, largest]` [m].
    fn radius_bounds(&self) -> [f64; 2] {
        let p = self.course.pit_probability;
        let mut bounds = [f64::INFINITY, 0.0f64];
        if p > 0.0 {
            bounds = [self.pit.min_outer_radius_m(), self.pit.max_outer_radius_m()];
        }
        if p < 1.0 {
            bounds =
                [bounds[0].min(self.hill.min_base_radius_m()), bounds[1].max(self.hill.max_base_radius_m())];
        }
        bounds
    }

    fn smallest_radius(&self) -> f64 {
        self.radius_bounds()[0]
    }

    /// The longest course with every fade ring stays on the map.
    fn check_fits_map(&self) -> Result<()> {
        let c = &self.course;
        let largest = self.radius_bounds()[1];
        let n = f64::from(c.max_count);
        let far = c.first_edge_m.max + n * 2.0 * largest + (n - 1.0) * c.gap_m.max;
        let margin = c.base_blend_m + self.grid.cell_m;
        if far + margin > self.grid.x_max_m {
            let reason = format!(
                "the longest course ({} obstacles of radius up to {largest:.3} m) ends at x = {far:.3} m, and its \
                 fade ring needs {margin:.3} m more",
                c.max_count
            );
            return Err(TerrainError::param("grid.x_max_m", self.grid.x_max_m, reason));
        }
        let side = c.lateral_m.min.abs().max(c.lateral_m.max.abs()) + largest;
        if side + margin > self.grid.half_width_m {
            let reason = format!("a footprint can reach |y| = {side:.3} m, plus {margin:.3} m of fade ring");
            return Err(TerrainError::param("grid.half_width_m", self.grid.half_width_m, reason));
        }
        Ok(())
    }
}

/// Draws the obstacles of a course, in order along +x (see the module doc for the order of the draws).
pub fn draw_course(params: &CourseParams, rng: &mut impl Rng) -> Vec<Obstacle> {
    let c = &params.course;
    let n = rng.gen_range(c.min_count..=c.max_count);
    let mut edge = c.first_edge_m.sample(rng);
    let mut out = Vec::with_capacity(n as usize);
    for _ in 0..n {
        let is_pit = rng.gen::<f64>() < c.pit_probability;
        let mut obstacle = if is_pit {
            Obstacle::Pit(Pit::draw_at(&params.pit, [0.0, 0.0], rng))
        } else {
            Obstacle::Hill(Hill::draw_at(&params.hill, [0.0, 0.0], rng))
        };
        let radius = obstacle.footprint_radius_m();
        let centre = [edge + radius, c.lateral_m.sample(rng)];
        match &mut obstacle {
            Obstacle::Pit(p) => p.centre_m = centre,
            Obstacle::Hill(h) => h.centre_m = centre,
        }
        edge = centre[0] + radius + c.gap_m.sample(rng);
        out.push(obstacle);
    }
    out
}

/// The `course` terrain and its obstacles, in order along +x.
pub fn generate_course(params: &CourseParams, seed: u64) -> Result<(Heightmap, Vec<Obstacle>)> {
    params.validate()?;
    let obstacles = draw_course(params, &mut stream_rng(seed, OBSTACLE_STREAM));
    let footprints: Vec<Footprint> = obstacles.iter().map(Obstacle::footprint).collect();
    let profile = |x: f64, y: f64| obstacles.iter().map(|o| o.profile(x, y)).sum::<f64>();
    let map = obstacles_on_base(
        &params.grid,
        &params.base,
        seed,
        &footprints,
        params.course.base_blend_m,
        profile,
    )?;
    Ok((map, obstacles))
}
