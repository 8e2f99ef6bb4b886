//! What the training tests share: the blind recipe shrunk to seconds, and a fresh scratch folder.

use std::path::{Path, PathBuf};

use hexapod_train::TrainConfig;

/// `configs/blind.toml` for `total` env steps: updates from `starts` (a replay of ten times
/// that), a checkpoint and a one-episode evaluation every `every` steps, 2-s episodes.
pub fn quick_blind(total: u64, starts: u64, every: u64) -> TrainConfig {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/blind.toml");
    let mut cfg = TrainConfig::load(&path).expect("blind config");
    cfg.total_steps = total;
    cfg.sac.replay.learning_starts = starts;
    cfg.sac.replay.buffer_size = 10 * starts as usize;
    cfg.checkpoint_every = every;
    cfg.eval_every = every;
    cfg.eval_episodes = 1;
    cfg.env.episode_seconds = Some(2.0);
    cfg
}

/// An empty path under the temp folder, unique to `prefix`, `tag` and this process.
pub fn fresh_dir(prefix: &str, tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hexapod-{prefix}-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The column where `policy`'s frame holds the obstacle slice (its recorded layout).
#[allow(dead_code)] // used by the guide and DAgger tests, not by every test file
pub fn obstacle_start(policy: &hexapod_rl::export::ExportedPolicy) -> usize {
    let slices = policy.meta.extra["obs_layout"]["slices"].as_array().expect("layout");
    let s = slices.iter().find(|s| s["name"] == "obstacle").expect("obstacle slice");
    s["range"]["start"].as_u64().expect("start") as usize
}
