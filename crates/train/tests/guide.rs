//! Guided exploration (`[guide]`): a privileged policy drives the encounters with an obstacle it
//! draws, only those and only while its share lasts; a guided SAC run repeats for a seed, differs
//! from the unguided one, and refuses a guide that does not fit with the file and key named.

mod common;

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use hexapod_rl::export::ExportedPolicy;
use hexapod_train::config::ActorChoice;
use hexapod_train::driver::RunFiles;
use hexapod_train::guide::{Guide, GuideConfig};
use hexapod_train::teacher::ObstacleCols;
use hexapod_train::{train, Algo, TrainConfig};

fn quick(total: u64) -> TrainConfig {
    common::quick_blind(total, 100, 300)
}

fn dir(tag: &str) -> PathBuf {
    common::fresh_dir("guide", tag)
}

/// A privileged policy over the whole frame, as the recipe's teacher.
fn guide_policy(tag: &str) -> PathBuf {
    let d = dir(&format!("policy-{tag}"));
    let cfg = TrainConfig { actor: ActorChoice::Config, ..quick(200) };
    train(&cfg, &d, false, &AtomicBool::new(false)).expect("guide policy");
    RunFiles::new(&d).policy_last
}

#[test]
fn the_guide_drives_the_encounters_it_draws_and_nothing_else() {
    let p = guide_policy("a");
    let mut policy = ExportedPolicy::load(&p).expect("policy");
    let (frame, a, k) = (policy.meta.obs_dim, policy.meta.act_dim, common::obstacle_start(&policy));
    // Rows wider than the frame, as the blind actor's (frame ‖ window): the guide reads the frame.
    let row = frame + 7;
    let mut rows: Vec<f32> = (0..3 * row).map(|i| ((i % 13) as f32 * 0.3).sin() * 0.5).collect();
    rows[k..k + 2].copy_from_slice(&[-1.0, 0.3]); // a pit's edge 0.3 m away: near
    rows[row + k..row + k + 2].copy_from_slice(&[1.0, 2.0]); // a hill 2 m away: far
    rows[2 * row + k..2 * row + k + 2].copy_from_slice(&[0.0, 0.0]); // bare ground
    let mut want = vec![0.0; a];
    policy.act_rows(&rows[..frame], 1, &mut want);
    let cols = ObstacleCols { kind: k, distance: k + 1 };
    let cfg =
        GuideConfig { policy: Some(p.clone()), share: 1.0, decay_steps: 1000, near_m: 0.5, teacher: None };
    let mut guide = Guide::new(ExportedPolicy::load(&p).expect("policy"), cols, cfg.clone(), 3);
    let mut out = vec![9.0; 3 * a];
    guide.overwrite(&rows, 3, &mut out, 0);
    assert_eq!(&out[..a], &want[..], "the near row is the guide's");
    assert!(out[a..].iter().all(|&v| v == 9.0), "far and bare rows keep the actor's action");
    assert_eq!(guide.guided_steps(), 1);
    // Past the decay no encounter is guided; one begun while the share lasted goes on.
    guide.overwrite(&rows, 3, &mut out, 5000);
    assert_eq!(guide.guided_steps(), 2, "an encounter drawn earlier goes on");
    let mut late = Guide::new(ExportedPolicy::load(&p).expect("policy"), cols, cfg, 3);
    let mut out = vec![9.0; 3 * a];
    late.overwrite(&rows, 3, &mut out, 5000);
    assert!(out.iter().all(|&v| v == 9.0), "no share left: no guide");
    assert_eq!(late.guided_steps(), 0);
    let _ = std::fs::remove_dir_all(p.parent().expect("run"));
}

fn guided_cfg(policy: &Path) -> TrainConfig {
    let mut cfg = quick(300);
    cfg.guide = GuideConfig {
        policy: Some(policy.to_path_buf()),
        share: 1.0,
        decay_steps: 10_000,
        near_m: 5.0,
        teacher: None,
    };
    cfg
}

#[test]
fn a_guided_run_repeats_for_a_seed_and_logs_what_the_guide_drove() {
    let p = guide_policy("b");
    let (a, b, plain) = (dir("run-a"), dir("run-b"), dir("run-plain"));
    for d in [&a, &b] {
        let s = train(&guided_cfg(&p), d, false, &AtomicBool::new(false)).expect("guided");
        assert_eq!(s.env_steps, 300);
    }
    train(&quick(300), &plain, false, &AtomicBool::new(false)).expect("plain");
    let bytes = |d: &Path| std::fs::read(RunFiles::new(d).policy_last).expect("read");
    assert_eq!(bytes(&a), bytes(&b), "same seed, same guided run");
    assert_ne!(bytes(&a), bytes(&plain), "the guide must act");
    let events = std::fs::read_to_string(a.join("events.jsonl")).expect("events");
    let guided: Vec<u64> = events
        .lines()
        .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
        .filter(|v| v["event"] == "guide")
        .filter_map(|v| v["guided_steps"].as_u64())
        .collect();
    assert!(guided.last().is_some_and(|&g| g > 0 && g <= 200), "guided steps after warm-up: {guided:?}");
    for d in [a, b, plain, p.parent().expect("run").to_path_buf()] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn a_guide_that_does_not_fit_is_refused_by_file_and_key() {
    let missing = Path::new("/nonexistent/guide.safetensors");
    let e =
        train(&guided_cfg(missing), &dir("missing"), false, &AtomicBool::new(false)).expect_err("no file");
    assert!(e.to_string().contains("/nonexistent/guide.safetensors"), "{e}");
    // A blind policy keeps a window: it cannot read the frame alone.
    let blind = dir("blind");
    train(&quick(200), &blind, false, &AtomicBool::new(false)).expect("blind sac");
    let p = RunFiles::new(&blind).policy_last;
    let e = train(&guided_cfg(&p), &dir("windowed"), false, &AtomicBool::new(false)).expect_err("windowed");
    let msg = e.to_string();
    assert!(msg.contains("guide.policy") && msg.contains("policy_last.safetensors"), "{msg}");
    let mut cfg = guided_cfg(&p);
    cfg.algo = Algo::Td3;
    cfg.actor = ActorChoice::Config;
    assert!(cfg.validate().is_err_and(|e| e.contains("guide.policy")), "only SAC takes a guide");
    cfg.algo = Algo::Sac;
    cfg.guide.share = 2.0;
    assert!(cfg.validate().is_err_and(|e| e.contains("guide.share")));
    let e = train(&cfg, &dir("share"), false, &AtomicBool::new(false)).expect_err("share");
    assert!(e.to_string().contains("guide.share"), "{e}");
    let _ = std::fs::remove_dir_all(blind);
}
