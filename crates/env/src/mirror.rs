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
//!   to the first `ramp_time` of each episode;
//! - of the steering entries (`crates/gait/src/steer.rs`) the turn changes sign (the sides' strides
//!   swap), stride and body height keep theirs;
//! - the privileged slices: contacts swap legs, the terrain scan's rows at y = ±0.2 m swap, and
//!   the obstacle's bearing changes sign (its sine).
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

/// The reflection of an action `act_dim` wide: the 18 joint residuals, then with steering its
/// three entries (turn, stride, body height). None for any other width.
pub fn action_mirror(act_dim: usize) -> Option<Vec<(usize, f32)>> {
    let mut m = joint_mirror().to_vec();
    match act_dim {
        18 => {}
        21 => m.extend([(18, -1.0), (19, 1.0), (20, 1.0)]),
        _ => return None,
    }
    Some(m)
}

/// The terrain scan's reflection: the 5 × 3 grid is x-major with y ∈ {−0.2, 0, 0.2} m.
fn scan_mirror() -> Vec<(usize, f32)> {
    (0..crate::privileged::SCAN).map(|k| (k - k % 3 + (2 - k % 3), 1.0)).collect()
}

/// The reflection of an observation with `layout`. None where a slice has none (a
/// `prev_action` neither 18 nor 21 wide).
pub fn obs_mirror(layout: &ObsLayout) -> Option<Vec<(usize, f32)>> {
    let mut out = Vec::with_capacity(layout.dim);
    for s in &layout.slices {
        let at = s.range.start;
        let signs: Vec<(usize, f32)> = match s.name {
            "position" | "lin_vel" | "lin_vel_est" => vec![(0, 1.0), (1, -1.0), (2, 1.0)],
            "orientation" => vec![(0, 1.0), (1, -1.0), (2, 1.0), (3, -1.0)],
            "ang_vel" => vec![(0, -1.0), (1, 1.0), (2, -1.0)],
            "joint_pos" | "joint_vel" | "joint_err" => joint_mirror().to_vec(),
            "prev_action" => action_mirror(s.range.len())?,
            "gait_phase" => vec![(0, -1.0), (1, -1.0)],
            // The mode is symmetric; the detour's side and the heading error change sign.
            "reflex" => vec![(0, 1.0), (1, 1.0), (2, 1.0), (3, 1.0), (4, -1.0), (5, -1.0)],
            "contacts" => (0..6).map(|k| ((k + 3) % 6, 1.0)).collect(),
            "terrain_scan" => scan_mirror(),
            // Kind, edge distance, sin and cos of the bearing.
            "obstacle" => vec![(0, 1.0), (1, 1.0), (2, -1.0), (3, 1.0)],
            _ => (0..s.range.len()).map(|i| (i, 1.0)).collect(),
        };
        if signs.len() != s.range.len() {
            return None;
        }
        out.extend(signs.into_iter().map(|(i, g)| (at + i, g)));
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::ObsConfig;

    #[test]
    fn every_slice_of_the_widest_layout_is_a_signed_involution() {
        let mut cfg = ObsConfig {
            paper_position: true,
            prev_action: true,
            command: true,
            privileged: true,
            ..Default::default()
        };
        cfg.velocity_estimate.enabled = true;
        cfg.joint_error_scale = Some(10.0);
        for act_dim in [18, 21] {
            let layout = ObsLayout::new(&cfg, true, true, act_dim);
            assert!(layout.get("lin_vel_est").is_some() && layout.get("obstacle").is_some());
            assert!(layout.get("joint_err").is_some());
            let m = obs_mirror(&layout).expect("every slice reflects");
            assert_eq!(m.len(), layout.dim);
            for (i, &(s, g)) in m.iter().enumerate() {
                assert_eq!(m[s], (i, g), "entry {i}");
            }
        }
        assert!(obs_mirror(&ObsLayout::new(&cfg, true, true, 12)).is_none(), "no 12-wide action mirror");
        let joints = joint_mirror();
        assert_eq!(joints[0], (9, -1.0), "LF coxa ↔ RF coxa, sign flipped");
        assert_eq!(joints[4], (13, 1.0), "LM femur ↔ RM femur");
    }

    #[test]
    fn privileged_slices_reflect_as_the_scan_grid_and_the_bearing_say() {
        let cfg = ObsConfig { privileged: true, ..Default::default() };
        let layout = ObsLayout::new(&cfg, false, false, 18);
        let m = obs_mirror(&layout).expect("reflects");
        let (scan, ob) =
            (layout.get("terrain_scan").expect("scan"), layout.get("obstacle").expect("obstacle"));
        let at = |k: usize| m[scan.range.start + k];
        // Row x = −0.1 m: y = −0.2 ↔ y = 0.2, the centre stays; row x = 0.5 m likewise.
        assert_eq!(
            [at(0).0, at(1).0, at(2).0],
            [scan.range.start + 2, scan.range.start + 1, scan.range.start]
        );
        assert_eq!(at(12).0, scan.range.start + 14);
        assert_eq!(m[ob.range.start + 2], (ob.range.start + 2, -1.0), "sin of the bearing flips");
        let c = layout.get("contacts").expect("contacts").range.start;
        assert_eq!(m[c], (c + 3, 1.0), "LF contact ↔ RF contact");
        let act = action_mirror(21).expect("steered");
        assert_eq!(act[18..], [(18, -1.0), (19, 1.0), (20, 1.0)], "turn flips, stride and height stay");
    }
}
