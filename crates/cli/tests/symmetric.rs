//! `hexapod eval --symmetric`: the shipped blind policy averaged with its mirror image acts
//! otherwise than the policy alone, names itself, and is refused for a scripted controller.

use std::path::PathBuf;
use std::process::{Command, Output};

fn hexapod(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hexapod")).args(args).output().expect("run hexapod")
}

fn eval_walk(dir: &std::path::Path, name: &str, extra: &[&str]) -> serde_json::Value {
    let blind = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../policies/blind");
    let json = dir.join(name);
    let mut args = vec!["eval", "--policy", blind.to_str().unwrap_or_default(), "--task", "walk"];
    args.extend(["--episodes", "1", "--seed", "7", "--json", json.to_str().unwrap_or_default()]);
    args.extend(extra);
    let out = hexapod(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse")
}

#[test]
fn the_symmetric_policy_names_itself_and_acts_otherwise() {
    let d = std::env::temp_dir().join(format!("hexapod-cli-{}-symmetric", std::process::id()));
    std::fs::create_dir_all(&d).expect("dir");
    let plain = eval_walk(&d, "plain.json", &[]);
    let sym = eval_walk(&d, "sym.json", &["--symmetric"]);
    assert_eq!(sym["controller"], "sac-history-symmetric");
    assert_eq!(sym["actor_inputs"], plain["actor_inputs"], "it reads what the policy reads");
    let y = |v: &serde_json::Value| v["episodes"][0]["lateral_deviation_max_m"].as_f64().unwrap_or(f64::NAN);
    assert!(y(&plain).is_finite() && y(&sym).is_finite());
    assert_ne!(y(&plain), y(&sym), "the average acts otherwise than the policy alone");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_scripted_controller_cannot_be_symmetrized() {
    let out =
        hexapod(&["eval", "--controller", "tripod", "--task", "walk", "--episodes", "1", "--symmetric"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("--symmetric") && !err.contains("panicked"), "{err}");
}
