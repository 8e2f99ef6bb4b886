//! Per-obstacle metrics on a course (the `mixed` task): for each pit or hill, whether it was entered or climbed,
//! whether the torso got past it, and where the evasion of it began.
//!
//! Evasion onset of obstacle k: the path is cut into legs, leg k running from the first step past obstacle
//! k − 1's far edge (the trace's start for k = 0) to the first step past obstacle k's far edge. Within leg k,
//! the onset is the first point that strays more than `evasion_lateral_m` sideways from the leg's first point.
//! That is the episode's `evasion_onset_m` rule applied per leg, so on a course's first obstacle both agree. A
//! detour still swinging back from obstacle k − 1 at the start of leg k reads as an early onset for obstacle k.

use serde::{Deserialize, Serialize};

use super::obstacle::{beyond_along, climbed, entries_of, passed};
use crate::obstacle::Obstacle;
use crate::trace::{StartFrame, Trace};

/// What happened at one obstacle of a course; the objects of an episode's `course` list.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObstacleMetrics {
    /// `pit` or `hill`.
    pub kind: String,
    /// World (x, y) of its centre [m].
    pub centre_m: [f64; 2],
    /// Radius of the disc it occupies [m]: a pit's rim plus its approach ring, a hill's base (the
    /// disc the env's detour reference goes round). 0 in files written before it was recorded.
    #[serde(default)]
    pub footprint_radius_m: f64,
    /// Entry events into this pit (0 for a hill).
    pub pit_entries: u32,
    /// Whether the torso climbed this hill (false for a pit).
    pub hill_climbed: bool,
    /// Whether the torso got beyond its far edge.
    pub passed: bool,
    /// Along-heading distance from the start where the evasion of it began [m]; null if the path never strayed
    /// on its leg (see the module doc).
    pub evasion_onset_m: Option<f64>,
    /// How far before the footprint's near edge (centre − rim or base radius, along the heading) that onset
    /// lies [m]; negative once past the edge; null without an onset.
    pub onset_before_edge_m: Option<f64>,
}

/// One record per pit or hill of a course, in the course's order; `None` unless `obstacle` is a course.
pub fn course_metrics(
    trace: &Trace,
    obstacle: &Obstacle,
    evasion_lateral_m: f64,
    hill_climb_fraction: f64,
) -> Option<Vec<ObstacleMetrics>> {
    if !matches!(obstacle, Obstacle::Course { .. }) {
        return None;
    }
    let frame = trace.start_frame()?;
    let local: Vec<[f64; 2]> = trace.rows.iter().map(|r| frame.to_local([r.pos[0], r.pos[1]])).collect();
    let mut leg_start = Some(0usize);
    let mut out = Vec::new();
    for part in obstacle.parts() {
        let (centre, radius) = part.footprint()?;
        let beyond = beyond_along(trace, part)?;
        let leg_end = local.iter().position(|p| p[0] > beyond).unwrap_or(local.len());
        let onset = leg_start.and_then(|s| first_stray(&local[s..leg_end.max(s)], evasion_lateral_m));
        out.push(ObstacleMetrics {
            kind: if matches!(part, Obstacle::Pit { .. }) { "pit" } else { "hill" }.into(),
            centre_m: centre,
            footprint_radius_m: match part {
                Obstacle::Pit { rim_radius, approach_width, .. } => rim_radius + approach_width,
                _ => radius,
            },
            pit_entries: entries_of(trace, part),
            hill_climbed: climbed(trace, part, hill_climb_fraction),
            passed: passed(trace, part)?,
            evasion_onset_m: onset,
            onset_before_edge_m: before_edge(&frame, centre, radius, onset),
        });
        leg_start = (leg_end < local.len()).then_some(leg_end);
    }
    Some(out)
}

/// How far before the near edge of the footprint at `centre` with `radius` (along the start heading) the
/// along-heading `onset` lies [m]: the rule of every onset-before-edge figure.
pub(super) fn before_edge(
    frame: &StartFrame,
    centre: [f64; 2],
    radius: f64,
    onset: Option<f64>,
) -> Option<f64> {
    let near_edge = frame.to_local(centre)[0] - radius;
    onset.map(|a| near_edge - a)
}

/// Along coordinate of the first point of `leg` more than `lateral_m` sideways of its first point.
fn first_stray(leg: &[[f64; 2]], lateral_m: f64) -> Option<f64> {
    let y0 = leg.first()?[1];
    leg.iter().find(|p| (p[1] - y0).abs() > lateral_m).map(|p| p[0])
}
