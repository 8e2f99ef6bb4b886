//! Determinism and checkpoint round trips.
#![allow(clippy::needless_range_loop, clippy::single_range_in_vec_init)]

use hexapod_rl::checkpoint::{load, save, CheckpointError};
use hexapod_rl::{ActorArch, Batch, ReplayBuffer, ReplayConfig, Sac, SacConfig, Td3, Td3Config};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::HashMap;

const O: usize = 9;
const A: usize = 3;

fn sac_config() -> SacConfig {
    SacConfig {
        replay: ReplayConfig { batch_size: 32, ..ReplayConfig::default() },
        actor: ActorArch::paper(vec![0..3, 8..9], vec![3..8]),
        critic_hidden: vec![16, 32],
        seed: 5,
        ..SacConfig::default()
    }
}

fn random_replay() -> ReplayBuffer {
    filled_replay(500, 500)
}

fn filled_replay(capacity: usize, n: usize) -> ReplayBuffer {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let mut rb = ReplayBuffer::new(capacity, O, A);
    for i in 0..n {
        let o: Vec<f32> = (0..O).map(|_| rng.gen_range(-1.0..1.0)).collect();
        let a: Vec<f32> = (0..A).map(|_| rng.gen_range(-1.0..1.0)).collect();
        let n: Vec<f32> = (0..O).map(|_| rng.gen_range(-1.0..1.0)).collect();
        rb.push(&o, &a, rng.gen_range(-1.0..1.0), &n, i % 97 == 0, i % 50 == 0);
    }
    rb
}

fn train_sac(sac: &mut Sac, rb: &ReplayBuffer, updates: usize) {
    let mut b = Batch::new(32, O, A);
    for _ in 0..updates {
        rb.sample(&mut sac.rng, &mut b);
        sac.update(&b);
    }
}

fn tmp(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("hexapod-rl-test-{}-{name}.safetensors", std::process::id()))
}

#[test]
fn same_seed_gives_identical_weights_after_1000_updates() {
    let rb = random_replay();
    let mut a = Sac::new(sac_config(), O, A, 1).expect("sac");
    let mut b = Sac::new(sac_config(), O, A, 1).expect("sac");
    train_sac(&mut a, &rb, 1000);
    train_sac(&mut b, &rb, 1000);
    assert_eq!(a.actor.params, b.actor.params);
    assert_eq!(a.critics.q[1].target.params, b.critics.q[1].target.params);
    assert_eq!(a.log_alpha, b.log_alpha);
}

#[test]
fn two_threads_are_deterministic_run_to_run() {
    // Batch 256 and 256-wide layers, so that products are split across the two threads.
    let cfg = SacConfig {
        replay: ReplayConfig { batch_size: 256, ..ReplayConfig::default() },
        critic_hidden: vec![64, 256],
        ..sac_config()
    };
    let rb = random_replay();
    let (mut a, mut b) = (Sac::new(cfg.clone(), O, A, 2).expect("sac"), Sac::new(cfg, O, A, 2).expect("sac"));
    let mut batch = Batch::new(256, O, A);
    for _ in 0..40 {
        rb.sample(&mut a.rng, &mut batch);
        a.update(&batch);
        rb.sample(&mut b.rng, &mut batch);
        b.update(&batch);
    }
    assert_eq!(a.actor.params, b.actor.params);
    assert_eq!(a.critics.q[0].net.params, b.critics.q[0].net.params);
}

#[test]
fn two_threads_match_one_thread_closely() {
    let rb = random_replay();
    let mut a = Sac::new(sac_config(), O, A, 1).expect("sac");
    let mut b = Sac::new(sac_config(), O, A, 2).expect("sac");
    train_sac(&mut a, &rb, 50);
    train_sac(&mut b, &rb, 50);
    let diff = a.actor.params.iter().zip(&b.actor.params).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max);
    assert!(diff < 1e-3, "max param difference {diff}");
}

