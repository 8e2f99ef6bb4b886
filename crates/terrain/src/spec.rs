//! The terrain kinds, their parameters as one tagged enum, and a generated [`Terrain`] with its ground truth.

use serde::{Deserialize, Serialize};

use crate::course::{generate_course, CourseParams};
use crate::error::{Result, TerrainError};
use crate::grid::GridParams;
use crate::heightmap::Heightmap;
use crate::hill::{generate_hill, Hill, HillParams};
use crate::obstacle::Footprint;
use crate::perlin::{generate_perlin, PerlinParams};
use crate::pit::{generate_pit, Pit, PitParams};

/// The terrain kinds (`flat | perlin | hill | pit | course` on the command line).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TerrainKind {
    /// Level ground at z = 0.
    Flat,
    /// Fractal Perlin noise, walkable.
    Perlin,
    /// An impassable hill, optionally on perlin ground.
    Hill,
    /// A pit too deep to step out of, optionally on perlin ground.
    Pit,
    /// Two or three pits and hills one after the other, on perlin ground.
    Course,
}

impl TerrainKind {
    /// Every kind, in CLI order.
    pub const ALL: [TerrainKind; 5] =
        [TerrainKind::Flat, TerrainKind::Perlin, TerrainKind::Hill, TerrainKind::Pit, TerrainKind::Course];

    /// The lowercase name (`"perlin"`, ...).
    pub fn name(self) -> &'static str {
        match self {
            TerrainKind::Flat => "flat",
            TerrainKind::Perlin => "perlin",
            TerrainKind::Hill => "hill",
            TerrainKind::Pit => "pit",
            TerrainKind::Course => "course",
        }
    }
}

impl std::fmt::Display for TerrainKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for TerrainKind {
    type Err = TerrainError;
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| TerrainError::param("kind", s, "must be one of flat, perlin, hill, pit, course"))
    }
}

/// Parameters of the `flat` terrain.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FlatParams {
    /// Map extent and resolution.
    pub grid: GridParams,
}

/// A terrain kind with its parameters; in TOML, a table with `kind = "pit"` and that kind's tables.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum TerrainSpec {
    /// Level ground.
    Flat(FlatParams),
    /// Perlin noise.
    Perlin(PerlinParams),
    /// A hill.
    Hill(HillParams),
    /// A pit.
    Pit(PitParams),
    /// A course of pits and hills.
    Course(CourseParams),
}

/// One obstacle of a generated terrain, for an evaluator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Obstacle {
    /// A hill.
    Hill(Hill),
    /// A pit.
    Pit(Pit),
}

impl Obstacle {
    /// The disc the obstacle occupies (pit with its approach ring, hill base).
    pub(crate) fn footprint(&self) -> Footprint {
        match self {
            Obstacle::Pit(p) => p.footprint(),
            Obstacle::Hill(h) => h.footprint(),
        }
    }

    /// The obstacle's own height at `(x, y)` [m] (0 outside its footprint).
    pub fn profile(&self, x: f64, y: f64) -> f64 {
        match self {
            Obstacle::Pit(p) => p.profile(x, y),
            Obstacle::Hill(h) => h.profile(x, y),
        }
    }

    /// Radius of the footprint [m]: the pit's rim plus approach ring, or the hill's base.
    pub fn footprint_radius_m(&self) -> f64 {
        self.footprint().radius
    }

    /// World (x, y) of the centre [m].
    pub fn centre_m(&self) -> [f64; 2] {
        self.footprint().centre
    }
}

/// A generated terrain: the height map plus the ground truth an evaluator needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Terrain {
    /// Which generator made it.
    pub kind: TerrainKind,
    /// The seed it was made from.
    pub seed: u64,
    /// The heights.
    pub heightmap: Heightmap,
    /// Every hill and pit, in order along +x (none, one, or a course's several); each profile is exact: the
    /// base noise is faded out over every footprint.
    pub obstacles: Vec<Obstacle>,
}

impl TerrainSpec {
    /// The default parameters of `kind`.
    pub fn default_for(kind: TerrainKind) -> Self {
        match kind {
            TerrainKind::Flat => TerrainSpec::Flat(FlatParams::default()),
            TerrainKind::Perlin => TerrainSpec::Perlin(PerlinParams::default()),
            TerrainKind::Hill => TerrainSpec::Hill(HillParams::default()),
            TerrainKind::Pit => TerrainSpec::Pit(PitParams::default()),
            TerrainKind::Course => TerrainSpec::Course(CourseParams::default()),
        }
    }

