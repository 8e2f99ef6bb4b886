//! Ground truth of the one obstacle on a map, as the metrics need it. The terrain crate's own description is
//! converted into this (its generator knows more; the metrics only need the footprint).

use serde::{Deserialize, Serialize};

/// The obstacle on an episode's map, in world coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Obstacle {
    /// No obstacle (the walk task).
    #[default]
    None,
    /// A pit (valley): a point is "in the pit" when it lies within `rim_radius` of `centre`.
    Pit {
        /// World (x, y) of the pit's centre [m].
        centre: [f64; 2],
        /// Horizontal radius of the rim [m].
        rim_radius: f64,
        /// Width of the sloped approach ring outside the rim, where the ground starts to fall
        /// towards it [m]; drawn on the path figure, not part of "in the pit". 0 in files
        /// written before it was recorded.
        #[serde(default)]
        approach_width: f64,
    },
    /// An impassable hill: its footprint is the disc of `base_radius` around `centre`.
    Hill {
        /// World (x, y) of the summit [m].
        centre: [f64; 2],
        /// Horizontal radius of the base [m].
        base_radius: f64,
        /// Summit height above the surrounding ground [m].
        height: f64,
    },
}

impl Obstacle {
    /// Centre and footprint radius (rim or base) [m], `None` without an obstacle.
    pub fn footprint(&self) -> Option<([f64; 2], f64)> {
        match *self {
            Obstacle::None => None,
            Obstacle::Pit { centre, rim_radius, .. } => Some((centre, rim_radius)),
            Obstacle::Hill { centre, base_radius, .. } => Some((centre, base_radius)),
        }
    }

    /// Whether the world point `p` lies strictly inside the footprint.
    pub fn contains(&self, p: [f64; 2]) -> bool {
        self.footprint().is_some_and(|(c, r)| (p[0] - c[0]).hypot(p[1] - c[1]) < r)
    }
}
