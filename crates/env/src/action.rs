//! Action mapping, eq. 13: 18 values in [−1, 1] → joint position targets around the neutral
//! standing pose. target_j = clip(neutral_j + clip(a_j, −1, 1)·scale_kind(j), range_j).
//! With the gait prior the centre is the gait's target instead of the neutral pose.
//! Non-finite actions are rejected with an error naming the index (never silently fixed: a
//! NaN from a policy is a bug upstream).

use hexapod_sim::robot::RobotSpec;

use crate::config::ActionConfig;
use crate::EnvError;

/// Precomputed mapping for one robot.
#[derive(Debug, Clone)]
pub struct ActionMap {
    neutral: [f64; 18],
    scale: [f64; 18],
    lo: [f64; 18],
    hi: [f64; 18],
}

impl ActionMap {
    /// Mapping around `neutral` for `spec`'s joint ranges.
    pub fn new(spec: &RobotSpec, neutral: [f64; 18], cfg: &ActionConfig) -> Self {
        let kind_scale = [cfg.coxa_scale, cfg.femur_scale, cfg.tibia_scale];
        let mut m = Self { neutral, scale: [0.0; 18], lo: [0.0; 18], hi: [0.0; 18] };
        for j in 0..18 {
            m.scale[j] = kind_scale[j % 3];
            m.lo[j] = spec.ranges[j % 3].lo;
            m.hi[j] = spec.ranges[j % 3].hi;
        }
        m
    }

    /// The neutral pose [rad].
    pub fn neutral(&self) -> &[f64; 18] {
        &self.neutral
    }

    /// Joint targets [rad] for action `a` around the neutral pose.
    pub fn targets(&self, a: &[f32]) -> Result<[f64; 18], EnvError> {
        self.targets_about(&self.neutral, a)
    }

    /// Joint targets [rad] for action `a` around `centre` [rad].
    pub fn targets_about(&self, centre: &[f64; 18], a: &[f32]) -> Result<[f64; 18], EnvError> {
        if a.len() != 18 {
            return Err(EnvError::ActionSize { got: a.len(), expected: 18 });
        }
        let mut q = [0.0; 18];
        for j in 0..18 {
            let x = f64::from(a[j]);
            if !x.is_finite() {
                return Err(EnvError::NonFiniteAction { index: j, value: a[j] });
            }
            q[j] = (centre[j] + x.clamp(-1.0, 1.0) * self.scale[j]).clamp(self.lo[j], self.hi[j]);
        }
        Ok(q)
    }

    /// The action that commands `q` (inverse mapping, unclipped), for scripted controllers.
    pub fn action_for(&self, q: &[f64; 18]) -> [f32; 18] {
        self.action_about(&self.neutral, q)
    }

    /// The action that commands `q` around `centre` (inverse of [`Self::targets_about`]).
    pub fn action_about(&self, centre: &[f64; 18], q: &[f64; 18]) -> [f32; 18] {
        let mut a = [0.0f32; 18];
        for j in 0..18 {
            a[j] = ((q[j] - centre[j]) / self.scale[j]) as f32;
        }
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hexapod_sim::kinematics::neutral_pose;

    fn map() -> ActionMap {
        let spec = RobotSpec::jethexa();
        ActionMap::new(&spec, neutral_pose(&spec).expect("neutral"), &ActionConfig::default())
    }

    #[test]
    fn zero_action_is_neutral_and_out_of_range_is_clipped() {
        let m = map();
        assert_eq!(&m.targets(&[0.0; 18]).expect("ok"), m.neutral());
        let big = m.targets(&[5.0; 18]).expect("ok");
        let one = m.targets(&[1.0; 18]).expect("ok");
        assert_eq!(big, one);
    }

    #[test]
    fn non_finite_action_is_an_error_naming_the_index() {
        let mut a = [0.0f32; 18];
        a[7] = f32::NAN;
        let e = map().targets(&a).expect_err("NaN rejected");
        assert!(matches!(e, EnvError::NonFiniteAction { index: 7, .. }), "{e}");
    }

    #[test]
    fn inverse_mapping_round_trips() {
        let m = map();
        let a = [0.3f32; 18];
        let back = m.action_for(&m.targets(&a).expect("ok"));
        for v in back {
            assert!((v - 0.3).abs() < 1e-6);
        }
    }
}
