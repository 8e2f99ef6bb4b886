//! The servos' tracking error `joint_err`: opt-in (a policy without it keeps its layout), the
//! targets sent minus the encoders, and a load signal — a position servo deflects under the
//! weight it carries. While walking the swing legs' error is larger (they lag a fast target:
//! mean |femur error| 0.078 rad in the air against 0.046 rad on the ground over 200 steps of
//! the blind env's tripod), so the load shows where nothing moves: standing still.

use hexapod_env::{EnvConfig, HexapodEnv};

mod common;

/// The blind recipe's env on bare perlin ground with the error slice at `scale`.
fn env_config(scale: Option<f64>) -> EnvConfig {
    let mut cfg = common::blind_walk_config();
    cfg.obs.joint_error_scale = scale;
    cfg
}

#[test]
fn the_slice_is_opt_in_and_unrecorded_when_off() {
    let cfg = env_config(None);
    let env = HexapodEnv::new(cfg.clone()).expect("env");
    assert!(env.layout().get("joint_err").is_none());
    let json = serde_json::to_value(&cfg.obs).expect("json");
    assert!(json.get("joint_error_scale").is_none(), "old policy files' [env.obs] still match");
    let on = HexapodEnv::new(env_config(Some(10.0))).expect("env");
    assert_eq!(on.layout().dim, env.layout().dim + 18);
    assert_eq!(on.layout().get("joint_err").map(|s| s.group), Some("legs"));
}

/// The femur errors [rad] of a robot standing on zero actions in the neutral pose (no gait), and
/// the largest gap between the error and minus the observed joint offset (the targets are the
/// neutral pose, so the two must agree).
fn standing_femur_errors(seed: u64, steps: usize) -> ([f64; 6], f64) {
    let scale = 10.0;
    let mut cfg = env_config(Some(scale));
    cfg.gait_prior = Default::default();
    let mut env = HexapodEnv::new(cfg).expect("env");
    let l = env.layout();
    let (err, pos) =
        (l.get("joint_err").expect("slice").range.start, l.get("joint_pos").expect("pos").range.start);
    let action = vec![0.0; env.act_dim()];
    let mut obs = env.reset(seed).expect("reset");
    let mut gap: f64 = 0.0;
    for _ in 0..steps {
        obs = env.step(&action).expect("step").obs;
        for j in 0..18 {
            gap = gap.max((f64::from(obs[err + j]) / scale + f64::from(obs[pos + j])).abs());
        }
    }
    (std::array::from_fn(|leg| f64::from(obs[err + 3 * leg + 1]) / scale), gap)
}

#[test]
fn standing_femurs_deflect_under_the_bodys_weight() {
    let (femurs, gap) = standing_femur_errors(3, 50);
    assert!(gap < 1e-5, "error = target − reading, the target the neutral pose: gap {gap:e}");
    // The weight pushes every foot up against its femur: one sign, a deflection well above the
    // encoders' 0.24° (4e-3 rad) resolution on the real servo.
    let sign = femurs[0].signum();
    assert!(femurs.iter().all(|e| e.signum() == sign && e.abs() > 4e-3), "{femurs:?}");
    assert_eq!(standing_femur_errors(3, 20), standing_femur_errors(3, 20), "deterministic");
}
