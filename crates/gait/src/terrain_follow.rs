//! Terrain following from remembered footholds — not in the paper.
//!
//! Why: the walk's vertical std is the spread of the torso's height above the ground point under
//! it. A body carried by its stance tripod holds its height above the plane of that tripod's
//! feet, and that plane misses the ground under the torso by a few mm of relief: 3.6 mm of the
//! staged walk policy's 3.85 mm (docs/experiments/walk.md, EXP-walk-06). No foot ever stands under the torso,
//! but the feet on each side stood, a moment ago, beside the point the torso is over now. Their
//! footholds, interpolated along the walking direction and averaged across the two sides, estimate
//! the ground there. The prior then raises or lowers the body by the gap between that estimate
//! and the stance plane, so that it rides on the estimated ground instead of the plane.
//!
//! Blind: the footholds are where the feet stood, which a robot knows from its joint encoders and
//! leg odometry. The simulation reads them from the feet's world positions, i.e. it assumes the
//! odometry does not drift over the second or so the memory spans.

use std::collections::VecDeque;

use crate::robot::RobotSpec;

/// Footholds kept per side: three gait cycles of the two corner legs of that side.
const MEMORY: usize = 6;

/// Per-episode memory of footholds and the lift it asks for.
#[derive(Debug, Clone)]
pub struct FootholdMemory {
    /// Finished footholds (world x, y, z of the foot's sole) of the left and right legs.
    sides: [VecDeque<[f64; 3]>; 2],
    /// Each leg's current stance foothold, if it stands.
    current: [Option<[f64; 3]>; 6],
    /// Each leg's last finished foothold.
    last: [Option<[f64; 3]>; 6],
    /// Which legs are on the left.
    left: [bool; 6],
    /// Which legs' footholds estimate the ground: the corner legs, which stand closer to the
    /// torso's line than the middle ones (0.135 m against 0.195 m for the JetHexa). On the
    /// shipped walk's test paths the estimate misses the ground under the torso by 2.47 mm with
    /// them, by 2.69 mm with all six (scripts/height-floor.py's rows, EXP-walk-06).
    remembered: [bool; 6],
    max_lift: f64,
}

impl FootholdMemory {
    /// An empty memory for `spec`'s legs: the corner legs (those not at the body's mid-length)
    /// remember their footholds; the lift is clamped to ± `max_lift` [m].
    pub fn for_robot(spec: &RobotSpec, max_lift: f64) -> Self {
        let left = std::array::from_fn(|i| spec.legs[i].hip[1] > 0.0);
        let corner = std::array::from_fn(|i| spec.legs[i].hip[0].abs() > 0.01);
        Self::new(left, corner, max_lift)
    }

    /// An empty memory for legs on the `left` (else right) whose `remembered` legs' footholds
    /// estimate the ground, with the lift clamped to ± `max_lift` [m].
    pub fn new(left: [bool; 6], remembered: [bool; 6], max_lift: f64) -> Self {
        // Room for one foothold past the memory (pushed before the oldest is dropped), so that
        // recording never allocates after construction.
        let sides = [VecDeque::with_capacity(MEMORY + 1), VecDeque::with_capacity(MEMORY + 1)];
        Self { sides, current: [None; 6], last: [None; 6], left, remembered, max_lift }
    }

    /// Forget every foothold (a new episode), keeping the memory's room.
    pub fn clear(&mut self) {
        self.sides.iter_mut().for_each(VecDeque::clear);
        self.current = [None; 6];
        self.last = [None; 6];
    }

