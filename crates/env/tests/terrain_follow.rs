//! Terrain following from remembered footholds (`gait_prior.terrain_follow`): it must steady the
//! torso's height above the ground under it, which is what the evaluator's vertical std measures.

use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::{EnvConfig, EnvError, HexapodEnv, TaskKind};

fn cfg(follow: bool) -> EnvConfig {
    let gait_prior = GaitPriorConfig { enabled: true, terrain_follow: follow, ..Default::default() };
    EnvConfig { task: TaskKind::Walk, gait_prior, ..EnvConfig::default() }
}

/// Std [mm] of the torso's height above the ground under it about its line in time, with the
/// gait prior alone (zero residual) on the walk terrain of `seed`.
fn vertical_std_mm(follow: bool, seed: u64) -> f64 {
    let mut env = HexapodEnv::new(cfg(follow)).expect("env");
    env.reset(seed).expect("reset");
    let (mut t, mut h) = (Vec::new(), Vec::new());
    loop {
        let s = env.step(&[0.0; 18]).expect("step");
        assert!(!s.terminated, "seed {seed}: the prior fell");
        t.push(s.info.t);
        h.push(s.info.pos[2] - s.info.ground_z);
        if s.truncated {
            break;
        }
    }
    let n = t.len() as f64;
    let (mt, mh) = (t.iter().sum::<f64>() / n, h.iter().sum::<f64>() / n);
    let stt: f64 = t.iter().map(|a| (a - mt).powi(2)).sum();
    let slope = t.iter().zip(&h).map(|(a, b)| (a - mt) * (b - mh)).sum::<f64>() / stt;
    let ss: f64 = t.iter().zip(&h).map(|(a, b)| (b - mh - slope * (a - mt)).powi(2)).sum();
    1000.0 * (ss / n).sqrt()
}

#[test]
fn following_the_remembered_ground_steadies_the_height_above_it() {
    let mut gain = 0.0;
    for seed in 1..=4 {
        let (plain, follow) = (vertical_std_mm(false, seed), vertical_std_mm(true, seed));
        assert!(follow < plain, "seed {seed}: {follow:.2} mm with following, {plain:.2} without");
        gain += (plain - follow) / 4.0;
    }
    // Measured 0.59 mm on these seeds (0.14-0.96 mm per episode over seeds 1-8).
    assert!(gain > 0.3, "mean gain {gain:.2} mm");
}

#[test]
fn terrain_follow_needs_the_prior_and_a_bounded_lift() {
    let mut c = cfg(true);
    c.gait_prior.enabled = false;
    let e = HexapodEnv::new(c).err().map(|e: EnvError| e.to_string()).unwrap_or_default();
    assert!(e.contains("gait_prior.terrain_follow"), "{e}");
    let mut c = cfg(true);
    c.gait_prior.follow_max_lift = 0.05;
    let e = HexapodEnv::new(c).err().map(|e: EnvError| e.to_string()).unwrap_or_default();
    assert!(e.contains("gait_prior.follow_max_lift"), "{e}");
}
