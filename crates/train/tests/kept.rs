//! Kept checkpoint policies and their average: written at every checkpoint, the average is the
//! mean of the latest kept ones, and keeping them changes nothing the run learns.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use hexapod_rl::average::average_policy_files;
use hexapod_train::driver::RunFiles;
use hexapod_train::kept::{kept_average, kept_policy, kept_steps};
use hexapod_train::{train, TrainConfig};

fn quick(keep: bool, average: usize) -> TrainConfig {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/sac_walk_quick.toml");
    let mut cfg = TrainConfig::load(&path).expect("quick config");
    cfg.total_steps = 900;
    cfg.sac.replay.learning_starts = 300;
    cfg.checkpoint_every = 300;
    cfg.eval_every = 0;
    cfg.env.episode_seconds = Some(2.0);
    cfg.keep_checkpoint_policies = keep;
    cfg.policy_average = average;
    cfg
}

fn run(name: &str, cfg: &TrainConfig) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hexapod-kept-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    train(cfg, &dir, false, &AtomicBool::new(false)).expect("train");
    dir
}

#[test]
fn every_checkpoint_is_kept_and_the_latest_three_are_averaged() {
    let dir = run("avg", &quick(true, 3));
    assert_eq!(kept_steps(&dir).expect("list"), vec![300, 600, 900]);
    for s in [300, 600] {
        assert!(!kept_average(&dir, s).exists(), "{s}: fewer than three kept, no average");
    }
    // Reference: the same mean computed from the kept files.
    let inputs: Vec<PathBuf> = [300, 600, 900].iter().map(|&s| kept_policy(&dir, s)).collect();
    let refs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    let reference = dir.join("reference.safetensors");
    average_policy_files(&refs, &reference).expect("average");
    let read = |p: &Path| std::fs::read(p).expect("read");
    assert_eq!(read(&kept_average(&dir, 900)), read(&reference));
    assert_eq!(read(&RunFiles::new(&dir).policy_avg), read(&reference));
    assert_eq!(read(&kept_policy(&dir, 900)), read(&RunFiles::new(&dir).policy_last));

    // Keeping and averaging change nothing the run learns.
    let plain = run("plain", &quick(false, 0));
    assert_eq!(read(&RunFiles::new(&plain).policy_last), read(&RunFiles::new(&dir).policy_last));
    assert!(kept_steps(&plain).expect("list").is_empty());
    let _ = (std::fs::remove_dir_all(&dir), std::fs::remove_dir_all(&plain));
}

#[test]
fn averaging_without_keeping_is_refused_naming_the_key() {
    let e = quick(false, 3).validate().expect_err("refused");
    assert!(e.contains("keep_checkpoint_policies"), "{e}");
}
