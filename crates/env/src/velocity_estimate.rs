//! A body-velocity estimate the real JetHexa can compute: leg odometry from the joint encoders
//! and the gyro, low-pass filtered — the stand-in for the velocimeter that the robot lacks.
//!
//! A foot that stands does not move in the world: with `p_i(q)` its position in the torso frame
//! (forward kinematics of the encoder angles), `ω` the gyro's angular velocity and `v` the
//! torso's velocity, both in the torso frame, `0 = v + ω × p_i + ṗ_i`, so
//! `v = −(ω × p_i + ṗ_i)`. Averaged over the standing legs (the gait prior's schedule says
//! which) with `ṗ_i` the difference of two control steps' foot positions, and filtered with a
//! first-order low-pass of time constant `τ`: `v̂ ← v̂ + (1 − e^{−dt/τ})·(v_kin − v̂)`.
//! The estimate reads only what the observation holds (noisy, quantised encoders and a biased
//! gyro under `[env.randomize]`), so it degrades as the robot's would.

use serde::{Deserialize, Serialize};

use hexapod_sim::attitude::cross;
use hexapod_sim::kinematics::foot_position;
use hexapod_sim::robot::RobotSpec;

use crate::obs::Proprio;

/// Settings of the estimate (`[env.obs.velocity_estimate]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VelocityEstimateConfig {
    /// Append the slice `lin_vel_est` (3, torso frame, m/s, group "torso"). Default false.
    pub enabled: bool,
    /// Low-pass time constant τ [s]. Default 0.06: three control periods, enough to smooth
    /// the encoders' 0.24° steps differenced over 20 ms, short against a 0.33-s gait cycle.
    pub tau_s: f64,
}

impl Default for VelocityEstimateConfig {
    fn default() -> Self {
        Self { enabled: false, tau_s: 0.06 }
    }
}

/// Torso velocity from the standing feet, `v = −mean_i(ω × p_i + (p_i − p_i⁻)/dt)` [m/s,
/// torso frame], or `None` when no leg stands.
pub fn stance_velocity(
    feet: &[[f64; 3]; 6],
    prev_feet: &[[f64; 3]; 6],
    gyro: [f64; 3],
    stance: [bool; 6],
    dt: f64,
) -> Option<[f64; 3]> {
    let mut sum = [0.0; 3];
    let mut n = 0.0;
    for i in (0..6).filter(|&i| stance[i]) {
        let (p, q) = (feet[i], prev_feet[i]);
        let w_x_p = cross(gyro, p);
        for k in 0..3 {
            sum[k] -= w_x_p[k] + (p[k] - q[k]) / dt;
        }
        n += 1.0;
    }
    (n > 0.0).then(|| sum.map(|s| s / n))
}

/// The running estimate of one episode.
#[derive(Debug, Clone)]
pub struct LegOdometry {
    tau: f64,
    prev_feet: Option<[[f64; 3]; 6]>,
    v: [f64; 3],
}

impl LegOdometry {
    /// A fresh estimate (zero velocity: every episode starts at rest).
    pub fn new(cfg: &VelocityEstimateConfig) -> Self {
        Self { tau: cfg.tau_s, prev_feet: None, v: [0.0; 3] }
    }

    /// Foot positions in the torso frame for absolute joint angles `q` (leg-major).
    pub fn feet(spec: &RobotSpec, q: &[f64; 18]) -> [[f64; 3]; 6] {
        std::array::from_fn(|i| foot_position(spec, &spec.legs[i], [q[3 * i], q[3 * i + 1], q[3 * i + 2]]))
    }

    /// Advance by one control period `dt` [s] with this step's foot positions, gyro [rad/s] and
    /// stance schedule; returns the estimate [m/s, torso frame].
    pub fn update(&mut self, feet: [[f64; 3]; 6], gyro: [f64; 3], stance: [bool; 6], dt: f64) -> [f64; 3] {
        if let Some(prev) = self.prev_feet {
            if let Some(v_kin) = stance_velocity(&feet, &prev, gyro, stance, dt) {
                let k = 1.0 - (-dt / self.tau.max(1e-9)).exp();
                for (v, m) in self.v.iter_mut().zip(v_kin) {
                    *v += k * (m - *v);
                }
            }
        }
        self.prev_feet = Some(feet);
        self.v
    }