    /// Record the feet and return the body lift [m] for the next targets.
    ///
    /// `stance[i]`: leg i stands now (by the gait's phase); `support[i]`: it stood at the start
    /// of the control period just simulated, so it has carried the body through it (a foot that
    /// has just touched down bears weight only a moment later); `soles`: world sole positions; `torso`: world torso position; `yaw`: heading [rad].
    pub fn update(
        &mut self,
        stance: [bool; 6],
        support: [bool; 6],
        soles: [[f64; 3]; 6],
        torso: [f64; 3],
        yaw: f64,
    ) -> f64 {
        for i in 0..6 {
            match (stance[i], self.current[i]) {
                (true, _) => self.current[i] = Some(soles[i]),
                (false, Some(p)) => {
                    if self.remembered[i] {
                        let side = &mut self.sides[usize::from(!self.left[i])];
                        side.push_back(p);
                        if side.len() > MEMORY {
                            side.pop_front();
                        }
                    }
                    self.current[i] = None;
                    self.last[i] = Some(p);
                }
                (false, None) => {}
            }
        }
        let mut carrying = Points::default();
        (0..6)
            .filter(|&i| support[i])
            .filter_map(|i| self.current[i].or(self.last[i]))
            .for_each(|p| carrying.push(p));
        let (Some(plane), Some(ground)) =
            (plane_at(carrying.as_slice(), torso), self.ground_estimate(torso, yaw))
        else {
            return 0.0;
        };
        (ground - plane).clamp(-self.max_lift, self.max_lift)
    }

    /// The ground height under `torso` from both sides' footholds (finished and current),
    /// weighted by the inverse of each side's lateral distance.
    fn ground_estimate(&self, torso: [f64; 3], yaw: f64) -> Option<f64> {
        let (s, c) = yaw.sin_cos();
        let (mut sum, mut wsum) = (0.0, 0.0);
        for (side, mem) in self.sides.iter().enumerate() {
            let on_side = (0..6).filter(|&i| self.remembered[i] && usize::from(!self.left[i]) == side);
            // Footholds in the torso's frame: along the heading, and across it.
            let mut local = Points::default();
            for p in mem.iter().copied().chain(on_side.filter_map(|i| self.current[i])) {
                let (dx, dy) = (p[0] - torso[0], p[1] - torso[1]);
                local.push([c * dx + s * dy, -s * dx + c * dy, p[2]]);
            }
            if let Some((z, lateral)) = interpolate_along(local.as_slice()) {
                let w = 1.0 / lateral.abs().max(0.05);
                sum += w * z;
                wsum += w;
            }
        }
        (wsum > 0.0).then(|| sum / wsum)
    }
}

/// Up to a side's memory plus every leg's current foothold, on the stack: a control step of
/// the robot's loop allocates nothing.
#[derive(Default)]
struct Points {
    pts: [[f64; 3]; MEMORY + 6],
    n: usize,
}

impl Points {
    fn push(&mut self, p: [f64; 3]) {
        if let Some(slot) = self.pts.get_mut(self.n) {
            *slot = p;
            self.n += 1;
        }
    }

    fn as_slice(&self) -> &[[f64; 3]] {
        &self.pts[..self.n]
    }
}

/// Height at along = 0 of the line through the nearest foothold behind and the nearest ahead
/// (or the nearest one, when all lie on one side), with their mean lateral offset.
fn interpolate_along(local: &[[f64; 3]]) -> Option<(f64, f64)> {
    let behind = local.iter().filter(|p| p[0] < 0.0).max_by(|a, b| a[0].total_cmp(&b[0]));
    let ahead = local.iter().filter(|p| p[0] >= 0.0).min_by(|a, b| a[0].total_cmp(&b[0]));
    match (behind, ahead) {
        (Some(b), Some(a)) if a[0] - b[0] > 1e-6 => {
            let u = -b[0] / (a[0] - b[0]);
            Some((b[2] + u * (a[2] - b[2]), 0.5 * (a[1] + b[1])))
        }
        (Some(p), _) | (None, Some(p)) => Some((p[2], p[1])),
        (None, None) => None,
    }
}

