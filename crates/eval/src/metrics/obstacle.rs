//! Metrics against the obstacles' ground truth: entering a pit, climbing a hill, getting past them. On a course
//! (several obstacles) each key sums or combines the per-obstacle values; with one obstacle it is that
//! obstacle's value.

use crate::obstacle::Obstacle;
use crate::trace::{Trace, TraceRow};

/// Number of times the robot entered a pit: transitions from "torso and all six feet outside the rim" to "the
/// torso or any foot inside" (a trace that starts inside counts one). Events, not steps, so the count does not
/// depend on the control period and one stumble over the rim is one entry. Summed over a course's pits; 0
/// without a pit.
pub fn pit_entries(trace: &Trace, obstacle: &Obstacle) -> u32 {
    obstacle.parts().into_iter().map(|o| entries_of(trace, o)).sum()
}

/// Entry events into one pit (0 for anything else).
pub(crate) fn entries_of(trace: &Trace, pit: &Obstacle) -> u32 {
    if !matches!(pit, Obstacle::Pit { .. }) {
        return 0;
    }
    let inside =
        |r: &TraceRow| pit.contains([r.pos[0], r.pos[1]]) || r.feet_xy.iter().any(|f| pit.contains(*f));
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

/// Whether the robot climbed a hill: at some step the torso is within the base radius (horizontally) and its
/// z exceeds the first row's z by more than `fraction` × the hill's height. Any hill of a course; `false`
/// without a hill.
pub fn hill_climbed(trace: &Trace, obstacle: &Obstacle, fraction: f64) -> bool {
    obstacle.parts().into_iter().any(|o| climbed(trace, o, fraction))
}

/// Whether one hill was climbed (false for anything else).
pub(crate) fn climbed(trace: &Trace, hill: &Obstacle, fraction: f64) -> bool {
    let Obstacle::Hill { height, .. } = *hill else { return false };
    let Some(z0) = trace.rows.first().map(|r| r.pos[2]) else { return false };
    trace.rows.iter().any(|r| hill.contains([r.pos[0], r.pos[1]]) && r.pos[2] - z0 > fraction * height)
}

/// Whether the torso got past the obstacle: its along-heading coordinate exceeded that of the obstacle's centre
/// plus the footprint radius at some step. On a course: past every obstacle. `None` without an obstacle.
pub fn passed_obstacle(trace: &Trace, obstacle: &Obstacle) -> Option<bool> {
    let parts = obstacle.parts();
    if parts.is_empty() {
        return None;
    }
    parts.into_iter().map(|o| passed(trace, o)).try_fold(true, |all, p| Some(all && p?))
}

/// Whether the torso got past one pit or hill (`None` for anything else).
pub(crate) fn passed(trace: &Trace, obstacle: &Obstacle) -> Option<bool> {
    let beyond = beyond_along(trace, obstacle)?;
    let frame = trace.start_frame()?;
    Some(trace.rows.iter().any(|r| frame.to_local([r.pos[0], r.pos[1]])[0] > beyond))
}

/// Along-heading coordinate of one obstacle's far edge, centre plus footprint radius [m].
pub(crate) fn beyond_along(trace: &Trace, obstacle: &Obstacle) -> Option<f64> {
    let (centre, radius) = obstacle.footprint()?;
    Some(trace.start_frame()?.to_local(centre)[0] + radius)
}
