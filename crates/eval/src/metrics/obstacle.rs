//! Metrics against the obstacle's ground truth: entering the pit, climbing the hill, getting past either.

use crate::obstacle::Obstacle;
use crate::trace::{Trace, TraceRow};

/// Number of times the robot entered the pit: transitions from "torso and all six feet outside the rim" to "the
/// torso or any foot inside" (a trace that starts inside counts one). Events, not steps, so the count does not
/// depend on the control period and one stumble over the rim is one entry. 0 without a pit.
pub fn pit_entries(trace: &Trace, obstacle: &Obstacle) -> u32 {
    if !matches!(obstacle, Obstacle::Pit { .. }) {
        return 0;
    }
    let inside = |r: &TraceRow| {
        obstacle.contains([r.pos[0], r.pos[1]]) || r.feet_xy.iter().any(|f| obstacle.contains(*f))
    };
    let mut was_inside = false;
    let mut entries = 0;
    for row in &trace.rows {
        let now = inside(row);
        if now && !was_inside {
            entries += 1;
        }
        was_inside = now;
    }
    entries
}

/// Whether the robot climbed the hill: at some step the torso is within the base radius (horizontally) and its
/// z exceeds the first row's z by more than `fraction` × the hill's height. `false` without a hill.
pub fn hill_climbed(trace: &Trace, obstacle: &Obstacle, fraction: f64) -> bool {
    let Obstacle::Hill { height, .. } = *obstacle else { return false };
    let Some(z0) = trace.rows.first().map(|r| r.pos[2]) else { return false };
    trace.rows.iter().any(|r| obstacle.contains([r.pos[0], r.pos[1]]) && r.pos[2] - z0 > fraction * height)
}

/// Whether the torso got past the obstacle: its along-heading coordinate exceeded that of the obstacle's centre
/// plus the footprint radius at some step. `None` without an obstacle.
pub fn passed_obstacle(trace: &Trace, obstacle: &Obstacle) -> Option<bool> {
    let (centre, radius) = obstacle.footprint()?;
    let frame = trace.start_frame()?;
    let beyond = frame.to_local(centre)[0] + radius;
    Some(trace.rows.iter().any(|r| frame.to_local([r.pos[0], r.pos[1]])[0] > beyond))
}
