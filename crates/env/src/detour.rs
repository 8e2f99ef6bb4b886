//! The reference direction of `velocity = "detour"`: the bearing to the goal, or, once the body
//! can have felt an obstacle that blocks the way to it, the way round that obstacle.
//!
//! Every obstacle is a disc (a pit with its approach ring, a hill's base) grown by a clearance
//! `c` for the robot's half width: `R = r + c`. An obstacle is *felt* once the torso is within
//! `r + notice` of its centre (the front feet then stand on its approach ring or flank), and it
//! *blocks* when the straight line to the goal passes within `R` of its centre ahead of the robot.
//! For the nearest felt, blocking obstacle at distance `d` and bearing `α`, the direction is the
//! tangent to the grown disc, `α ± asin(R/d)` (inside it, `α ± π/2`: along its edge), on the side
//! nearer the goal's bearing. The speed reward (eq. 15) then pays progress along the way round
//! as it pays progress towards the goal, the heading penalty (eq. 16) is taken against it, and
//! before the body can have felt anything the reward is the `goal` reward: it never asks the
//! blind actor to react to what it cannot sense.
//!
//! With `escape_m > 0` the velocity reference (not the heading's) turns further, from the tangent
//! at the grown disc's edge to straight away from the centre at `escape_m` inside it: the scripted
//! pit reflex found that turning on a pit's approach slope slides the body in, and that backing off
//! the slope before turning does not (`crate::reflex`). Walking out of the ring then pays as
//! progress, and going round pays once out.

use hexapod_sim::attitude::wrap_angle;
use serde::{Deserialize, Serialize};

/// Settings of the detour direction (`[env.detour]`: the way round with `velocity = "detour"`;
/// in every mode but `horizontal`, when the `drift` and `cruise` terms stop charging).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DetourConfig {
    /// How far outside an obstacle's footprint the torso is when the body feels it [m].
    /// Default 0.3: the front feet reach ≈ 0.2 m ahead of the torso, and a pit's approach ring
    /// starts sloping at the footprint's edge.
    pub notice_m: f64,
    /// Clearance added to the footprint for the way round [m]. Default 0.2, the half width
    /// of the robot with its feet out.
    pub clearance_m: f64,
    /// Depth inside the grown disc over which the velocity reference turns from the tangent to
    /// straight away from the centre [m]. Default 0: along the edge at any depth.
    pub escape_m: f64,
}

impl Default for DetourConfig {
    fn default() -> Self {
        Self { notice_m: 0.3, clearance_m: 0.2, escape_m: 0.0 }
    }
}

/// The references of eq. 15 and 16 in `detour` mode: unit world (x, y) directions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DetourReference {
    /// Direction the speed reward (eq. 15) takes the velocity along.
    pub velocity: [f64; 2],
    /// Direction the heading penalty (eq. 16) is taken against.
    pub heading: [f64; 2],
    /// A felt blocking obstacle turned both from the goal's bearing.
    pub deflected: bool,
}

/// An obstacle's footprint: centre (x, y) [m] and radius [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// World (x, y) of the centre [m].
    pub centre: [f64; 2],
    /// Radius [m].
    pub radius: f64,
}

/// Unit reference direction (world x, y) from `pos` towards `goal` around the felt obstacles
/// (the heading reference of [`detour_reference`]).
pub fn detour_direction(
    pos: [f64; 2],
    goal: [f64; 2],
    discs: impl IntoIterator<Item = Disc>,
    cfg: &DetourConfig,
) -> [f64; 2] {
    detour_reference(pos, goal, discs, cfg).heading
}

