//! Ground truth of the obstacles on a map, as the metrics need it: none, one pit or hill, or a course of several.
//! The terrain crate's own description is converted into this (its generator knows more; the metrics only need
//! the footprints).

use serde::{Deserialize, Serialize};

/// The obstacle on an episode's map, in world coordinates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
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
    /// A course (the `mixed` task): several pits and hills, in order along the start heading.
    Course {
        /// The pits and hills.
        obstacles: Vec<Obstacle>,
    },
}

impl Obstacle {
    /// Centre and footprint radius (rim or base) of a single pit or hill [m]; `None` without one or for a course
    /// (see [`Obstacle::parts`]).
    pub fn footprint(&self) -> Option<([f64; 2], f64)> {
        match self {
            Obstacle::None | Obstacle::Course { .. } => None,
            Obstacle::Pit { centre, rim_radius, .. } => Some((*centre, *rim_radius)),
            Obstacle::Hill { centre, base_radius, .. } => Some((*centre, *base_radius)),
        }
    }

    /// The single pits and hills: none, this one, or a course's (nested courses flattened), in their order.
    pub fn parts(&self) -> Vec<&Obstacle> {
        match self {
            Obstacle::None => Vec::new(),
            Obstacle::Pit { .. } | Obstacle::Hill { .. } => vec![self],
            Obstacle::Course { obstacles } => obstacles.iter().flat_map(Obstacle::parts).collect(),
        }
    }

    /// Whether the world point `p` lies strictly inside the footprint (of any part, for a course).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        match self.footprint() {
            Some((c, r)) => (p[0] - c[0]).hypot(p[1] - c[1]) < r,
            None => self.parts().iter().any(|o| o.footprint().is_some() && o.contains(p)),
        }
    }
}
