//! The MDP's contract: spaces, blindness, determinism, termination vs truncation, divergence.

use hexapod_env::vec_env::VecStep;
use hexapod_env::{EnvConfig, EnvError, HexapodEnv, TaskKind, VecEnv};
use hexapod_terrain::{TerrainKind, TerrainSpec};
use rand::{Rng, SeedableRng};

fn flat(cfg: EnvConfig) -> EnvConfig {
    EnvConfig { terrain: Some(TerrainSpec::default_for(TerrainKind::Flat)), ..cfg }
}

fn random_actions(rng: &mut impl Rng, n: usize) -> Vec<f32> {
    (0..n * 18).map(|_| rng.gen_range(-1.0..1.0)).collect()
}

#[test]
fn contract_over_every_task() {
    for task in TaskKind::ALL {
        let mut env = HexapodEnv::new(EnvConfig { task, ..Default::default() }).expect("env");
        let obs = env.reset(11).expect("reset");
        assert_eq!(obs.len(), env.obs_dim());
        assert_eq!(env.obs_dim(), 46);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        for _ in 0..200 {
            let a = random_actions(&mut rng, 1);
            let s = env.step(&a).expect("step");
            assert_eq!(s.obs.len(), env.obs_dim());
            assert!(s.obs.iter().all(|v| v.is_finite()), "{task:?}: non-finite obs");
            assert!(s.reward.is_finite(), "{task:?}: reward {}", s.reward);
            assert!(!s.info.diverged, "{task:?} diverged");
            let sum: f64 = s.info.terms.named().iter().map(|(_, v)| v).sum();
            assert!((sum - s.reward).abs() < 1e-9);
            if s.terminated || s.truncated {
                env.reset(12).expect("reset");
            }
        }
    }
}

#[test]
fn observation_is_blind_to_absolute_position() {
    let mut a = HexapodEnv::new(flat(EnvConfig::default())).expect("env");
    let mut b = HexapodEnv::new(flat(EnvConfig { spawn_xy: [1.0, 0.0], ..Default::default() })).expect("env");
    let (oa, ob) = (a.reset(3).expect("reset"), b.reset(3).expect("reset"));
    let max = oa.iter().zip(&ob).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
    assert!(max < 1e-4, "observations differ by {max}");
    // The paper's layout does see it.
    let cfg = EnvConfig { spawn_xy: [1.0, 0.0], ..Default::default() };
    let mut c = HexapodEnv::new(flat(EnvConfig {
        obs: hexapod_env::config::ObsConfig { paper_position: true, ..Default::default() },
        ..cfg
    }))
    .expect("env");
    let oc = c.reset(3).expect("reset");
    assert!((oc[0] - 1.0).abs() < 1e-3, "paper layout x = {}", oc[0]);
}

fn rollout(
    cfg: &EnvConfig,
    envs: usize,
    threads: usize,
    steps: usize,
) -> Vec<(Vec<f32>, Vec<f32>, Vec<bool>)> {
    let mut v = VecEnv::new(cfg, envs, threads).expect("vec env");
    let mut obs = vec![0.0; envs * v.obs_dim()];
    v.reset(5, &mut obs).expect("reset");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
    let mut out = VecStep::default();
    let mut log = vec![(obs, Vec::new(), Vec::new())];
    for _ in 0..steps {
        let a = random_actions(&mut rng, envs);
        v.step(&a, &mut out).expect("step");
        let ended = out.terminated.iter().zip(&out.truncated).map(|(a, b)| a | b).collect();
        log.push((out.obs.clone(), out.reward.clone(), ended));
    }
    log
}

fn assert_bit_identical(a: &[(Vec<f32>, Vec<f32>, Vec<bool>)], b: &[(Vec<f32>, Vec<f32>, Vec<bool>)]) {
    assert_eq!(a.len(), b.len());
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(x.0.iter().zip(&y.0).all(|(p, q)| p.to_bits() == q.to_bits()), "obs differ at step {k}");
        assert!(x.1.iter().zip(&y.1).all(|(p, q)| p.to_bits() == q.to_bits()), "reward differs at step {k}");
        assert_eq!(x.2, y.2, "episode ends differ at step {k}");
    }
}