    /// The kind.
    pub fn kind(&self) -> TerrainKind {
        match self {
            TerrainSpec::Flat(_) => TerrainKind::Flat,
            TerrainSpec::Perlin(_) => TerrainKind::Perlin,
            TerrainSpec::Hill(_) => TerrainKind::Hill,
            TerrainSpec::Pit(_) => TerrainKind::Pit,
            TerrainSpec::Course(_) => TerrainKind::Course,
        }
    }

    /// Checks every parameter; the error names it by its dotted key (e.g. `pit.depth_m`).
    pub fn validate(&self) -> Result<()> {
        match self {
            TerrainSpec::Flat(p) => p.grid.validate("grid"),
            TerrainSpec::Perlin(p) => p.validate(),
            TerrainSpec::Hill(p) => p.validate(),
            TerrainSpec::Pit(p) => p.validate(),
            TerrainSpec::Course(p) => p.validate(),
        }
    }

    /// Generates the terrain: a pure function of the parameters and `seed`.
    pub fn generate(&self, seed: u64) -> Result<Terrain> {
        let (heightmap, obstacles) = match self {
            TerrainSpec::Flat(p) => {
                p.grid.validate("grid")?;
                (p.grid.build(|_, _| 0.0)?, Vec::new())
            }
            TerrainSpec::Perlin(p) => (generate_perlin(p, seed)?, Vec::new()),
            TerrainSpec::Hill(p) => {
                let (map, hill) = generate_hill(p, seed)?;
                (map, vec![Obstacle::Hill(hill)])
            }
            TerrainSpec::Pit(p) => {
                let (map, pit) = generate_pit(p, seed)?;
                (map, vec![Obstacle::Pit(pit)])
            }
            TerrainSpec::Course(p) => generate_course(p, seed)?,
        };
        Ok(Terrain { kind: self.kind(), seed, heightmap, obstacles })
    }

    /// The same parameters on another map: for tasks that share one compiled height field (one model holds
    /// one map size), e.g. a curriculum that mixes the course's 8 m map with the 6 m maps of the other kinds.
    pub fn with_grid(&self, grid: &GridParams) -> TerrainSpec {
        let mut spec = self.clone();
        match &mut spec {
            TerrainSpec::Flat(p) => p.grid = grid.clone(),
            TerrainSpec::Perlin(p) => p.grid = grid.clone(),
            TerrainSpec::Hill(p) => p.grid = grid.clone(),
            TerrainSpec::Pit(p) => p.grid = grid.clone(),
            TerrainSpec::Course(p) => p.grid = grid.clone(),
        }
        spec
    }

    /// The map extent and resolution.
    pub fn grid(&self) -> &GridParams {
        match self {
            TerrainSpec::Flat(p) => &p.grid,
            TerrainSpec::Perlin(p) => &p.grid,
            TerrainSpec::Hill(p) => &p.grid,
            TerrainSpec::Pit(p) => &p.grid,
            TerrainSpec::Course(p) => &p.grid,
        }
    }
}

impl Terrain {
    /// The first pit, if this terrain has one.
    pub fn pit(&self) -> Option<&Pit> {
        self.pits().next()
    }

    /// The first hill, if this terrain has one.
    pub fn hill(&self) -> Option<&Hill> {
        self.hills().next()
    }

    /// Every pit, in order along +x.
    pub fn pits(&self) -> impl Iterator<Item = &Pit> {
        self.obstacles.iter().filter_map(|o| match o {
            Obstacle::Pit(p) => Some(p),
            Obstacle::Hill(_) => None,
        })
    }

    /// Every hill, in order along +x.
    pub fn hills(&self) -> impl Iterator<Item = &Hill> {
        self.obstacles.iter().filter_map(|o| match o {
            Obstacle::Hill(h) => Some(h),
            Obstacle::Pit(_) => None,
        })
    }

    /// Whether `(x, y)` is inside the rim of any pit (false without a pit).
    pub fn inside_pit(&self, x: f64, y: f64) -> bool {
        self.pits().any(|p| p.contains(x, y))
    }

    /// Whether `(x, y)` is over the part of any hill at least `z_threshold` [m] above the surrounding ground
    /// (false without a hill); `z_threshold = 0` is the whole footprint.
    pub fn on_hill(&self, x: f64, y: f64, z_threshold: f64) -> bool {
        self.hills().any(|h| h.on_hill(x, y, z_threshold))
    }

    /// Whether `(x, y)` is on any obstacle's footprint (hill base, or the pit with its approach ring: the
    /// designed slopes, not the base ground).
    pub fn in_obstacle(&self, x: f64, y: f64) -> bool {
        self.obstacles.iter().any(|o| o.footprint().contains(x, y))
    }
}
