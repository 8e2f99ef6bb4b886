//! The nearest rule of `detour_reference` (`clear_felt = false`, every recipe trained so far)
//! keeps its bits: its rewrite beside `clear_felt` is checked against the rule as it stood
//! (the reference below, verbatim but for its name), on random scenes of one to three discs.

use hexapod_env::detour::{detour_reference, DetourConfig, DetourReference, Disc};
use hexapod_sim::attitude::wrap_angle;

/// The nearest rule before `clear_felt` existed.
fn reference(pos: [f64; 2], goal: [f64; 2], discs: &[Disc], cfg: &DetourConfig) -> DetourReference {
    let (gx, gy) = (goal[0] - pos[0], goal[1] - pos[1]);
    let goal_dist = gx.hypot(gy).max(1e-9);
    let goal_bearing = gy.atan2(gx);
    let blocking = discs
        .iter()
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

/// A uniform draw in [lo, hi) from a 64-bit LCG (Knuth's MMIX constants).
fn uniform(state: &mut u64, lo: f64, hi: f64) -> f64 {
    *state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
    lo + (hi - lo) * ((*state >> 11) as f64 / (1u64 << 53) as f64)
}

#[test]
fn the_nearest_rule_gives_the_bits_it_gave_before_clear_felt() {
    let mut s = 17u64;
    let mut deflected = 0;
    for escape_m in [0.0, 0.2] {
        let cfg = DetourConfig { escape_m, ..DetourConfig::default() };
        for _ in 0..20_000 {
            let pos = [uniform(&mut s, -0.5, 3.0), uniform(&mut s, -0.8, 0.8)];
            let goal = [6.0, uniform(&mut s, -0.3, 0.3)];
            let n = 1 + (uniform(&mut s, 0.0, 3.0) as usize);
            let discs: Vec<Disc> = (0..n)
                .map(|_| Disc {
                    centre: [pos[0] + uniform(&mut s, -0.9, 1.2), pos[1] + uniform(&mut s, -0.9, 0.9)],
                    radius: uniform(&mut s, 0.3, 0.7),
                })
                .collect();
            let want = reference(pos, goal, &discs, &cfg);
            assert_eq!(detour_reference(pos, goal, discs.iter().copied(), &cfg), want, "{pos:?} {discs:?}");
            deflected += want.deflected as usize;
        }
    }
    assert!(deflected > 10_000, "the scenes exercise the deflected branch: {deflected} of 40 000");
}