#[test]
fn same_seed_same_actions_are_bit_identical_on_one_and_two_threads() {
    let cfg = EnvConfig::default();
    assert_bit_identical(&rollout(&cfg, 3, 1, 500), &rollout(&cfg, 3, 2, 500));
}

/// Five envs on three threads split 1 + 2 + 2: the caller's slice and two workers, with 1 s
/// episodes auto-resetting inside the workers.
#[test]
fn uneven_slices_on_three_threads_match_one_thread() {
    let cfg = EnvConfig { episode_seconds: Some(1.0), ..Default::default() };
    let one = rollout(&cfg, 5, 1, 120);
    assert!(one.iter().any(|s| s.2.iter().skip(1).any(|&t| t)), "no episode ended in a worker's slice");
    assert_bit_identical(&one, &rollout(&cfg, 5, 3, 120));
}

#[test]
fn an_error_in_a_worker_slice_is_returned_and_the_batch_stays_usable() {
    let mut v = VecEnv::new(&EnvConfig::default(), 2, 2).expect("vec env");
    let mut obs = vec![0.0; 2 * v.obs_dim()];
    v.reset(5, &mut obs).expect("reset");
    let mut out = VecStep::default();
    let mut a = vec![0.0f32; 2 * 18];
    a[18 + 4] = f32::NAN;
    assert!(matches!(v.step(&a, &mut out), Err(EnvError::NonFiniteAction { index: 4, .. })));
    a[18 + 4] = 0.0;
    v.step(&a, &mut out).expect("the next step works");
    assert!(out.obs.iter().all(|x| x.is_finite()));
}

#[test]
fn a_fall_terminates_and_the_time_limit_truncates() {
    let mut env = HexapodEnv::new(flat(EnvConfig::default())).expect("env");
    env.reset(1).expect("reset");
    // Tip the robot onto its side.
    let q = env.sim_mut().data_mut().qpos_mut();
    let h = std::f64::consts::FRAC_PI_4;
    q[3..7].copy_from_slice(&[h.cos(), h.sin(), 0.0, 0.0]);
    let mut terminated = false;
    for _ in 0..50 {
        let s = env.step(&[0.0; 18]).expect("step");
        if s.terminated {
            assert!(s.info.fell && !s.truncated);
            terminated = true;
            break;
        }
    }
    assert!(terminated, "tipped robot not detected as fallen");

    let mut env =
        HexapodEnv::new(flat(EnvConfig { episode_seconds: Some(0.2), ..Default::default() })).expect("env");
    env.reset(1).expect("reset");
    for k in 1..=10 {
        let s = env.step(&[0.0; 18]).expect("step");
        assert_eq!(s.truncated, k == 10, "step {k}");
        assert!(!s.terminated);
    }
}

#[test]
fn divergence_terminates_and_the_next_reset_is_clean() {
    let mut env = HexapodEnv::new(flat(EnvConfig::default())).expect("env");
    env.reset(1).expect("reset");
    env.sim_mut().data_mut().qvel_mut().iter_mut().for_each(|v| *v = 1e12);
    let s = env.step(&[0.0; 18]).expect("a diverged step is a result, not an error");
    assert!(s.terminated && s.info.diverged, "{:?}", s.info);
    assert!(s.obs.iter().all(|v| v.is_finite()));
    env.reset(2).expect("reset");
    let s = env.step(&[0.0; 18]).expect("step");
    assert!(!s.info.diverged && !s.terminated);
}

#[test]
fn bad_actions_are_errors() {
    let mut env = HexapodEnv::new(EnvConfig::default()).expect("env");
    assert!(matches!(env.step(&[0.0; 18]), Err(EnvError::NotReset)));
    env.reset(0).expect("reset");
    let mut a = [0.0f32; 18];
    a[3] = f32::INFINITY;
    assert!(matches!(env.step(&a), Err(EnvError::NonFiniteAction { index: 3, .. })));
    assert!(matches!(env.step(&[0.0; 5]), Err(EnvError::ActionSize { got: 5, .. })));
}

