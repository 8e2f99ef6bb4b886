//! The left–right reflection (`hexapod_env::mirror`) checked against the physics: the plain env
//! on flat ground, and the blind recipe's env (gait prior with steering, previous action,
//! privileged slices).

use hexapod_env::config::{ActionConfig, ObsConfig};
use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::mirror::{action_mirror, obs_mirror};
use hexapod_env::{EnvConfig, HexapodEnv};
use hexapod_terrain::{TerrainKind, TerrainSpec};
use rand::{Rng, SeedableRng};

fn steered() -> EnvConfig {
    let mut gait_prior = GaitPriorConfig { enabled: true, random_start_phase: true, ..Default::default() };
    gait_prior.steer.enabled = true;
    EnvConfig {
        terrain: Some(TerrainSpec::default_for(TerrainKind::Flat)),
        gait_prior,
        action: ActionConfig { coxa_scale: 0.1, femur_scale: 0.1, tibia_scale: 0.1 },
        obs: ObsConfig { prev_action: true, command: true, privileged: true, ..Default::default() },
        ..Default::default()
    }
}

/// A seed whose episode starts its gait at phase ½ (cos 2πφ < 0) when `late`, else at 0.
fn seed_with_phase(env: &mut HexapodEnv, late: bool) -> u64 {
    let c = env.layout().get("gait_phase").expect("phase").range.start + 1;
    (0..64).find(|&s| (env.reset(s).expect("reset")[c] < 0.0) == late).expect("both phases within 64 seeds")
}

fn correlation(x: &[f64], y: &[f64]) -> Option<f64> {
    let centred = |v: &[f64]| -> Vec<f64> {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        v.iter().map(|e| e - m).collect()
    };
    let (x, y) = (centred(x), centred(y));
    let dot = |p: &[f64], q: &[f64]| p.iter().zip(q).map(|(a, b)| a * b).sum::<f64>();
    (dot(&y, &y).sqrt() >= 0.05).then(|| dot(&x, &y) / (dot(&x, &x) * dot(&y, &y)).sqrt())
}

/// Asserts that every entry that moves over the rollout correlates (> 0.5) with its reflected
/// twin; returns how many moved.
fn twins_correlate(xs: &[Vec<f32>], ys: &[Vec<f32>]) -> usize {
    let mut checked = 0;
    for i in 0..xs[0].len() {
        let (x, y): (Vec<f64>, Vec<f64>) =
            xs.iter().zip(ys).map(|(x, y)| (f64::from(x[i]), f64::from(y[i]))).unzip();
        if let Some(corr) = correlation(&x, &y) {
            assert!(corr > 0.5, "entry {i}: its mirrored twin correlates {corr:.2}");
            checked += 1;
        }
    }
    checked
}

/// The gait started at phase 0 and driven by random steering and residuals, reflected, tracks the
/// gait started half a period later driven by the reflected actions. As in `env.rs`, not to
/// rounding (friction cone, the start-up ramp): each entry that moves must correlate with its
/// twin over the rollout. A turn entry whose sign were kept would send the twins round opposite
/// ways and the yaw rate's correlation to about −1.
#[test]
fn reflected_steering_drives_the_twin_gait_half_a_period_later() {
    let (mut a, mut b) = (HexapodEnv::new(steered()).expect("env"), HexapodEnv::new(steered()).expect("env"));
    assert_eq!(a.act_dim(), 21);
    let (om, am) = (obs_mirror(a.layout()).expect("obs mirror"), action_mirror(21).expect("act mirror"));
    let reflect = |m: &[(usize, f32)], x: &[f32]| -> Vec<f32> { m.iter().map(|&(s, g)| g * x[s]).collect() };
    let (sa, sb) = (seed_with_phase(&mut a, false), seed_with_phase(&mut b, true));
    let (oa, ob) = (a.reset(sa).expect("reset"), b.reset(sb).expect("reset"));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let (mut xs, mut ys) = (vec![reflect(&om, &oa)], vec![ob]);
    let mut turn = 0.0;
    for k in 0..120 {
        // Hold each steering draw for 20 steps so that the turn shows in the yaw.
        if k % 20 == 0 {
            turn = rng.gen_range(-1.0..1.0);
        }
        let mut act: Vec<f32> = (0..21).map(|_| rng.gen_range(-0.5..0.5)).collect();
        act[18] = turn;
        xs.push(reflect(&om, &a.step(&act).expect("step").obs));
        ys.push(b.step(&reflect(&am, &act)).expect("step").obs);
    }
    let checked = twins_correlate(&xs, &ys);
    let yaw_rate = a.layout().get("ang_vel").expect("gyro").range.start + 2;
    assert!(checked > 50, "only {checked} entries moved");
    let (x, y): (Vec<f64>, Vec<f64>) =
        xs.iter().zip(&ys).map(|(x, y)| (f64::from(x[yaw_rate]), f64::from(y[yaw_rate]))).unzip();
    assert!(correlation(&x, &y).is_some(), "the held turns move the yaw rate");
}

/// On flat ground from a symmetric start, the mirrored action sequence gives the mirrored
/// observations: the check that `mirror` matches the model's joint axes and sensor frames.
/// Not to rounding: MuJoCo's pyramidal friction cone is not mirror-symmetric (its edges follow the
/// contact frame), so the twins drift apart once feet slip. Each entry that moves must therefore
/// correlate with its twin over the rollout (> 0.5; measured 0.75–0.96 for the torso's velocities,
/// ≥ 0.82 for the joints); a wrong sign gives about −1, an unswapped leg (the other leg's
/// independent random motion) about 0.
#[test]
fn mirrored_actions_on_flat_ground_give_mirrored_observations() {
    use hexapod_env::mirror::joint_mirror;
    let cfg = EnvConfig {
        terrain: Some(TerrainSpec::default_for(TerrainKind::Flat)),
        obs: hexapod_env::config::ObsConfig { prev_action: true, ..Default::default() },
        ..Default::default()
    };
    let (mut a, mut b) = (HexapodEnv::new(cfg.clone()).expect("env"), HexapodEnv::new(cfg).expect("env"));
    let (om, am) = (obs_mirror(a.layout()).expect("reflects"), joint_mirror());
    let reflect = |m: &[(usize, f32)], x: &[f32]| -> Vec<f32> { m.iter().map(|&(s, g)| g * x[s]).collect() };
    let (oa, ob) = (a.reset(5).expect("reset"), b.reset(5).expect("reset"));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    let (mut xs, mut ys) = (vec![reflect(&om, &oa)], vec![ob]);
    for _ in 0..30 {
        let act: Vec<f32> = (0..18).map(|_| rng.gen_range(-0.5..0.5)).collect();
        xs.push(reflect(&om, &a.step(&act).expect("step").obs));
        ys.push(b.step(&reflect(&am, &act)).expect("step").obs);
    }
    let checked = twins_correlate(&xs, &ys);
    assert!(checked > 40, "only {checked} entries moved");
}
