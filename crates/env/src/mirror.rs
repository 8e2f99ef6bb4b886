//! The robot's left–right reflection (about the torso's x–z plane) of observations and actions,
//! for mirror augmentation of the learner's data (`hexapod_rl::mirror`).
//!
//! The JetHexa and its MJCF model are symmetric, and every terrain generator draws a layout and
//! its mirror image with equal probability, so a reflected transition is as likely as the one
//! measured. Under y → −y:
//! - legs swap sides (LF ↔ RF, LM ↔ RM, LR ↔ RR); a coxa angle changes sign (it yaws the leg
//!   about the vertical), femur and tibia keep theirs ("positive lifts the foot" on both sides);
//! - the torso quaternion (w, x, y, z) becomes (w, −x, y, −z): roll and yaw flip, pitch stays;
//! - a velocity (x, y, z) becomes (x, −y, z), an angular velocity (−x, y, −z);
//! - with the gait prior the tripods trade places, which is the same gait half a period later,
//!   so the phase (sin 2πφ, cos 2πφ) changes sign. During the gait's start-up ramp that twin
//!   state is not one the env visits (the ramp is not observed either); the error is confined
//!   to the first `ramp_time` of each episode.
//!
//! Each entry is (index read, sign): `out[i] = sign · x[index]`.

use crate::obs::ObsLayout;

/// Joint index of the same joint on the other side, and the sign of the reflected angle.
pub fn joint_mirror() -> [(usize, f32); 18] {
    let mut m = [(0, 1.0); 18];
    for (j, e) in m.iter_mut().enumerate() {
        let (leg, kind) = (j / 3, j % 3);
        // LegId::ALL is LF, LM, LR, RF, RM, RR: the twin of leg k is k ± 3.
        let twin = (leg + 3) % 6;
        *e = (3 * twin + kind, if kind == 0 { -1.0 } else { 1.0 });
    }
    m
}

/// The reflection of an observation with `layout`.
pub fn obs_mirror(layout: &ObsLayout) -> Vec<(usize, f32)> {
    let mut out = Vec::with_capacity(layout.dim);
    for s in &layout.slices {
        let at = s.range.start;
        let signs: Vec<(usize, f32)> = match s.name {
            "position" | "lin_vel" | "lin_vel_est" => vec![(0, 1.0), (1, -1.0), (2, 1.0)],
            "orientation" => vec![(0, 1.0), (1, -1.0), (2, 1.0), (3, -1.0)],
            "ang_vel" => vec![(0, -1.0), (1, 1.0), (2, -1.0)],
            "joint_pos" | "joint_vel" | "prev_action" => joint_mirror().to_vec(),
            "gait_phase" => vec![(0, -1.0), (1, -1.0)],
            // The mode is symmetric; the detour's side and the heading error change sign.
            "reflex" => vec![(0, 1.0), (1, 1.0), (2, 1.0), (3, 1.0), (4, -1.0), (5, -1.0)],
            _ => (0..s.range.len()).map(|i| (i, 1.0)).collect(),
        };
        debug_assert_eq!(signs.len(), s.range.len(), "slice {}", s.name);
        out.extend(signs.into_iter().map(|(i, g)| (at + i, g)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::ObsConfig;

    #[test]
    fn every_slice_of_the_widest_layout_is_a_signed_involution() {
        let mut cfg =
            ObsConfig { paper_position: true, prev_action: true, command: true, ..Default::default() };
        cfg.velocity_estimate.enabled = true;
        let layout = ObsLayout::new(&cfg, true, true, 18);
        assert!(layout.get("lin_vel_est").is_some());
        let m = obs_mirror(&layout);
        assert_eq!(m.len(), layout.dim);
        for (i, &(s, g)) in m.iter().enumerate() {
            assert_eq!(m[s], (i, g), "entry {i}");
        }
        let joints = joint_mirror();
        assert_eq!(joints[0], (9, -1.0), "LF coxa ↔ RF coxa, sign flipped");
        assert_eq!(joints[4], (13, 1.0), "LM femur ↔ RM femur");
    }
}
