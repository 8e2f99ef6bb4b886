//! Domain randomisation: off by default and then bit-identical to the code without it, drawn
//! per episode from the seed without moving the episode's other draws, inside its ranges, and
//! the nominal model restored at every reset.

use hexapod_env::randomize::{RandomizeConfig, HX35H_TICK_RAD};
use hexapod_env::{EnvConfig, HexapodEnv};

fn run(cfg: EnvConfig, seed: u64, steps: usize) -> Vec<f32> {
    let mut env = HexapodEnv::new(cfg).expect("env");
    let mut out = env.reset(seed).expect("reset");
    let a: Vec<f32> = (0..18).map(|j| ((j as f32) * 0.7).sin() * 0.3).collect();
    for _ in 0..steps {
        let s = env.step(&a).expect("step");
        out.extend_from_slice(&s.obs);
        if s.terminated {
            break;
        }
    }
    out
}

fn deploy() -> EnvConfig {
    EnvConfig { randomize: RandomizeConfig::deploy(), ..EnvConfig::default() }
}

#[test]
fn off_by_default_and_left_out_of_the_written_config() {
    let cfg = EnvConfig::default();
    assert!(cfg.randomize.is_off());
    let text = toml::to_string(&cfg).expect("toml");
    assert!(!text.contains("randomize"), "{text}");
    let back: EnvConfig = toml::from_str(&text).expect("parse");
    assert_eq!(back, cfg);
}

#[test]
fn the_deploy_set_parses_from_toml_and_unknown_keys_are_refused() {
    let text = format!(
        "[randomize]\nmass_scale = 0.15\ncom_shift_m = 0.01\nfriction = [0.4, 1.2]\nservo_gain_scale = 0.2\n\
         damping_scale = 0.2\nbacklash_rad = 0.01\nlatency_s = [0.0, 0.04]\ngyro_noise = 0.02\n\
         gyro_bias_walk = 0.005\nencoder_noise = 0.002\nencoder_step = {HX35H_TICK_RAD}\npush_force_n = 8.0\n\
         push_interval_s = [2.0, 4.0]\npush_duration_s = 0.1\n"
    );
    let cfg: EnvConfig = toml::from_str(&text).expect("deploy toml");
    assert_eq!(cfg.randomize, RandomizeConfig::deploy());
    assert!(toml::from_str::<EnvConfig>("[randomize]\nmass_scael = 0.1\n").is_err());
    let bad = EnvConfig {
        randomize: RandomizeConfig { friction: [1.2, 0.4], ..Default::default() },
        ..EnvConfig::default()
    };
    let err = HexapodEnv::new(bad).err().expect("reversed range");
    assert!(err.to_string().contains("randomize.friction"), "{err}");
}

#[test]
fn same_seed_same_randomised_episode_other_seed_other_physics() {
    let a = run(deploy(), 5, 60);
    assert_eq!(a, run(deploy(), 5, 60));
    assert_ne!(a, run(deploy(), 6, 60));
    assert_ne!(a, run(EnvConfig::default(), 5, 60));
}

#[test]
fn draws_stay_in_range_and_the_nominal_model_returns() {
    let mut env = HexapodEnv::new(deploy()).expect("env");
    let nominal = env.sim_mut().physics();
    let mut frictions = Vec::new();
    for seed in 0..20 {
        env.reset(seed).expect("reset");
        let p = env.sim_mut().physics();
        for (m, m0) in p.body_mass.iter().zip(&nominal.body_mass).skip(1) {
            assert!((m / m0 - 1.0).abs() <= 0.15 + 1e-12, "mass {m} vs {m0}");
        }
        for (s, s0) in p.servo.iter().zip(&nominal.servo) {
            assert!((s[0] / s0[0] - 1.0).abs() <= 0.2 + 1e-12);
        }
        assert!(p.friction.iter().all(|f| (0.4..=1.2).contains(f)));
        frictions.push(p.friction[0]);
    }
    frictions.sort_by(f64::total_cmp);
    assert!(frictions[19] - frictions[0] > 0.3, "friction hardly varies: {frictions:?}");
    // A default env built afterwards, and the randomiser's own restore, give the nominal model.
    assert_eq!(HexapodEnv::new(EnvConfig::default()).expect("env").sim_mut().physics(), nominal);
}
