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
    /// Whether the way round clears every felt obstacle (`clear_reference`): on a course the
    /// tangent round a hill can lead into a pit the body already feels beside it. Default
    /// false: the nearest felt blocking obstacle alone decides (EXP-blind-38's recipe, bit for
    /// bit); with a single felt obstacle the two agree.
    pub clear_felt: bool,
}

impl Default for DetourConfig {
    fn default() -> Self {
        Self { notice_m: 0.3, clearance_m: 0.2, escape_m: 0.0, clear_felt: false }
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
    let felt = discs.into_iter().filter_map(|o| Felt::of(o, pos, cfg));
    let to_goal = Ray::towards(pos, goal);
    if cfg.clear_felt {
        return clear_reference(&to_goal, &felt.collect::<Vec<_>>(), cfg);
    }
    // Every env step takes this path: no allocation.
    nearest_rule(&to_goal, felt, cfg)
}

/// The default rule: round the nearest felt obstacle that blocks the way to the goal, on the
/// side nearer the goal's bearing.
fn nearest_rule(to_goal: &Ray, felt: impl IntoIterator<Item = Felt>, cfg: &DetourConfig) -> DetourReference {
    let blocking = felt.into_iter().filter(|f| to_goal.blocked_by(f)).min_by(|a, b| a.d.total_cmp(&b.d));
    blocking.map_or_else(|| to_goal.reference(), |f| f.round(f.tangent(to_goal.bearing), cfg))
}

/// The reference with `clear_felt`: among the goal's bearing and both tangents of every felt
/// grown disc, the direction nearest the goal's bearing whose ray, as far as the goal, crosses
/// no other felt grown disc; where every one does, the nearest felt blocking obstacle decides
/// as without `clear_felt`.
fn clear_reference(to_goal: &Ray, felt: &[Felt], cfg: &DetourConfig) -> DetourReference {
    let clear = |ray: &Ray, own: Option<usize>| {
        felt.iter().enumerate().all(|(j, f)| Some(j) == own || !ray.blocked_by(f))
    };
    if clear(to_goal, None) {
        return to_goal.reference();
    }
    let off = |a: f64| wrap_angle(a - to_goal.bearing).abs();
    let best = felt
        .iter()
        .enumerate()
        .flat_map(|(i, f)| [(i, f.alpha + f.half(), 1.0), (i, f.alpha - f.half(), -1.0)])
        .filter(|&(i, dir, _)| clear(&to_goal.turned(dir), Some(i)))
        .min_by(|a, b| off(a.1).total_cmp(&off(b.1)));
    match best {
        Some((i, dir, side)) => felt[i].round((dir, side), cfg),
        None => nearest_rule(to_goal, felt.iter().copied(), cfg),
    }
}

/// A felt obstacle seen from the torso: distance `d` and bearing `alpha` of its centre, grown
/// radius `grown` \[m, rad\].
#[derive(Debug, Clone, Copy, PartialEq)]
struct Felt {
    centre: [f64; 2],
    d: f64,
    alpha: f64,
    grown: f64,
}

impl Felt {
    /// `o` as seen from `pos`, where the body can have felt it (torso within `r + notice_m`).
    fn of(o: Disc, pos: [f64; 2], cfg: &DetourConfig) -> Option<Self> {
        let (dx, dy) = (o.centre[0] - pos[0], o.centre[1] - pos[1]);
        let d = dx.hypot(dy);
        (d < o.radius + cfg.notice_m).then_some(Self {
            centre: o.centre,
            d,
            alpha: dy.atan2(dx),
            grown: o.radius + cfg.clearance_m,
        })
    }

    /// Half the angle the grown disc is seen under (inside it, π/2: along its edge).
    fn half(&self) -> f64 {
        if self.d > self.grown {
            (self.grown / self.d).asin()
        } else {
            std::f64::consts::FRAC_PI_2
        }
    }

    /// The tangent direction on the side nearer `bearing`, and that side (+1 left, −1 right).
    fn tangent(&self, bearing: f64) -> (f64, f64) {
        let off = |a: f64| wrap_angle(a - bearing).abs();
        let (left, right) = (self.alpha + self.half(), self.alpha - self.half());
        if off(left) <= off(right) {
            (left, 1.0)
        } else {
            (right, -1.0)
        }
    }

    /// The references along the tangent `(dir, side)`, the velocity's turned out of the disc
    /// with `escape_m`.
    fn round(&self, (dir, side): (f64, f64), cfg: &DetourConfig) -> DetourReference {
        let depth =
            if cfg.escape_m > 0.0 { ((self.grown - self.d) / cfg.escape_m).clamp(0.0, 1.0) } else { 0.0 };
        let away = dir + side * depth * std::f64::consts::FRAC_PI_2;
        DetourReference {
            velocity: [away.cos(), away.sin()],
            heading: [dir.cos(), dir.sin()],
            deflected: true,
        }
    }
}

/// A ray from the torso at `bearing`, as long as the way to the goal: `g` is that way's
/// vector (x, y) \[m\], `len` its length. The arithmetic on `g` is the one the goal's line
/// was always tested with, so the default rule keeps its bits.
#[derive(Debug, Clone, Copy)]
struct Ray {
    pos: [f64; 2],
    g: [f64; 2],
    len: f64,
    bearing: f64,
}

impl Ray {
    fn towards(pos: [f64; 2], goal: [f64; 2]) -> Self {
        let (gx, gy) = (goal[0] - pos[0], goal[1] - pos[1]);
        Self { pos, g: [gx, gy], len: gx.hypot(gy).max(1e-9), bearing: gy.atan2(gx) }
    }