/// The least-squares plane through `pts` (at least 3, not collinear) evaluated at `at`'s (x, y).
pub fn plane_at(pts: &[[f64; 3]], at: [f64; 3]) -> Option<f64> {
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let m = pts.iter().fold([0.0; 3], |a, p| [a[0] + p[0] / n, a[1] + p[1] / n, a[2] + p[2] / n]);
    let (mut sxx, mut sxy, mut syy, mut sxz, mut syz) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for p in pts {
        let (dx, dy, dz) = (p[0] - m[0], p[1] - m[1], p[2] - m[2]);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
        sxz += dx * dz;
        syz += dy * dz;
    }
    let det = sxx * syy - sxy * sxy;
    if det.abs() < 1e-12 {
        return None;
    }
    let b = (sxz * syy - syz * sxy) / det;
    let c = (syz * sxx - sxz * sxy) / det;
    Some(m[2] + b * (at[0] - m[0]) + c * (at[1] - m[1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    const LEFT: [bool; 6] = [true, true, true, false, false, false];
    const CORNER: [bool; 6] = [true, false, true, true, false, true];

    fn soles(z: [f64; 6]) -> [[f64; 3]; 6] {
        let xy = [[0.18, 0.13], [0.0, 0.19], [-0.18, 0.13], [0.18, -0.13], [0.0, -0.19], [-0.18, -0.13]];
        std::array::from_fn(|i| [xy[i][0], xy[i][1], z[i]])
    }

    #[test]
    fn plane_through_three_points_is_exact() {
        let pts = [[0.0, 0.0, 1.0], [1.0, 0.0, 3.0], [0.0, 1.0, 0.0]];
        let z = plane_at(&pts, [0.5, 0.5, 0.0]).expect("a plane");
        assert!((z - 1.5).abs() < 1e-12, "{z}");
        assert!(plane_at(&pts[..2], [0.0; 3]).is_none());
    }

    #[test]
    fn flat_ground_asks_for_no_lift() {
        let mut m = FootholdMemory::new(LEFT, CORNER, 0.01);
        let tripod = [true, false, true, false, true, false];
        for k in 0..20 {
            let stance = if k % 10 < 5 { tripod } else { tripod.map(|s| !s) };
            let lift = m.update(stance, stance, soles([0.0; 6]), [0.0, 0.0, 0.09], 0.0);
            assert!(lift.abs() < 1e-12, "step {k}: {lift}");
        }
    }

    #[test]
    fn a_stance_plane_below_the_remembered_ground_lifts_the_body_within_its_clamp() {
        // Both sides stood 6 mm up just behind and ahead of the torso; the tripod that stands
        // now is on a plane through 0 under it.
        let remembered = |y: f64| VecDeque::from([[-0.05, y, 0.006], [0.05, y, 0.006]]);
        let sides = [remembered(0.15), remembered(-0.15)];
        let mut m = FootholdMemory { sides, ..FootholdMemory::new(LEFT, CORNER, 1.0) };
        let feet = soles([0.0; 6]);
        let tripod = [true, false, true, false, true, false];
        let lift = m.clone().update(tripod, tripod, feet, [0.0; 3], 0.0);
        assert!((lift - 0.006).abs() < 1e-12, "{lift}");
        m.max_lift = 0.004;
        assert_eq!(m.update(tripod, tripod, feet, [0.0; 3], 0.0), 0.004, "clamped");
    }

    #[test]
    fn interpolation_is_linear_between_the_bracketing_footholds() {
        let pts = [[-0.2, 0.1, 0.0], [-0.1, 0.1, 0.01], [0.3, 0.2, 0.05], [0.5, 0.2, 0.0]];
        let (z, lat) = interpolate_along(&pts).expect("bracketed");
        assert!((z - 0.01 - 0.04 * 0.25).abs() < 1e-12, "{z}");
        assert!((lat - 0.15).abs() < 1e-12);
        assert_eq!(interpolate_along(&pts[..2]).expect("one side").0, 0.01, "all behind: the nearest");
        assert!(interpolate_along(&[]).is_none());
    }
}
