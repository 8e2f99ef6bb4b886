//! The `hexapod` binary end to end: bad input, Ctrl-C during training, eval + report, eval on
//! a changed terrain (`--terrain-set`).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn hexapod(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hexapod")).args(args).output().expect("run hexapod")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hexapod-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn configs() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs")
}

fn assert_clean_error(out: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "succeeded: {err}");
    assert!(!err.contains("panicked"), "panic: {err}");
    assert!(err.contains(needle), "error does not mention `{needle}`: {err}");
}

#[test]
fn bad_input_gives_one_line_errors_and_no_partial_files() {
    let d = tmp("bad");
    std::fs::create_dir_all(&d).expect("dir");
    let out = hexapod(&["model", "export", "--out", "/nonexistent-dir/x.xml"]);
    assert_clean_error(&out, "/nonexistent-dir/x.xml");
    assert_clean_error(&hexapod(&["frobnicate"]), "frobnicate");
    assert_clean_error(&hexapod(&["gait", "--set", "stride=abc"]), "stride");
    assert_clean_error(
        &hexapod(&["terrain", "--kind", "pit", "--out", "x.png", "--set", "pit.depth_m=-1"]),
        "pit.depth_m",
    );
    let bad = d.join("bad.toml");
    std::fs::write(&bad, "algo = \"sac\"\ntotal_stepz = 3\n").expect("write");
    let out = hexapod(&[
        "train",
        "--config",
        bad.to_str().unwrap_or_default(),
        "--out",
        d.join("run").to_str().unwrap_or_default(),
    ]);
    assert_clean_error(&out, "total_stepz");
    // A folder where a policy file is expected: the cause is printed once.
    let out = hexapod(&["policy", "check", d.to_str().unwrap_or_default()]);
    assert_clean_error(&out, "Is a directory");
    assert_eq!(String::from_utf8_lossy(&out.stderr).matches("Is a directory").count(), 1);
    assert!(!d.join("run").exists(), "a rejected config must not create the run folder");
    let entries: Vec<_> =
        std::fs::read_dir(&d).expect("dir").filter_map(|e| e.ok()).map(|e| e.file_name()).collect();
    assert!(entries.iter().all(|n| !n.to_string_lossy().ends_with(".part")), "{entries:?}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn sigint_during_training_leaves_a_complete_loadable_checkpoint() {
    let d = tmp("kill");
    let cfg = configs().join("sac_walk_quick.toml");
    let mut child = Command::new(env!("CARGO_BIN_EXE_hexapod"))
        .args([
            "train",
            "--config",
            cfg.to_str().unwrap_or_default(),
            "--out",
            d.to_str().unwrap_or_default(),
        ])
        .args(["--set", "total_steps=1000000", "--set", "checkpoint_every=1000000"])
        .spawn()
        .expect("spawn");
    // Wait until the run is past its first evaluation (it is learning), then interrupt.
    let t0 = Instant::now();
    while !d.join("eval_best.json").exists() && t0.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(200));
    }
    let pid = child.id().to_string();
    let status = Command::new("kill").args(["-INT", &pid]).status().expect("kill");
    assert!(status.success());
    let exit = child.wait().expect("wait");
    assert!(exit.success(), "interrupted run must exit cleanly: {exit:?}");
    let state: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("checkpoint.json")).expect("state"))
            .expect("json");
    assert_eq!(state["stopped"], true);
    let steps = state["env_steps"].as_u64().expect("steps");
    assert!(steps > 0 && steps < 1_000_000);
    // The checkpoint loads: resuming with a budget just above continues from it.
    let out = hexapod(&[
        "train",
        "--resume",
        d.to_str().unwrap_or_default(),
        "--set",
        &format!("total_steps={}", steps + 10),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn eval_and_report_produce_every_figure() {
    let d = tmp("report");
    for task in ["walk", "avoid-pit", "avoid-slope"] {
        let dir = d.join(format!("evals/{task}"));
        let out =
            hexapod(&["eval", "--controller", "tripod", "--task", task, "--episodes", "2", "--seed", "5"]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let out = hexapod(&[
            "eval",
            "--controller",
            "tripod",
            "--task",
            task,
            "--episodes",
            "1",
            "--out-dir",
            dir.to_str().unwrap_or_default(),
        ]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    }
    let cfg = configs().join("sac_walk_quick.toml");
    let run = d.join("run");
    let out = hexapod(&[
        "train",
        "--config",
        cfg.to_str().unwrap_or_default(),
        "--out",
        run.to_str().unwrap_or_default(),
        "--set",
        "total_steps=1200",
        "--set",
        "sac.replay.learning_starts=1000",
        "--set",
        "eval_every=0",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rep = d.join("report");
    let out = hexapod(&["report", d.to_str().unwrap_or_default(), "--out", rep.to_str().unwrap_or_default()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let figs = [
        "fig08_training",
        "fig09_speed",
        "fig10_vertical_acc",
        "fig11_roll",
        "fig12_pitch",
        "fig13_path_walk",
        "fig14_path_pit",
        "fig15_path_slope",
    ];
    for f in figs {
        for ext in ["png", "svg"] {
            let p = rep.join(format!("{f}.{ext}"));
            assert!(std::fs::metadata(&p).map(|m| m.len() > 1000).unwrap_or(false), "{}", p.display());
        }
    }
    assert!(std::fs::read_to_string(rep.join("report.md")).expect("md").contains("paper"));
    let _ = std::fs::remove_dir_all(&d);
}

/// The scripted reflex walks the short-step gait unless `--preset` names another, and its eval
/// file says which; an unknown preset is a clean error.
#[test]
fn reflex_eval_defaults_to_the_short_gait_and_names_it() {
    let d = tmp("reflex");
    std::fs::create_dir_all(&d).expect("dir");
    let run = |preset: Option<&str>| {
        let json = d.join(format!("{}.json", preset.unwrap_or("default")));
        let mut args =
            vec!["eval", "--controller", "reflex", "--task", "avoid-pit", "--episodes", "1", "--seed", "5"];
        args.extend(preset.map(|p| ["--preset", p]).into_iter().flatten());
        args.extend(["--json", json.to_str().unwrap_or_default()]);
        let out = hexapod(&args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse");
        (v["policy"].as_str().unwrap_or_default().to_string(), v["episodes"][0]["distance_m"].as_f64())
    };
    let (default, brisk, fast) = (run(None), run(Some("brisk")), run(Some("fast")));
    assert_eq!(default, brisk, "the default is the brisk gait");
    assert!(default.0.contains("brisk") && fast.0.contains("fast"), "{default:?} {fast:?}");
    assert_ne!(default.1, fast.1, "the preset changes the walk");
    assert_clean_error(&hexapod(&["eval", "--controller", "reflex", "--preset", "bogus"]), "bogus");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn the_training_bench_takes_the_train_commands_overrides() {
    let cfg = configs().join("sac_walk_quick.toml");
    let cfg = cfg.to_str().unwrap_or_default();
    let base = ["bench", "train", "--config", cfg, "--steps", "5", "--repeats", "1", "--json"];
    let out = hexapod(&[&base[..], &["--set", "learner_threads=2"]].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(v["learner_threads"], 2);
    assert_eq!(v["task"], "walk");
    assert_clean_error(&hexapod(&[&base[..], &["--set", "learner_threadz=2"]].concat()), "learner_threadz");
}

/// `--controller handover` of a policy to itself walks as that policy does and says what it
/// is; a missing `--handover-to` and a near policy over other rows are clean errors.
#[test]
fn handover_eval_names_itself_and_refuses_what_it_cannot_switch() {
    let policies = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../policies");
    let (blind, walk) = (policies.join("blind"), policies.join("walk"));
    let (blind, walk) = (blind.to_str().unwrap_or_default(), walk.to_str().unwrap_or_default());
    let d = tmp("handover");
    std::fs::create_dir_all(&d).expect("dir");
    let run = |extra: &[&str], name: &str| {
        let json = d.join(name);
        let mut args =
            vec!["eval", "--task", "avoid-pit", "--episodes", "1", "--seed", "5", "--policy", blind];
        args.extend(extra);
        args.extend(["--json", json.to_str().unwrap_or_default()]);
        let out = hexapod(&args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse");
        v
    };
    let plain = run(&[], "plain.json");
    let handover = run(&["--controller", "handover", "--handover-to", blind], "handover.json");
    assert_eq!(plain["episodes"], handover["episodes"]);
    assert!(
        handover["policy"].as_str().unwrap_or_default().contains("within 0.8 m"),
        "{}",
        handover["policy"]
    );
    let no_near = ["eval", "--controller", "handover", "--policy", blind, "--episodes", "1"];
    assert_clean_error(&hexapod(&no_near), "--handover-to");
    let other_rows = ["eval", "--controller", "handover", "--policy", blind, "--handover-to", walk];
    assert_clean_error(&hexapod(&other_rows), "other rows");
    let _ = std::fs::remove_dir_all(&d);
}

/// One episode of `task` at seed 5 (with `extra`), its eval JSON read back from `dir/name`.
fn eval_one(dir: &std::path::Path, name: &str, task: &str, extra: &[&str]) -> serde_json::Value {
    let json = dir.join(name);
    let mut args = vec!["eval", "--task", task, "--episodes", "1", "--seed", "5"];
    args.extend(extra);
    args.extend(["--json", json.to_str().unwrap_or_default()]);
    let out = hexapod(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse")
}

#[test]
fn a_terrain_override_changes_the_ground_and_is_recorded() {
    let d = tmp("terrain-pit");
    std::fs::create_dir_all(&d).expect("dir");
    let tripod = ["--controller", "tripod"];
    let own = eval_one(&d, "own.json", "avoid-pit", &tripod);
    let wide = eval_one(
        &d,
        "wide.json",
        "avoid-pit",
        &[&tripod[..], &["--terrain-set", "pit.approach_width_m=0.3"]].concat(),
    );
    assert_eq!(own["obstacles"][0]["approach_width"], 0.25, "the pit task's own ring");
    assert_eq!(wide["obstacles"][0]["approach_width"], 0.3);
    assert_eq!(own["obstacles"][0]["centre"], wide["obstacles"][0]["centre"], "the same draw");
    assert!(own.get("terrain_overrides").is_none(), "{}", own["terrain_overrides"]);
    assert_eq!(wide["terrain_overrides"], serde_json::json!(["pit.approach_width_m=0.3"]));
    let _ = std::fs::remove_dir_all(&d);
}

/// A policy meets the task's own terrain, with the overrides on top (the course's ring here).
#[test]
fn a_policy_meets_the_tasks_terrain_with_the_overrides() {
    let d = tmp("terrain-course");
    std::fs::create_dir_all(&d).expect("dir");
    let blind = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../policies/blind");
    let policy = ["--policy", blind.to_str().unwrap_or_default()];
    let own = eval_one(&d, "own.json", "mixed", &policy);
    let wide = eval_one(
        &d,
        "wide.json",
        "mixed",
        &[&policy[..], &["--terrain-set", "pit.approach_width_m=0.25"]].concat(),
    );
    let rings = |v: &serde_json::Value| -> Vec<f64> {
        let obs = v["obstacles"][0]["obstacles"].as_array().cloned().unwrap_or_default();
        obs.iter().filter_map(|o| o["approach_width"].as_f64()).collect()
    };
    assert!(rings(&own).iter().all(|&w| w == 0.15), "{:?}", rings(&own));
    assert!(rings(&wide).iter().all(|&w| w == 0.25), "{:?}", rings(&wide));
    assert_eq!(own["episodes"][0]["steps"], 750, "the course's 15-s episode");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_terrain_overrides_are_clean_errors_naming_the_key() {
    let base = ["eval", "--controller", "tripod", "--task", "avoid-pit", "--episodes", "1"];
    assert_clean_error(&hexapod(&[&base[..], &["--terrain-set", "pit.depth_m=-1"]].concat()), "pit.depth_m");
    assert_clean_error(&hexapod(&[&base[..], &["--terrain-set", "pit.depthz=0.2"]].concat()), "depthz");
    assert_clean_error(&hexapod(&[&base[..], &["--terrain-set", "pit.depth_m"]].concat()), "key=value");
}
