//! Tasks: the terrain each episode is drawn from and the reward variant.
//!
//! | task | terrain (per episode, from the reset seed) | reward |
//! |---|---|---|
//! | `walk` | perlin | eq. 14 |
//! | `avoid-pit` | pit on perlin, placed at random ahead | eq. 18 |
//! | `avoid-slope` | impassable hill on perlin, placed at random ahead | eq. 18 |
//! | `mixed` | a course of 2–3 pits and hills on perlin, one after the other ahead | eq. 18 |
//!
//! `mixed` runs 15 s episodes by default (the others 10 s): its course reaches up to ≈ 5.5 m ahead, which a
//! walk at 0.4 m/s passes within 15 s (6 m) with room for detours.

use hexapod_terrain::{TerrainKind, TerrainSpec};
use serde::{Deserialize, Serialize};

/// The three tasks of the paper, and a course of several obstacles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TaskKind {
    /// Walk straight at v_tar over perlin ground.
    Walk,
    /// Walk and stay out of a pit.
    AvoidPit,
    /// Walk and keep off an impassable hill.
    AvoidSlope,
    /// Walk a course of pits and hills, past every one without entering or climbing it.
    Mixed,
}

impl TaskKind {
    /// Every task, for contract tests and the demo.
    pub const ALL: [TaskKind; 4] =
        [TaskKind::Walk, TaskKind::AvoidPit, TaskKind::AvoidSlope, TaskKind::Mixed];

    /// CLI name.
    pub fn name(self) -> &'static str {
        match self {
            TaskKind::Walk => "walk",
            TaskKind::AvoidPit => "avoid-pit",
            TaskKind::AvoidSlope => "avoid-slope",
            TaskKind::Mixed => "mixed",
        }
    }

    /// Parse a CLI name.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.name() == s)
    }

    /// The task's default terrain generator.
    pub fn default_terrain(self) -> TerrainSpec {
        TerrainSpec::default_for(match self {
            TaskKind::Walk => TerrainKind::Perlin,
            TaskKind::AvoidPit => TerrainKind::Pit,
            TaskKind::AvoidSlope => TerrainKind::Hill,
            TaskKind::Mixed => TerrainKind::Course,
        })
    }

    /// Episode length when the config leaves it unset [s]: 10 (the paper's), 15 on `mixed`.
    pub fn default_episode_seconds(self) -> f64 {
        match self {
            TaskKind::Mixed => 15.0,
            _ => 10.0,
        }
    }

    /// The ground of an episode drawn without its obstacle (`obstacle_prob` < 1): the walk task's perlin, on
    /// the map of `spec`, since one compiled model holds one map size.
    pub fn bare_terrain(spec: &TerrainSpec) -> TerrainSpec {
        match TaskKind::Walk.default_terrain() {
            TerrainSpec::Perlin(p) => {
                TerrainSpec::Perlin(hexapod_terrain::PerlinParams { grid: spec.grid().clone(), ..p })
            }
            other => other,
        }
    }

    /// Weight of the obstacle penalty when the config leaves it unset: eq. 18 on the avoid
    /// tasks, eq. 14 (none) on walk.
    pub fn default_obstacle_weight(self) -> f64 {
        match self {
            TaskKind::Walk => 0.0,
            _ => 1.0,
        }
    }
}

/// Fixed vertical range of the height field [m] (z_min, elevation, base depth): one compiled
/// model takes every episode's terrain by rewriting `hfield_data` in place.
pub const HFIELD_RANGE: (f64, f64, f64) = (-0.4, 0.8, 0.1);
