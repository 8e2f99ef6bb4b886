//! The gait prior (not in the paper): a zero residual walks the tripod gait, the phase is observed,
//! and a scripted controller's targets map to the same joint commands with or without it.

use hexapod_env::config::ActionConfig;
use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::{EnvConfig, HexapodEnv};
use hexapod_sim::gait::{TripodGait, TripodParams};
use hexapod_sim::robot::RobotSpec;

fn prior_cfg() -> EnvConfig {
    EnvConfig {
        gait_prior: GaitPriorConfig { enabled: true, ..Default::default() },
        action: ActionConfig { coxa_scale: 0.3, femur_scale: 0.3, tibia_scale: 0.3 },
        ..Default::default()
    }
}

#[test]
fn zero_residual_walks_forward_and_the_phase_is_observed() {
    let mut env = HexapodEnv::new(prior_cfg()).expect("env");
    assert_eq!(env.obs_dim(), 48);
    let phase = env.layout().get("gait_phase").expect("phase slice").range.clone();
    let obs = env.reset(5).expect("reset");
    let r = (obs[phase.start] as f64).hypot(obs[phase.start + 1] as f64);
    assert!((r - 1.0).abs() < 1e-5, "phase on the unit circle, |φ| = {r}");
    let (mut x_end, steps) = (0.0, 150);
    for _ in 0..steps {
        let s = env.step(&[0.0; 18]).expect("step");
        assert!(!s.terminated, "the tripod prior fell at t = {}", s.info.t);
        x_end = s.info.pos[0];
    }
    let speed = x_end / (steps as f64 * env.dt());
    assert!(speed > 0.3, "zero residual should walk the fast tripod gait, got {speed:.3} m/s");
}

#[test]
fn without_residual_the_robot_stands_still_without_the_prior() {
    let mut env = HexapodEnv::new(EnvConfig::default()).expect("env");
    env.reset(5).expect("reset");
    let mut x = 0.0;
    for _ in 0..150 {
        x = env.step(&[0.0; 18]).expect("step").info.pos[0];
    }
    assert!(x.abs() < 0.05, "neutral pose drifted {x:.3} m");
}

#[test]
fn scripted_targets_invert_through_the_moving_centre() {
    let gait = TripodGait::new(RobotSpec::jethexa(), TripodParams::fast());
    let mut env = HexapodEnv::new(prior_cfg()).expect("env");
    env.reset(2).expect("reset");
    for k in 0..20 {
        let q = gait.targets((k + 1) as f64 * env.dt()).expect("reachable");
        let a = env.action_for_targets(&q).expect("in episode");
        assert!(a.iter().all(|v| v.abs() < 1e-5), "step {k}: the prior already commands the gait: {a:?}");
        env.step(&a).expect("step");
    }
}

#[test]
fn mirrored_gait_is_the_gait_half_a_period_later() {
    use hexapod_env::mirror::joint_mirror;
    let p = TripodParams::fast();
    let gait = TripodGait::new(RobotSpec::jethexa(), p.clone());
    let m = joint_mirror();
    for k in 0..20 {
        let t = p.ramp_time + 0.037 * k as f64;
        let (now, later) = (gait.targets(t).expect("ok"), gait.targets(t + 0.5 * p.period).expect("ok"));
        for (j, &(src, sign)) in m.iter().enumerate() {
            let reflected = f64::from(sign) * now[src];
            assert!((reflected - later[j]).abs() < 1e-9, "t {t}: joint {j} {reflected} vs {}", later[j]);
        }
    }
}

#[test]
fn random_start_phase_starts_either_tripod_and_is_off_by_default() {
    let start_cos = |cfg: EnvConfig, seed: u64| -> f32 {
        let mut env = HexapodEnv::new(cfg).expect("env");
        let phase = env.layout().get("gait_phase").expect("phase slice").range.clone();
        env.reset(seed).expect("reset")[phase.start + 1]
    };
    let fixed: Vec<f32> = (0..8).map(|s| start_cos(prior_cfg(), s)).collect();
    assert!(fixed.iter().all(|&c| c > 0.9), "phase 0 at every start: {fixed:?}");
    let mut cfg = prior_cfg();
    cfg.gait_prior.random_start_phase = true;
    let random: Vec<f32> = (0..8).map(|s| start_cos(cfg.clone(), s)).collect();
    assert!(random.iter().all(|&c| c.abs() > 0.9), "phase 0 or ½: {random:?}");
    let late = random.iter().filter(|&&c| c < 0.0).count();
    assert!((1..8).contains(&late), "both tripods start in 8 episodes: {random:?}");
    assert_eq!(random, (0..8).map(|s| start_cos(cfg.clone(), s)).collect::<Vec<_>>(), "seeded");
}