    /// The current estimate [m/s, torso frame].
    pub fn velocity(&self) -> [f64; 3] {
        self.v
    }
}

/// One step of the leg odometry on the observed (noisy) readings: absolute encoder angles are
/// `p.joint_pos + neutral`. The standing legs are read off the legs themselves, as the robot
/// would: with the tripod prior the tripod whose feet are lower in the torso frame (the
/// schedule's own stance set lags the feet's touchdown by 2–3 control steps of servo delay),
/// without it the three lowest feet.
pub fn odometry_step(
    odo: &mut LegOdometry,
    spec: &RobotSpec,
    p: &Proprio,
    neutral: &[f64; 18],
    tripod: bool,
    dt: f64,
) -> [f64; 3] {
    let q: [f64; 18] = std::array::from_fn(|j| p.joint_pos[j] + neutral[j]);
    let feet = LegOdometry::feet(spec, &q);
    odo.update(feet, p.ang_vel, lower_legs(spec, &feet, tripod), dt)
}

/// The standing legs by foot height: the lower tripod, or the three lowest feet.
fn lower_legs(spec: &RobotSpec, feet: &[[f64; 3]; 6], tripod: bool) -> [bool; 6] {
    let mut s = [false; 6];
    if tripod {
        let z = |k: usize| (0..6).filter(|&i| spec.legs[i].id.tripod() == k).map(|i| feet[i][2]).sum::<f64>();
        let low = usize::from(z(1) < z(0));
        (0..6).for_each(|i| s[i] = spec.legs[i].id.tripod() == low);
    } else {
        let mut order: [usize; 6] = std::array::from_fn(|i| i);
        order.sort_by(|&a, &b| feet[a][2].total_cmp(&feet[b][2]));
        order[..3].iter().for_each(|&i| s[i] = true);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Feet fixed in the world seen from a torso moving at `v` and turning at `ω` about z:
    /// p(t) = R(−ωt)·(f − v·t) (reference derivation: the torso frame's velocity of a world-fixed
    /// point is −v − ω × p).
    fn feet_at(t: f64, v: [f64; 3], wz: f64) -> [[f64; 3]; 6] {
        std::array::from_fn(|i| {
            let a = i as f64 * std::f64::consts::FRAC_PI_3;
            let f = [0.2 * a.cos() - v[0] * t, 0.2 * a.sin() - v[1] * t, -0.09 - v[2] * t];
            let (s, c) = (-wz * t).sin_cos();
            [c * f[0] - s * f[1], s * f[0] + c * f[1], f[2]]
        })
    }

    #[test]
    fn standing_feet_give_the_torso_velocity() {
        let (v, wz, dt) = ([0.4, -0.05, 0.01], 0.3, 1e-4);
        let (prev, now) = (feet_at(0.0, v, wz), feet_at(dt, v, wz));
        let est = stance_velocity(&now, &prev, [0.0, 0.0, wz], [true, false, true, false, true, false], dt)
            .expect("three legs stand");
        for k in 0..3 {
            assert!((est[k] - v[k]).abs() < 1e-3, "axis {k}: {est:?} vs {v:?}");
        }
        assert_eq!(stance_velocity(&now, &prev, [0.0; 3], [false; 6], dt), None);
    }

    #[test]
    fn the_filter_converges_to_a_steady_velocity() {
        let cfg = VelocityEstimateConfig { enabled: true, tau_s: 0.06 };
        let mut odo = LegOdometry::new(&cfg);
        let (v, dt) = ([0.35, 0.02, 0.0], 0.02);
        let mut last = [0.0; 3];
        for step in 0..50 {
            last = odo.update(feet_at(step as f64 * dt, v, 0.0), [0.0; 3], [true; 6], dt);
        }
        assert!((last[0] - 0.35).abs() < 1e-6 && (last[1] - 0.02).abs() < 1e-6, "{last:?}");
        assert_eq!(odo.velocity(), last);
    }
}
