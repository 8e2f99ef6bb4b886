//! `hexapod eval --terrain-set`: a task's terrain with some parameters changed, recorded in the
//! eval file; bad keys and values are clean errors naming them.

use std::path::PathBuf;
use std::process::{Command, Output};

fn hexapod(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hexapod")).args(args).output().expect("run hexapod")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hexapod-eval-terrain-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("dir");
    d
}

fn eval(dir: &std::path::Path, name: &str, task: &str, extra: &[&str]) -> serde_json::Value {
    let json = dir.join(name);
    let mut args = vec!["eval", "--task", task, "--episodes", "1", "--seed", "5"];
    args.extend(extra);
    args.extend(["--json", json.to_str().unwrap_or_default()]);
    let out = hexapod(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse")
}

fn assert_clean_error(out: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "succeeded: {err}");
    assert!(!err.contains("panicked"), "panic: {err}");
    assert!(err.contains(needle), "error does not mention `{needle}`: {err}");
}

#[test]
fn a_terrain_override_changes_the_ground_and_is_recorded() {
    let d = tmp("pit");
    let tripod = ["--controller", "tripod"];
    let own = eval(&d, "own.json", "avoid-pit", &tripod);
    let wide = eval(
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
    let d = tmp("course");
    let blind = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../policies/blind");
    let policy = ["--policy", blind.to_str().unwrap_or_default()];
    let own = eval(&d, "own.json", "mixed", &policy);
    let wide = eval(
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