#[test]
fn sac_save_load_continue_equals_uninterrupted() {
    let rb = random_replay();
    let mut straight = Sac::new(sac_config(), O, A, 1).expect("sac");
    train_sac(&mut straight, &rb, 60);
    let mut first = Sac::new(sac_config(), O, A, 1).expect("sac");
    train_sac(&mut first, &rb, 30);
    let path = tmp("sac");
    save(&path, &[&first, &rb], HashMap::from([("algo".into(), "sac".into())])).expect("save");
    let mut resumed = Sac::new(SacConfig { seed: 99, ..sac_config() }, O, A, 1).expect("sac");
    let mut rb2 = ReplayBuffer::new(500, O, A);
    let meta = load(&path, &mut [&mut resumed, &mut rb2]).expect("load");
    assert_eq!(meta["algo"], "sac");
    assert_eq!(rb2, rb);
    train_sac(&mut resumed, &rb2, 30);
    assert_eq!(resumed.actor.params, straight.actor.params);
    assert_eq!(resumed.critics.q[0].net.params, straight.critics.q[0].net.params);
    assert_eq!(resumed.critics.q[0].opt, straight.critics.q[0].opt);
    assert_eq!(resumed.log_alpha, straight.log_alpha);
    std::fs::remove_file(&path).ok();
}

/// A partly filled buffer saves only its filled rows, and loads back equal; so does a checkpoint
/// in the older format, which held every row of the capacity (EXP-learner-04).
#[test]
fn a_partly_filled_buffer_saves_only_its_rows_and_old_checkpoints_still_load() {
    use hexapod_rl::checkpoint::{Checkpoint, TensorReader, TensorWriter};
    let rb = filled_replay(10_000, 300);
    let path = tmp("partial");
    save(&path, &[&rb], HashMap::new()).expect("save");
    let size = std::fs::metadata(&path).expect("size").len() as usize;
    let row_bytes = 4 * (2 * O + A + 3);
    assert!(size < 400 * row_bytes, "{size} bytes for 300 rows of {row_bytes}");
    let mut back = ReplayBuffer::new(10_000, O, A);
    load(&path, &mut [&mut back]).expect("load");
    assert_eq!(back, rb);

    struct Old<'a>(&'a ReplayBuffer);
    impl Checkpoint for Old<'_> {
        fn save(&self, w: &mut TensorWriter) {
            let b = self.0;
            let (c, o, a) = (b.capacity, b.obs_dim, b.act_dim);
            w.u64("replay.state", &[c as u64, o as u64, a as u64, b.pos as u64, b.len as u64]);
            w.f32("replay.obs", vec![c, o], &b.obs);
            w.f32("replay.act", vec![c, a], &b.act);
            w.f32("replay.rew", vec![c], &b.rew);
            w.f32("replay.next_obs", vec![c, o], &b.next_obs);
            w.f32("replay.terminated", vec![c], &b.terminated);
            w.f32("replay.truncated", vec![c], &b.truncated);
        }
        fn load(&mut self, _: &TensorReader<'_>) -> Result<(), CheckpointError> {
            unreachable!("write-only")
        }
    }
    save(&path, &[&Old(&rb)], HashMap::new()).expect("save old format");
    let mut old = filled_replay(10_000, 900); // stale rows beyond 300 must be cleared
    load(&path, &mut [&mut old]).expect("load old format");
    assert_eq!(old, rb);
    std::fs::remove_file(&path).ok();
}

#[test]
fn td3_save_load_continue_equals_uninterrupted() {
    let rb = random_replay();
    let cfg = Td3Config {
        replay: ReplayConfig { batch_size: 32, ..ReplayConfig::default() },
        critic_hidden: vec![16],
        actor: ActorArch::Mlp { hidden: vec![16] },
        ..Td3Config::default()
    };
    let run = |td3: &mut Td3, n: usize| {
        let mut b = Batch::new(32, O, A);
        for _ in 0..n {
            rb.sample(&mut td3.rng, &mut b);
            td3.update(&b);
        }
    };
    let mut straight = Td3::new(cfg.clone(), O, A, 1).expect("td3");
    run(&mut straight, 41);
    let mut first = Td3::new(cfg.clone(), O, A, 1).expect("td3");
    run(&mut first, 21);
    let path = tmp("td3");
    save(&path, &[&first], HashMap::new()).expect("save");
    let mut resumed = Td3::new(Td3Config { seed: 4, ..cfg }, O, A, 1).expect("td3");
    load(&path, &mut [&mut resumed]).expect("load");
    run(&mut resumed, 20);
    assert_eq!(resumed.actor.params, straight.actor.params);
    assert_eq!(resumed.actor_target.params, straight.actor_target.params);
    std::fs::remove_file(&path).ok();
}

