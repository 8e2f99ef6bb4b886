//! The `drift` and `cruise` charges in every velocity mode: on before the body can have felt a
//! blocking obstacle, off once it can (the detour reference's `deflected` flag).

use hexapod_env::config::{ActionConfig, VelocityMode};
use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::{EnvConfig, HexapodEnv, TaskKind};

/// Walks the tripod prior with a zero residual straight at the pit and returns, per step,
/// (torso within `notice_m` of the pit's footprint, the step's reward terms).
fn walk_at_the_pit(velocity: VelocityMode) -> Vec<(bool, hexapod_env::reward::RewardTerms)> {
    let mut cfg = EnvConfig {
        task: TaskKind::AvoidPit,
        velocity,
        gait_prior: GaitPriorConfig { enabled: true, ..Default::default() },
        action: ActionConfig { coxa_scale: 0.25, femur_scale: 0.15, tibia_scale: 0.15 },
        ..Default::default()
    };
    cfg.reward.drift = 50.0;
    cfg.reward.cruise = 0.5;
    let notice = cfg.detour.notice_m;
    let mut env = HexapodEnv::new(cfg).expect("env");
    env.reset(3).expect("reset");
    let pit = env.terrain().obstacles[0].clone();
    let (c, r) = (pit.centre_m(), pit.footprint_radius_m());
    let mut out = Vec::new();
    for _ in 0..env.max_steps() {
        let s = env.step(&[0.0; 18]).expect("step");
        let d = (s.info.pos[0] - c[0]).hypot(s.info.pos[1] - c[1]);
        out.push((d < r + notice, s.info.terms));
        if s.info.in_pit || s.terminated {
            break;
        }
    }
    out
}

#[test]
fn forward_mode_charges_the_lateral_velocity_until_the_pit_is_felt() {
    let steps = walk_at_the_pit(VelocityMode::Forward);
    let (felt, unfelt): (Vec<_>, Vec<_>) = steps.iter().partition(|(f, _)| *f);
    assert!(felt.len() >= 3 && unfelt.len() >= 50, "{} felt, {} before", felt.len(), unfelt.len());
    for (_, t) in &unfelt {
        // Eq. 14's lateral term and the drift read the same velocity across the start heading.
        assert_eq!(t.drift_raw, t.lateral_velocity_raw);
        assert!((t.drift + 50.0 * t.drift_raw).abs() < 1e-12);
        assert_eq!(t.cruise_raw, t.stall_raw);
    }
    assert!(unfelt.iter().any(|(_, t)| t.drift_raw > 1e-8), "the gait sways: some lateral velocity");
    for (_, t) in &felt {
        assert_eq!((t.drift_raw, t.cruise_raw), (0.0, 0.0), "felt and blocking: free to turn");
    }
}

#[test]
fn horizontal_mode_never_charges_drift_or_cruise() {
    for (_, t) in walk_at_the_pit(VelocityMode::Horizontal) {
        assert_eq!((t.drift_raw, t.drift, t.cruise_raw, t.cruise), (0.0, 0.0, 0.0, 0.0));
    }
}
