//! Leg forward and inverse kinematics in the conventions of [`crate::robot`].
//!
//! In the coxa-rotated frame a leg is a planar two-link arm after the coxa offset:
//! r = L_c + L_f·cos q₂ + L_t·cos(q₂ + q₃), z = L_f·sin q₂ + L_t·sin(q₂ + q₃),
//! and the foot is at hip + R_z(ψ + q₁)·(r, 0, z) in the torso frame (ψ the rest yaw).
//! L_t is measured to the foot sphere's centre.

use crate::robot::{LegMount, RobotSpec};

/// Errors of inverse kinematics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IkError {
    /// The target lies outside the annulus the femur and tibia can reach.
    #[error("foot target out of reach: distance {distance:.4} m not in [{min:.4}, {max:.4}] m")]
    OutOfReach {
        /// Distance from the femur axis to the target [m].
        distance: f64,
        /// Smallest reachable distance [m].
        min: f64,
        /// Largest reachable distance [m].
        max: f64,
    },
}

/// Foot-centre position in the torso frame for joint angles `q = [coxa, femur, tibia]` [rad].
pub fn foot_position(spec: &RobotSpec, leg: &LegMount, q: [f64; 3]) -> [f64; 3] {
    let lc = spec.coxa.length;
    let lf = spec.femur.length;
    let lt = spec.tibia_to_foot_centre();
    let r = lc + lf * q[1].cos() + lt * (q[1] + q[2]).cos();
    let z = lf * q[1].sin() + lt * (q[1] + q[2]).sin();
    let a = leg.rest_yaw + q[0];
    [leg.hip[0] + r * a.cos(), leg.hip[1] + r * a.sin(), leg.hip[2] + z]
}

/// Joint angles that put the foot centre at `target` (torso frame), knee above the foot.
pub fn leg_ik(spec: &RobotSpec, leg: &LegMount, target: [f64; 3]) -> Result<[f64; 3], IkError> {
    let (s, c) = leg.rest_yaw.sin_cos();
    let dx = target[0] - leg.hip[0];
    let dy = target[1] - leg.hip[1];
    // Into the leg's rest frame.
    let lx = c * dx + s * dy;
    let ly = -s * dx + c * dy;
    let lz = target[2] - leg.hip[2];
    let q1 = ly.atan2(lx);
    let r = (lx * lx + ly * ly).sqrt() - spec.coxa.length;
    let lf = spec.femur.length;
    let lt = spec.tibia_to_foot_centre();
    let d2 = r * r + lz * lz;
    let (min, max) = ((lf - lt).abs(), lf + lt);
    let d = d2.sqrt();
    if d < min || d > max {
        return Err(IkError::OutOfReach { distance: d, min, max });
    }
    let cos_q3 = ((d2 - lf * lf - lt * lt) / (2.0 * lf * lt)).clamp(-1.0, 1.0);
    let q3 = -cos_q3.acos();
    let q2 = lz.atan2(r) - (lt * q3.sin()).atan2(lf + lt * q3.cos());
    Ok([q1, q2, q3])
}

/// Neutral foot-centre position of a leg in the torso frame: radially out at the stance
/// radius, the foot sphere resting on flat ground below a torso at the stance height.
pub fn neutral_foot(spec: &RobotSpec, leg: &LegMount) -> [f64; 3] {
    let (s, c) = leg.rest_yaw.sin_cos();
    let z = -(spec.stance_height - spec.foot_radius);
    [leg.hip[0] + spec.stance_radius * c, leg.hip[1] + spec.stance_radius * s, z]
}

/// Neutral joint angles of all 18 joints, leg-major in [`crate::robot::LegId::ALL`] order.
pub fn neutral_pose(spec: &RobotSpec) -> Result<[f64; 18], IkError> {
    let mut q = [0.0; 18];
    for (i, leg) in spec.legs.iter().enumerate() {
        let qi = leg_ik(spec, leg, neutral_foot(spec, leg))?;
        q[3 * i..3 * i + 3].copy_from_slice(&qi);
    }
    Ok(q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ik_inverts_fk_on_every_leg() {
        let spec = RobotSpec::jethexa();
        for leg in &spec.legs {
            let q = [0.2, 0.4, -1.6];
            let p = foot_position(&spec, leg, q);
            let q2 = leg_ik(&spec, leg, p).expect("reachable");
            for k in 0..3 {
                assert!((q[k] - q2[k]).abs() < 1e-9, "{:?} joint {k}: {q:?} vs {q2:?}", leg.id);
            }
        }
    }

    #[test]
    fn neutral_pose_is_inside_joint_ranges() {
        let spec = RobotSpec::jethexa();
        let q = neutral_pose(&spec).expect("neutral reachable");
        for (i, qi) in q.iter().enumerate() {
            let r = spec.ranges[i % 3];
            assert!(*qi > r.lo && *qi < r.hi, "joint {i} = {qi} outside {r:?}");
        }
    }

    #[test]
    fn out_of_reach_is_an_error() {
        let spec = RobotSpec::jethexa();
        let leg = &spec.legs[0];
        assert!(matches!(leg_ik(&spec, leg, [1.0, 1.0, 0.0]), Err(IkError::OutOfReach { .. })));
    }
}
