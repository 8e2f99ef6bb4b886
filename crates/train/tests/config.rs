//! Every experiment config parses; bad configs are rejected with the key named.

use std::path::Path;

use hexapod_train::TrainConfig;

fn configs_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs")
}

#[test]
fn every_config_in_configs_parses_and_validates() {
    let mut n = 0;
    for entry in std::fs::read_dir(configs_dir()).expect("configs/") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "toml") {
            let cfg = TrainConfig::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let name = path.file_stem().and_then(|s| s.to_str()).unwrap_or_default();
            // The recipes named after what they make rather than their algorithm.
            let algo_named = name.starts_with(cfg.algo.name()) || name.starts_with("blind");
            assert!(algo_named, "{name} is not an {} config", cfg.algo.name());
            n += 1;
        }
    }
    assert_eq!(n, 33, "3 algorithms × 3 tasks × (full, quick), SAC with the gait prior on each task, with the pit reflex, the 3 algorithms with the reflex on the short-step gait, PPO and TD3 in the slope prior setup, the shipped walk and pit recipes, the blind all-terrain recipe, its continuation with the stall term (archived), its fine-tune under randomisation and its full run under randomisation");
}

fn err(text: &str) -> String {
    match TrainConfig::from_toml(text, Path::new("bad.toml")) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn unknown_key_is_named() {
    let e = err("algo = \"sac\"\ntotal_stepz = 5\n");
    assert!(e.contains("total_stepz") && e.contains("bad.toml"), "{e}");
    let e = err("[env]\nv_targt = 0.4\n");
    assert!(e.contains("v_targt"), "{e}");
}

#[test]
fn wrong_type_is_named() {
    let e = err("eval_episodes = \"five\"\n");
    assert!(e.contains("eval_episodes"), "{e}");
}

#[test]
fn negative_or_zero_step_count_is_named() {
    let e = err("total_steps = -5\n");
    assert!(e.contains("total_steps"), "{e}");
    let e = err("checkpoint_every = 0\n");
    assert!(e.contains("checkpoint_every"), "{e}");
    let e = err("[env]\nv_target = -1.0\n");
    assert!(e.contains("v_target"), "{e}");
}

#[test]
fn resolved_config_round_trips() {
    let cfg = TrainConfig::default();
    let text = cfg.to_toml().expect("toml");
    assert_eq!(TrainConfig::from_toml(&text, Path::new("resolved.toml")).expect("parse"), cfg);
}
