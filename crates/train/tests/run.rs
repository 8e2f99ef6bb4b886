//! A quick SAC run on the walk task writes every artefact; resume continues its counters.

use std::path::Path;
use std::sync::atomic::AtomicBool;

use hexapod_train::driver::RunFiles;
use hexapod_train::{train, TrainConfig};

fn quick(total: u64) -> TrainConfig {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs/sac_walk_quick.toml");
    let mut cfg = TrainConfig::load(&path).expect("quick config");
    cfg.total_steps = total;
    cfg.sac.replay.learning_starts = 500;
    cfg.checkpoint_every = 1000;
    cfg.eval_every = 1000;
    cfg.eval_episodes = 1;
    cfg.env.episode_seconds = Some(2.0);
    cfg
}

#[test]
fn quick_sac_run_writes_logs_checkpoint_config_and_resumes() {
    let dir = std::env::temp_dir().join(format!("hexapod-run-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let stop = AtomicBool::new(false);
    let s = train(&quick(1500), &dir, false, &stop).expect("train");
    assert_eq!(s.env_steps, 1500);
    // One update per env step from step 500 (learning_starts) on, that step included.
    assert_eq!(s.updates, 1001);
    let f = RunFiles::new(&dir);
    for p in [&f.config, &f.checkpoint, &f.state, &f.policy_last, &f.policy_best, &f.eval_best] {
        assert!(p.is_file() && std::fs::metadata(p).map(|m| m.len()).unwrap_or(0) > 0, "{}", p.display());
    }
    let rows = hexapod_log::read_csv_scalars(&dir.join("scalars.csv")).expect("csv");
    assert!(rows.iter().any(|(_, t, _)| t == "charts/episode_return"));
    assert!(rows.iter().any(|(_, t, _)| t == "losses/critic_loss" || t.starts_with("losses/")));
    assert!(rows.iter().any(|(_, t, _)| t == "reward/speed"));
    let events = hexapod_log::find_event_files(&dir).expect("event files");
    assert_eq!(events.len(), 1);
    assert!(!hexapod_log::read_events(&events[0]).expect("events").is_empty());

    // A second fresh run into the same folder is refused (never overwrite a run).
    assert!(train(&quick(1500), &dir, false, &stop).is_err());

    // Resume with a larger budget: counters continue from the checkpoint.
    let resumed = train(&quick(2500), &dir, true, &stop).expect("resume");
    assert_eq!(resumed.env_steps, 2500);
    assert_eq!(resumed.updates, 2001);
    assert!(resumed.wall_s >= s.wall_s);
    // The time split carries over the resumption and never exceeds the wall-clock time.
    for (sum, part) in [(&s, "first"), (&resumed, "resumed")] {
        let t = &sum.time;
        let parts = [
            t.train_loop.act_s,
            t.train_loop.env_s,
            t.train_loop.update_s,
            t.train_loop.store_s,
            t.eval_s,
            t.checkpoint_s,
        ];
        assert!(parts.iter().all(|&x| x > 0.0), "{part}: {t:?}");
        assert_eq!(t.train_loop.overlapped_s, 0.0, "{part}: the quick config does not overlap");
        assert!(
            t.train_loop.total_s() + t.eval_s + t.checkpoint_s <= sum.wall_s,
            "{part}: {t:?} vs {}",
            sum.wall_s
        );
    }
    assert!(resumed.time.train_loop.update_s > s.time.train_loop.update_s);
    assert!(resumed.time.eval_s > s.time.eval_s);
    let saved: hexapod_train::RunSummary =
        serde_json::from_str(&std::fs::read_to_string(&f.state).expect("state")).expect("state json");
    assert_eq!(saved.time, resumed.time);
    let _ = std::fs::remove_dir_all(&dir);
}
