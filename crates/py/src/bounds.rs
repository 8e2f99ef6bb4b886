//! The observation's bounds, slice by slice, for Gymnasium's `Box` space: finite, and wide
//! enough that no state of a running episode falls outside them.
//!
//! Exact where the env guarantees a range (unit quaternion components, the clamped previous
//! action, the gait phase's sine and cosine, the commanded speed within its validated range, the
//! reflex's one-hot mode, side and wrapped heading error). Joint offsets: each joint's range
//! minus its neutral angle, widened by [`JOINT_MARGIN`] for MuJoCo's soft limits and by six
//! standard deviations of the configured sensor noise. Velocities have no hard limit; their
//! bounds are physical ceilings ten times and more above what random actions reach (falls
//! included: 0.7 m/s, 4.6 rad/s on the gyro, 9.3 rad/s on a joint over 18 episodes of the three
//! tasks), noise added the same way.

use hexapod_env::obs::Slice;
use hexapod_env::HexapodEnv;
use hexapod_sim::robot::RobotSpec;

/// Torso linear velocity ceiling [m/s].
pub const MAX_LIN_VEL: f64 = 10.0;
/// Torso angular velocity ceiling [rad/s].
pub const MAX_ANG_VEL: f64 = 50.0;
/// Joint velocity ceiling [rad/s].
pub const MAX_JOINT_VEL: f64 = 100.0;
/// How far past its range a joint may be pushed (soft joint limits) [rad].
pub const JOINT_MARGIN: f64 = 0.2;
/// The bound of a slice this table does not know (a layout added after it).
pub const UNKNOWN: f64 = 1e6;
/// Half-width of the world position bound with `paper_position` [m].
const MAX_POSITION: f64 = 100.0;

/// Per-entry `(low, high)` of `env`'s observation.
pub fn bounds(env: &HexapodEnv) -> (Vec<f32>, Vec<f32>) {
    let layout = env.layout();
    let (mut lo, mut hi) = (vec![0.0; layout.dim], vec![0.0; layout.dim]);
    for s in &layout.slices {
        for (k, (l, h)) in slice_bounds(env, s).into_iter().enumerate() {
            lo[s.range.start + k] = l as f32;
            hi[s.range.start + k] = h as f32;
        }
    }
    (lo, hi)
}

fn slice_bounds(env: &HexapodEnv, s: &Slice) -> Vec<(f64, f64)> {
    let cfg = env.config();
    let (o, noise) = (&cfg.obs, &cfg.obs.noise);
    let n = s.range.len();
    let sym = |b: f64| vec![(-b, b); n];
    match s.name {
        "orientation" | "prev_action" | "gait_phase" => sym(1.0),
        "position" => sym(MAX_POSITION),
        "lin_vel" => sym(MAX_LIN_VEL + 6.0 * noise.lin_vel),
        // Leg odometry of noisy encoders: the velocimeter's bound with the same margin.
        "lin_vel_est" => sym(MAX_LIN_VEL + 6.0 * noise.lin_vel),
        "ang_vel" => sym((MAX_ANG_VEL + 6.0 * noise.ang_vel) * o.ang_vel_scale),
        "joint_vel" => sym((MAX_JOINT_VEL + 6.0 * noise.joint_vel) * o.joint_vel_scale),
        "joint_pos" => {
            let spec = RobotSpec::jethexa();
            let margin = JOINT_MARGIN + 6.0 * noise.joint_pos;
            let neutral = env.action_map().neutral();
            (0..n)
                .map(|j| {
                    (spec.ranges[j % 3].lo - neutral[j] - margin, spec.ranges[j % 3].hi - neutral[j] + margin)
                })
                .collect()
        }
        // A target and a reading both lie in the joint's range (widened as for `joint_pos`).
        "joint_err" => {
            let spec = RobotSpec::jethexa();
            let margin = 2.0 * JOINT_MARGIN + 6.0 * noise.joint_pos;
            let scale = o.joint_error_scale.unwrap_or(1.0);
            (0..n)
                .map(|j| spec.ranges[j % 3].hi - spec.ranges[j % 3].lo + margin)
                .map(|b| (-b * scale, b * scale))
                .collect()
        }
        // v_target: EnvConfig::validate keeps it in [0, 2] m/s.
        "command" => vec![(0.0, 2.0); n],
        // Mode one-hot (4), side (±1 or 0), heading error wrapped to [−π, π] [rad].
        "reflex" => (0..n)
            .map(|k| match k {
                0..=3 => (0.0, 1.0),
                4 => (-1.0, 1.0),
                _ => (-std::f64::consts::PI, std::f64::consts::PI),
            })
            .collect(),
        _ => sym(UNKNOWN),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hexapod_env::config::ObsConfig;
    use hexapod_env::EnvConfig;

    #[test]
    fn every_slice_is_bounded_and_a_running_episode_stays_inside() {
        let obs = ObsConfig { prev_action: true, command: true, ..Default::default() };
        let mut env = HexapodEnv::new(EnvConfig { obs, ..EnvConfig::default() }).expect("env");
        let (lo, hi) = bounds(&env);
        assert!(lo.iter().chain(&hi).all(|v| v.is_finite()) && lo.iter().zip(&hi).all(|(l, h)| l < h));
        let at = |name: &str| env.layout().get(name).expect("slice").range.start;
        assert_eq!((lo[at("orientation")], hi[at("orientation")]), (-1.0, 1.0));
        assert_eq!((lo[at("command")], hi[at("command")]), (0.0, 2.0));
        assert_eq!(hi[at("joint_vel")], (MAX_JOINT_VEL * 0.1) as f32);
        let mut o = env.reset(3).expect("reset");
        for k in 0..200 {
            let a: Vec<f32> = (0..18).map(|j| ((k * 7 + j * 3) % 11) as f32 / 5.0 - 1.0).collect();
            let inside = o.iter().zip(lo.iter().zip(&hi)).all(|(v, (l, h))| l <= v && v <= h);
            assert!(inside, "step {k}: {o:?}");
            o = env.step(&a).expect("step").obs;
        }
    }
}