#[test]
fn pit_entry_terminates_only_when_asked() {
    use hexapod_env::config::{ActionConfig, TerminationConfig};
    use hexapod_env::gait_prior::GaitPriorConfig;
    // The tripod prior with a zero residual walks straight ahead, into the pit.
    let walk_in = |pit_entry: bool| {
        let mut env = HexapodEnv::new(EnvConfig {
            task: TaskKind::AvoidPit,
            gait_prior: GaitPriorConfig { enabled: true, ..Default::default() },
            action: ActionConfig { coxa_scale: 0.25, femur_scale: 0.15, tibia_scale: 0.15 },
            termination: TerminationConfig { pit_entry, ..Default::default() },
            ..Default::default()
        })
        .expect("env");
        env.reset(3).expect("reset");
        for k in 0..env.max_steps() {
            let s = env.step(&[0.0; 18]).expect("step");
            if s.info.in_pit || s.terminated {
                return (k, s.info.in_pit, s.terminated);
            }
        }
        panic!("never reached the pit");
    };
    let (k_on, in_pit_on, term_on) = walk_in(true);
    assert!(in_pit_on && term_on, "entry terminates");
    let (k_off, in_pit_off, term_off) = walk_in(false);
    assert_eq!(k_on, k_off, "the same step reaches the rim");
    assert!(in_pit_off && !term_off, "without the option the entry alone does not end the episode");
}

#[test]
fn obstacle_probability_leaves_some_episodes_bare_and_is_seeded() {
    let cfg = EnvConfig { task: TaskKind::AvoidSlope, obstacle_prob: 0.5, ..Default::default() };
    let mut env = HexapodEnv::new(cfg.clone()).expect("env");
    let has = |env: &mut HexapodEnv, seed| {
        env.reset(seed).expect("reset");
        !env.terrain().obstacles.is_empty()
    };
    let draws: Vec<bool> = (0..40).map(|s| has(&mut env, s)).collect();
    let n = draws.iter().filter(|h| **h).count();
    assert!((10..=30).contains(&n), "{n} of 40 episodes had the hill at p = 0.5");
    let mut again = HexapodEnv::new(cfg).expect("env");
    assert!((0..40).all(|s| has(&mut again, s) == draws[s as usize]), "same seeds, same draws");
    let mut always =
        HexapodEnv::new(EnvConfig { task: TaskKind::AvoidSlope, ..Default::default() }).expect("env");
    assert!((0..10).all(|s| has(&mut always, s)), "the default keeps every obstacle");
}

/// The height-rate term reads the torso's height above the ground under it, differenced over
/// one control period: recomputed here from the step's own measurements.
#[test]
fn height_rate_is_the_rate_of_the_height_above_the_ground() {
    let mut cfg = EnvConfig { task: TaskKind::Walk, ..Default::default() };
    cfg.reward.height_rate = 5.0;
    let mut env = HexapodEnv::new(cfg).expect("env");
    env.reset(3).expect("reset");
    let dt = env.dt();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
    let mut prev: Option<f64> = None;
    let mut moved = 0.0f64;
    for _ in 0..60 {
        let s = env.step(&random_actions(&mut rng, 1)).expect("step");
        let h = s.info.pos[2] - s.info.ground_z;
        if let Some(p) = prev {
            let rate = (h - p) / dt;
            assert!((s.info.terms.height_rate_raw - rate * rate).abs() < 1e-12, "{rate}");
            assert!((s.info.terms.height_rate + 5.0 * rate * rate).abs() < 1e-12);
            moved = moved.max(rate.abs());
        }
        prev = Some(h);
    }
    assert!(moved > 0.01, "random actions move the torso: peak rate {moved} m/s");
}