/// Both references from `pos` towards `goal` around the felt obstacles.
pub fn detour_reference(
    pos: [f64; 2],
    goal: [f64; 2],
    discs: impl IntoIterator<Item = Disc>,
    cfg: &DetourConfig,
) -> DetourReference {
    let (gx, gy) = (goal[0] - pos[0], goal[1] - pos[1]);
    let goal_dist = gx.hypot(gy).max(1e-9);
    let goal_bearing = gy.atan2(gx);
    let blocking = discs
        .into_iter()
        .filter_map(|o| {
            let (dx, dy) = (o.centre[0] - pos[0], o.centre[1] - pos[1]);
            let d = dx.hypot(dy);
            let grown = o.radius + cfg.clearance_m;
            let along = (dx * gx + dy * gy) / goal_dist;
            let across = (dx * gy - dy * gx).abs() / goal_dist;
            let felt = d < o.radius + cfg.notice_m;
            let blocks = along > 0.0 && along < goal_dist + grown && across < grown;
            (felt && blocks).then_some((d, dy.atan2(dx), grown))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0));
    let Some((d, alpha, grown)) = blocking else {
        let to_goal = [gx / goal_dist, gy / goal_dist];
        return DetourReference { velocity: to_goal, heading: to_goal, deflected: false };
    };
    let half = if d > grown { (grown / d).asin() } else { std::f64::consts::FRAC_PI_2 };
    let off = |a: f64| wrap_angle(a - goal_bearing).abs();
    let (left, right) = (alpha + half, alpha - half);
    let (dir, side) = if off(left) <= off(right) { (left, 1.0) } else { (right, -1.0) };
    let depth = if cfg.escape_m > 0.0 { ((grown - d) / cfg.escape_m).clamp(0.0, 1.0) } else { 0.0 };
    let away = dir + side * depth * std::f64::consts::FRAC_PI_2;
    DetourReference { velocity: [away.cos(), away.sin()], heading: [dir.cos(), dir.sin()], deflected: true }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CFG: DetourConfig = DetourConfig { notice_m: 0.3, clearance_m: 0.2, escape_m: 0.0 };
    const GOAL: [f64; 2] = [6.0, 0.0];

    fn angle(v: [f64; 2]) -> f64 {
        v[1].atan2(v[0])
    }

    #[test]
    fn without_a_felt_blocking_obstacle_it_is_the_goal_bearing() {
        assert_eq!(detour_direction([0.0, 0.0], GOAL, [], &CFG), [1.0, 0.0]);
        // Ahead on the line but not yet felt (1.6 m away, footprint 0.6 m, notice 0.3 m).
        let far = Disc { centre: [1.6, 0.0], radius: 0.6 };
        assert_eq!(detour_direction([0.0, 0.0], GOAL, [far], &CFG), [1.0, 0.0]);
        // Felt (0.93 < 0.95 m) but beside the way: 0.88 m off the line, grown radius 0.85 m.
        let beside = Disc { centre: [0.3, 0.88], radius: 0.65 };
        assert_eq!(detour_direction([0.0, 0.0], GOAL, [beside], &CFG), [1.0, 0.0]);
        // Felt, but already behind.
        let behind = Disc { centre: [-0.5, 0.1], radius: 0.6 };
        assert_eq!(detour_direction([0.0, 0.0], GOAL, [behind], &CFG), [1.0, 0.0]);
        for o in [far, beside, behind] {
            assert!(!detour_reference([0.0, 0.0], GOAL, [o], &CFG).deflected);
        }
    }

    #[test]
    fn a_felt_blocking_obstacle_is_passed_on_its_far_side_along_the_tangent() {
        // Centre 0.75 m ahead and 0.1 m to the left: felt (0.757 < 0.9), grown radius 0.8 > d,
        // so the direction runs along its edge, on the right (away from the centre's side).
        let o = Disc { centre: [0.75, 0.1], radius: 0.6 };
        let a = angle(detour_direction([0.0, 0.0], GOAL, [o], &CFG));
        let alpha = 0.1f64.atan2(0.75);
        assert!((a - (alpha - std::f64::consts::FRAC_PI_2)).abs() < 1e-12, "{a}");
        assert!(detour_reference([0.0, 0.0], GOAL, [o], &CFG).deflected);
        // From 0.78 m (felt: < 0.85) a 0.55-m footprint's grown disc (0.75 m) is seen under
        // ±asin(0.75/0.78).
        let o = Disc { centre: [0.78, -0.0], radius: 0.55 };
        let a = angle(detour_direction([0.0, 0.0], GOAL, [o], &CFG));
        assert!((a.abs() - (0.75f64 / 0.78).asin()).abs() < 1e-12, "{a}");
        // A centre to the right sends it left.
        let o = Disc { centre: [0.7, -0.2], radius: 0.6 };
        assert!(angle(detour_direction([0.0, 0.0], GOAL, [o], &CFG)) > 0.5);
    }

    #[test]
    fn the_nearest_felt_obstacle_decides() {
        let near = Disc { centre: [0.7, 0.1], radius: 0.6 };
        let next = Disc { centre: [0.75, -0.1], radius: 0.6 };
        let both = detour_direction([0.0, 0.0], GOAL, [next, near], &CFG);
        assert_eq!(both, detour_direction([0.0, 0.0], GOAL, [near], &CFG));
        assert!((both[0].hypot(both[1]) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn deep_in_the_grown_disc_the_velocity_reference_points_away_from_the_centre() {
        let cfg = DetourConfig { escape_m: 0.2, ..CFG };
        // Centre 0.6 m ahead, 0.1 m left; footprint 0.6 m, grown 0.8 m: 0.19 m inside it.
        let o = Disc { centre: [0.6, 0.1], radius: 0.6 };
        let alpha = 0.1f64.atan2(0.6);
        let d = 0.6f64.hypot(0.1);
        let r = detour_reference([0.0, 0.0], GOAL, [o], &cfg);
        // Heading: the tangent on the right, as without escape.
        assert_eq!(r.heading, detour_direction([0.0, 0.0], GOAL, [o], &CFG));
        let want = alpha - std::f64::consts::FRAC_PI_2 - (0.8 - d) / 0.2 * std::f64::consts::FRAC_PI_2;
        assert!((angle(r.velocity) - want).abs() < 1e-12, "{} vs {want}", angle(r.velocity));
        // 0.2 m or more inside: straight away from the centre.
        let deep = Disc { centre: [0.55, 0.0], radius: 0.6 };
        let v = detour_reference([0.0, 0.0], GOAL, [deep], &cfg).velocity;
        assert!((v[0] + 1.0).abs() < 1e-12 && v[1].abs() < 1e-12, "{v:?}");
        // Outside the grown disc the two references agree.
        let far = Disc { centre: [0.85, 0.0], radius: 0.6 };
        let r = detour_reference([0.0, 0.0], GOAL, [far], &cfg);
        assert_eq!(r.velocity, r.heading);
    }
}
