//! The blind recipe (`configs/blind.toml`) in miniature: it trains, its policy reads no
//! privileged slice, keeps its own window so that it acts the same step by step as on the rows
//! training stored, and a fixed seed gives the same weights.

mod common;

use std::path::Path;
use std::sync::atomic::AtomicBool;

use hexapod_rl::export::ExportedPolicy;
use hexapod_rl::{Policy, StepBatch, VecEnv};
use hexapod_train::adapter::RlEnv;
use hexapod_train::blind::NOT_SENSED;
use hexapod_train::driver::RunFiles;
use hexapod_train::{train, TrainConfig};

fn quick(total: u64) -> TrainConfig {
    common::quick_blind(total, 200, 400)
}

fn run(tag: &str, total: u64) -> std::path::PathBuf {
    let dir = common::fresh_dir("blind", tag);
    train(&quick(total), &dir, false, &AtomicBool::new(false)).expect("train");
    dir
}

#[test]
fn blind_policy_reads_no_privileged_slice_and_acts_alike_step_by_step_and_on_rows() {
    let dir = run("act", 400);
    let mut policy = ExportedPolicy::load(&RunFiles::new(&dir).policy_last).expect("policy");
    let inputs: Vec<String> =
        serde_json::from_value(policy.meta.extra["actor_inputs"].clone()).expect("list");
    assert!(!inputs.is_empty());
    for name in &inputs {
        let base = name.trim_start_matches("history/");
        assert!(!NOT_SENSED.contains(&base), "the actor reads `{name}`");
    }
    let h = policy.meta.history.clone().expect("a history policy");
    assert_eq!(policy.meta.act_dim, 21, "18 residuals and 3 steering entries");

    // Rows as training builds them (the adapter's windows), over a whole episode and a reset.
    let cfg = quick(400);
    let mut env = RlEnv::new(&cfg.env, 1, 1).expect("env").with_history(h);
    let (d, a) = (env.obs_dim(), env.act_dim());
    let frame = policy.frame_dim();
    let mut obs = vec![0.0; d];
    env.reset(7, &mut obs).expect("reset");
    let mut out = StepBatch::new(1, d);
    let (mut rows, mut step_actions) = (Vec::new(), Vec::new());
    let mut act = vec![0.0; a];
    policy.reset_memory();
    for _ in 0..150 {
        rows.extend_from_slice(&obs);
        policy.act_deterministic(&obs[..frame], 1, &mut act);
        step_actions.extend_from_slice(&act);
        env.step(&act, &mut out).expect("step");
        if out.done(0) {
            policy.reset_memory();
        }
        obs.copy_from_slice(&out.obs);
    }
    let n = rows.len() / d;
    let mut batch_actions = vec![0.0; n * a];
    policy.act_rows(&rows, n, &mut batch_actions);
    let worst = step_actions.iter().zip(&batch_actions).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max);
    assert!(worst < 1e-6, "step-by-step and batched actions differ by {worst}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn same_seed_same_blind_weights() {
    let (x, y) = (run("det-a", 300), run("det-b", 300));
    let read = |d: &Path| std::fs::read(RunFiles::new(d).policy_last).expect("policy");
    assert_eq!(read(&x), read(&y), "a fixed seed must give identical weights");
    let _ = (std::fs::remove_dir_all(&x), std::fs::remove_dir_all(&y));
}

#[test]
fn the_training_bench_times_the_blind_actor_and_its_window() {
    let b = hexapod_train::bench::bench_train(&quick(0), 20, 1).expect("bench");
    assert_eq!(b.actor, "blind");
    for r in [
        &b.train_env_steps_per_s,
        &b.overlapped_env_steps_per_s,
        &b.learner_updates_per_s,
        &b.env_steps_per_s,
    ] {
        assert!(r.median.is_finite() && r.median > 0.0, "{b:?}");
    }
}