    /// The ray of the same length at `bearing`.
    fn turned(&self, bearing: f64) -> Self {
        Self { g: [self.len * bearing.cos(), self.len * bearing.sin()], bearing, ..*self }
    }

    /// Whether the ray passes within the grown disc of `f` ahead of the torso.
    fn blocked_by(&self, f: &Felt) -> bool {
        let (dx, dy) = (f.centre[0] - self.pos[0], f.centre[1] - self.pos[1]);
        let [gx, gy] = self.g;
        let along = (dx * gx + dy * gy) / self.len;
        let across = (dx * gy - dy * gx).abs() / self.len;
        along > 0.0 && along < self.len + f.grown && across < f.grown
    }

    fn reference(&self) -> DetourReference {
        let dir = [self.g[0] / self.len, self.g[1] / self.len];
        DetourReference { velocity: dir, heading: dir, deflected: false }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CFG: DetourConfig =
        DetourConfig { notice_m: 0.3, clearance_m: 0.2, escape_m: 0.0, clear_felt: false };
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

    const CLEAR: DetourConfig = DetourConfig { clear_felt: true, ..CFG };

    #[test]
    fn with_one_felt_obstacle_clearing_all_changes_nothing() {
        for escape_m in [0.0, 0.2] {
            let (near, clear) = (DetourConfig { escape_m, ..CFG }, DetourConfig { escape_m, ..CLEAR });
            for i in 0..21 {
                for j in 0..21 {
                    let o = Disc { centre: [-0.2 + 0.07 * i as f64, -0.7 + 0.07 * j as f64], radius: 0.5 };
                    let pos = [0.0, 0.0];
                    assert_eq!(
                        detour_reference(pos, GOAL, [o], &near),
                        detour_reference(pos, GOAL, [o], &clear),
                        "{o:?}"
                    );
                }
            }
        }
    }

    /// Whether the ray from the origin along `dir` passes within `grown` of `c` ahead.
    fn crosses(dir: [f64; 2], c: [f64; 2], grown: f64) -> bool {
        let along = c[0] * dir[0] + c[1] * dir[1];
        along > 0.0 && (c[0] * dir[1] - c[1] * dir[0]).abs() < grown
    }

    #[test]
    fn the_way_round_two_felt_obstacles_crosses_neither() {
        // Hill 0.86 m ahead, 0.1 m left (its nearer tangent at −1.089 rad), and a pit (0.25 m,
        // grown 0.45 m) 0.5 m along that tangent, felt (0.5 < 0.55) and just blocking the goal's
        // line (0.443 m across): the nearest rule takes the pit's tangent nearer the goal, 0.031
        // rad, which runs into the hill.
        let hill = Disc { centre: [0.85, 0.1], radius: 0.6 };
        let t = -1.089f64;
        let pit = Disc { centre: [0.5 * t.cos(), 0.5 * t.sin()], radius: 0.25 };
        let nearest = detour_reference([0.0, 0.0], GOAL, [hill, pit], &CFG);
        assert!((angle(nearest.heading) - 0.031).abs() < 1e-3, "{nearest:?}");
        assert!(crosses(nearest.heading, hill.centre, 0.8), "the nearest rule leads into the hill");
        let clear = detour_reference([0.0, 0.0], GOAL, [hill, pit], &CLEAR);
        assert!(clear.deflected);
        assert!(!crosses(clear.heading, pit.centre, 0.45) && !crosses(clear.heading, hill.centre, 0.8));
        // The hill's far tangent (α + asin(0.8/0.856) ≈ 1.323 rad) is the clear way nearest the goal.
        let want = 0.1f64.atan2(0.85) + (0.8 / 0.85f64.hypot(0.1)).asin();
        assert!((angle(clear.heading) - want).abs() < 1e-12, "{clear:?}");
    }

    #[test]
    fn the_tangent_round_a_hill_does_not_lead_into_a_felt_pit_beside_it() {
        // Hill 0.9 m ahead-left (grown 0.85 m): its nearer tangent runs right; a small pit
        // (0.1 m, grown 0.3 m) 0.39 m along that tangent is felt (0.39 < 0.4) but clear of the
        // goal's line (0.304 m across): the nearest rule walks the tangent into it.
        let hill = Disc { centre: [0.85, 0.3], radius: 0.65 };
        let (alpha, half) = (0.3f64.atan2(0.85), (0.85 / 0.85f64.hypot(0.3)).asin());
        let pit = Disc { centre: [0.39 * (alpha - half).cos(), 0.39 * (alpha - half).sin()], radius: 0.1 };
        let nearest = detour_reference([0.0, 0.0], GOAL, [hill, pit], &CFG);
        assert!((angle(nearest.heading) - (alpha - half)).abs() < 1e-12, "{nearest:?}");
        assert!(crosses(nearest.heading, pit.centre, 0.3));
        let clear = detour_reference([0.0, 0.0], GOAL, [hill, pit], &CLEAR);
        assert!((angle(clear.heading) - (alpha + half)).abs() < 1e-12, "the far side: {clear:?}");
    }

    #[test]
    fn boxed_in_clearing_all_falls_back_to_the_nearest_rule() {
        // Four felt discs round the torso, each tangent pointing into a neighbour.
        let ring =
            [[0.5, 0.0], [0.0, 0.5], [-0.5, 0.0], [0.0, -0.5]].map(|c| Disc { centre: c, radius: 0.45 });
        let clear = detour_reference([0.0, 0.0], GOAL, ring, &CLEAR);
        assert_eq!(clear, detour_reference([0.0, 0.0], GOAL, ring, &CFG));
        assert!(clear.deflected);
    }
}