#[test]
fn truncated_file_is_rejected_naming_the_tensor() {
    let sac = Sac::new(sac_config(), O, A, 1).expect("sac");
    let path = tmp("trunc");
    save(&path, &[&sac], HashMap::new()).expect("save");
    let bytes = std::fs::read(&path).expect("read");
    std::fs::write(&path, &bytes[..bytes.len() - 100]).expect("write");
    let mut other = Sac::new(sac_config(), O, A, 1).expect("sac");
    let err = load(&path, &mut [&mut other]).expect_err("truncated");
    assert!(err.to_string().contains(&path.display().to_string()), "{err}");
    match err.cause() {
        CheckpointError::Truncated { name, .. } => assert!(!name.is_empty()),
        e => panic!("unexpected error {e}"),
    }
    assert!(err.to_string().contains('`'), "{err}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn shape_mismatch_is_rejected_naming_the_tensor() {
    let sac = Sac::new(sac_config(), O, A, 1).expect("sac");
    let path = tmp("shape");
    save(&path, &[&sac], HashMap::new()).expect("save");
    let wider = SacConfig { critic_hidden: vec![17, 32], ..sac_config() };
    let mut other = Sac::new(wider, O, A, 1).expect("sac");
    let err = load(&path, &mut [&mut other]).expect_err("mismatch");
    assert!(
        matches!(err.cause(), CheckpointError::Mismatch { name, .. } if name == "qf1.l0.weight"),
        "{err}"
    );
    assert!(err.to_string().contains("qf1.l0.weight"), "{err}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn exported_policies_act_like_their_agents() {
    use hexapod_rl::{ExportedPolicy, Policy, Ppo, PpoConfig};
    let rb = random_replay();
    let obs: Vec<f32> = rb.obs[..4 * O].to_vec();
    let (mut want, mut got) = (vec![0.0; 4 * A], vec![0.0; 4 * A]);
    let mut sac = Sac::new(sac_config(), O, A, 1).expect("sac");
    train_sac(&mut sac, &rb, 20);
    let path = tmp("policy-sac");
    sac.export_policy(&path, serde_json::json!({"action_scale": "joint limits"})).expect("export");
    let mut pol = ExportedPolicy::load(&path).expect("load");
    sac.act_deterministic(&obs, 4, &mut want);
    pol.act_deterministic(&obs, 4, &mut got);
    assert_eq!(want, got);
    assert_eq!(pol.meta.extra["action_scale"], "joint limits");

    let mut ppo = Ppo::new(PpoConfig { num_steps: 8, ..PpoConfig::default() }, O, A, 1).expect("ppo");
    ppo.obs_norm.update(&rb.obs[..100 * O], 100);
    ppo.export_policy(&path, serde_json::Value::Null).expect("export");
    let mut pol = ExportedPolicy::load(&path).expect("load");
    ppo.act_deterministic(&obs, 4, &mut want);
    pol.act_deterministic(&obs, 4, &mut got);
    for (w, g) in want.iter().zip(&got) {
        assert!((w - g).abs() < 1e-5, "{w} vs {g}");
    }
    std::fs::remove_file(&path).ok();
}

#[test]
fn larger_batch_than_configured_grows_buffers() {
    let rb = random_replay();
    let mut sac = Sac::new(sac_config(), O, A, 1).expect("sac");
    let mut b = Batch::new(100, O, A);
    rb.sample(&mut sac.rng, &mut b);
    let l = sac.update(&b);
    assert!(l.critic.qf1_loss.is_finite());
    let cfg = Td3Config {
        replay: ReplayConfig { batch_size: 8, ..ReplayConfig::default() },
        ..Td3Config::default()
    };
    let mut td3 = Td3::new(cfg, O, A, 1).expect("td3");
    assert!(td3.update(&b).critic.qf1_loss.is_finite());
}
