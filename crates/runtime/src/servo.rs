//! Eq. 13, action → servo targets: `target_j = clip(centre_j + clip(a_j, −1, 1)·s_j, lo_j, hi_j)`,
//! with `s_j` the coxa, femur or tibia scale from the policy's metadata.

use crate::robot::JOINTS;

/// The action mapping of one policy on one robot.
#[derive(Clone, Debug, PartialEq)]
pub struct ServoMap {
    /// Per-joint scale [rad per unit action].
    pub scale: [f64; JOINTS],
    /// Joint ranges `[lo, hi]` [rad].
    pub ranges: [[f64; 2]; JOINTS],
}

impl ServoMap {
    /// From the scales of the three joint kinds (coxa, femur, tibia) and the robot's ranges.
    pub fn new(kind_scale: [f64; 3], ranges: [[f64; 2]; JOINTS]) -> Self {
        Self { scale: std::array::from_fn(|j| kind_scale[j % 3]), ranges }
    }

    /// Writes the targets [rad] for `action` about `centre`; `Err(index)` for a non-finite action.
    pub fn targets(
        &self,
        centre: &[f64; JOINTS],
        action: &[f32],
        out: &mut [f64; JOINTS],
    ) -> Result<(), usize> {
        for j in 0..JOINTS {
            let x = f64::from(action[j]);
            if !x.is_finite() {
                return Err(j);
            }
            let [lo, hi] = self.ranges[j];
            out[j] = (centre[j] + x.clamp(-1.0, 1.0) * self.scale[j]).clamp(lo, hi);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_follow_eq_13_and_refuse_nan() {
        let m = ServoMap::new([0.25, 0.15, 0.15], [[-1.0, 1.0]; JOINTS]);
        let centre = [0.5; JOINTS];
        let mut a = [0.0f32; JOINTS];
        a[0] = 1.0; // 0.5 + 0.25
        a[1] = 7.0; // clipped to 1: 0.5 + 0.15
        a[3] = -1.0; // 0.5 − 0.25
        let mut out = [0.0; JOINTS];
        m.targets(&centre, &a, &mut out).expect("finite");
        assert_eq!(&out[..4], &[0.75, 0.65, 0.5, 0.25]);
        let wide = ServoMap::new([3.0, 0.15, 0.15], [[-1.0, 1.0]; JOINTS]);
        wide.targets(&centre, &a, &mut out).expect("finite");
        assert_eq!(out[0], 1.0); // joint range
        a[5] = f32::NAN;
        assert_eq!(m.targets(&centre, &a, &mut out), Err(5));
    }
}