/// The steering probe's finding that the reflex pit configs rest on (docs/experiments/pit.md,
/// EXP-pit-04): the
/// coxa residual bounds the tightest turn. With 0.25 rad the robot cannot cancel the gait's coxa
/// sweep and turns on ≥ 0.4 m; with 0.6 rad, walking one side backwards turns it on < 0.2 m, inside
/// the ≈ 0.23 m a centred pit needs from the first cue.
#[test]
fn the_coxa_residual_bounds_the_tightest_turn() {
    use hexapod_env::steering::measure_turn;
    let cfg = |coxa_scale| EnvConfig {
        gait_prior: GaitPriorConfig { enabled: true, ..Default::default() },
        action: ActionConfig { coxa_scale, femur_scale: 0.15, tibia_scale: 0.15 },
        episode_seconds: Some(4.0),
        ..Default::default()
    };
    let tightest = |coxa_scale| {
        [[0.0, 1.0], [-1.0, 1.0]]
            .iter()
            .map(|&s| {
                let m = measure_turn(cfg(coxa_scale), 7, s, 1.5).expect("probe");
                assert!(!m.fell && m.yaw_rate_rad_s > 0.3, "{s:?} at {coxa_scale} rad turns left: {m:?}");
                m.radius_m.expect("turning")
            })
            .fold(f64::INFINITY, f64::min)
    };
    let (narrow, wide) = (tightest(0.25), tightest(0.6));
    assert!(narrow > 0.4, "0.25 rad turns on {narrow:.3} m");
    assert!(wide < 0.2, "0.6 rad turns on {wide:.3} m");
}

/// The pit reflex notices the pit through the body: with a zero residual, the observed reflex
/// state leaves "walk" within 3 s in every `avoid-pit` episode (the pits stand 1.1–1.6 m ahead)
/// and not within 3 s on the same seeds' bare perlin ground. It is not perfect: on seed 1 a foot
/// is over the rim 3 steps before it triggers, and on seed 4's bare ground it triggers at 4.6 s.
#[test]
fn the_reflex_triggers_on_the_pit_and_not_on_bare_ground() {
    let first_trigger = |task, seed| {
        let cfg = EnvConfig {
            task,
            gait_prior: GaitPriorConfig { enabled: true, reflex: true, ..Default::default() },
            episode_seconds: Some(3.0),
            ..Default::default()
        };
        let mut env = HexapodEnv::new(cfg).expect("env");
        let walk = env.layout().get("reflex").expect("reflex slice").range.start;
        let obs = env.reset(seed).expect("reset");
        assert_eq!(obs[walk], 1.0, "seed {seed}: starts walking");
        for k in 0..env.max_steps() {
            let s = env.step(&[0.0; 18]).expect("step");
            if s.obs[walk] != 1.0 {
                return Some(k);
            }
            if s.terminated {
                break;
            }
        }
        None
    };
    for seed in 1..=4u64 {
        assert!(first_trigger(hexapod_env::TaskKind::AvoidPit, seed).is_some(), "seed {seed}: pit not felt");
        let bare = first_trigger(hexapod_env::TaskKind::Walk, seed);
        assert!(bare.is_none(), "seed {seed}: triggered on bare ground at step {bare:?}");
    }
}

/// Why the reflex walks the `short` and now the `brisk` preset: a foot's step over the ground (the
/// distance between two footholds) must be well under the pit's 0.25 m approach ring: with steps
/// of L the deepest foothold on the ring before the rim is at least 0.25 − L in, where the body
/// tilts (12 cm for the brisk preset, 8 cm for the short one, 3 cm for the fast one). Measured on
/// perlin ground: the left front foot's position at mid-stance, one gait cycle apart, from 1.5 s
/// on (after the ramp). (Measured: fast 0.221 m, short 0.168 m, brisk 0.134 m.)
#[test]
fn the_short_presets_step_well_inside_the_approach_ring() {
    let step_length = |gait: TripodParams| {
        let period = gait.period;
        let cfg = EnvConfig {
            gait_prior: GaitPriorConfig { enabled: true, gait, ..Default::default() },
            ..Default::default()
        };
        let mut env = HexapodEnv::new(cfg).expect("env");
        env.reset(3).expect("reset");
        // The left front foot (tripod 0) stands during the second half of each cycle: sample it
        // at the first step past each mid-stance.
        let cycle = |t: f64| (t / period + 0.25).floor() as i64;
        let (mut holds, mut last) = (Vec::new(), None);
        for _ in 0..env.max_steps() / 2 {
            let s = env.step(&[0.0; 18]).expect("step");
            if s.info.t > 1.5 && last != Some(cycle(s.info.t)) {
                holds.push(s.info.feet_xy[0]);
            }
            last = Some(cycle(s.info.t));
        }
        let steps: Vec<f64> =
            holds.windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).collect();
        assert!(steps.len() >= 5, "{} footholds", holds.len());
        steps.iter().sum::<f64>() / steps.len() as f64
    };
    let (fast, short) = (step_length(TripodParams::fast()), step_length(TripodParams::short_step()));
    let brisk = step_length(TripodParams::brisk());
    assert!(fast > 0.2, "fast steps {fast:.3} m");
    assert!(short < 0.18, "short steps {short:.3} m");
    assert!(brisk < 0.15, "brisk steps {brisk:.3} m");
}
