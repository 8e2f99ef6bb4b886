//! `hexapod replay` end to end: page size on 10-s episodes, determinism, eval folders, bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use hexapod_eval::Trace;
use hexapod_replay::{BodyFrames, MAX_PAGE_BYTES};

fn hexapod(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hexapod")).args(args).output().expect("run hexapod")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hexapod-replay-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap_or_default()
}

fn ok(out: &Output) {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// The page's data blob.
fn blob(html: &str) -> serde_json::Value {
    let start = html.find("type=\"application/json\">").expect("data element") + 24;
    let end = start + html[start..].find("</script>").expect("end of data");
    serde_json::from_str(&html[start..end]).expect("data JSON")
}

fn policies() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../policies")
}

#[test]
fn ten_second_episodes_stay_under_the_size_limit_and_repeat_exactly() {
    let d = tmp("size");
    let (a, b) = (d.join("a.html"), d.join("b.html"));
    let walk = policies().join("walk");
    for out in [&a, &b] {
        ok(&hexapod(&["replay", "--policy", s(&walk), "--controller", "tripod", "--out", s(out)]));
    }
    let html = std::fs::read_to_string(&a).expect("page");
    assert!(html.len() < MAX_PAGE_BYTES, "{} bytes for two 10-s episodes", html.len());
    assert_eq!(std::fs::read(&b).expect("page"), html.as_bytes(), "same command, different page");
    let v = blob(&html);
    assert_eq!(v["duration"].as_f64(), Some(10.0), "a walk episode lasts 10 s");
    let runs = v["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 2);
    for r in runs {
        assert_eq!(r["frames"].as_u64(), Some(501), "reset + 500 control steps for {}", r["name"]);
    }
    assert_eq!(v["terrains"].as_array().map(Vec::len), Some(1), "both runs on one terrain");
    assert_eq!(
        (v["terrains"][0]["rows"].as_u64(), v["terrains"][0]["cols"].as_u64()),
        (Some(201), Some(301))
    );
    assert!(no_external_resource(&html), "page loads an external file");
    let _ = std::fs::remove_dir_all(&d);
}

/// No element that loads a file (the browser test watches the requests themselves).
fn no_external_resource(html: &str) -> bool {
    !html.contains("<script src") && !html.contains("<link ") && !html.contains("<img ")
}

#[test]
fn eval_folder_records_body_poses_at_the_trace_instants() {
    let d = tmp("evaldir");
    let ev = d.join("ev");
    ok(&hexapod(&[
        "eval",
        "--controller",
        "tripod",
        "--task",
        "avoid-pit",
        "--episodes",
        "1",
        "--out-dir",
        s(&ev),
    ]));
    let frames = BodyFrames::read_csv(&ev.join("bodies.csv")).expect("bodies.csv");
    let trace = Trace::read_csv(&ev.join("trace.csv")).expect("trace.csv");
    assert_eq!(frames.len(), trace.rows.len() + 1, "one frame at reset, then one per step");
    assert_eq!(frames.t[0], 0.0);
    for (k, row) in trace.rows.iter().enumerate() {
        assert_eq!(frames.t[k + 1], row.t);
        let torso = frames.pose(k + 1, 0);
        for i in 0..3 {
            assert!(
                (f64::from(torso[i]) - row.pos[i]).abs() < 1e-5,
                "step {k}: torso {torso:?} vs {:?}",
                row.pos
            );
        }
    }
    let page = d.join("p.html");
    ok(&hexapod(&["replay", "--eval-dir", s(&ev), "--out", s(&page)]));
    let v = blob(&std::fs::read_to_string(&page).expect("page"));
    let last = trace.rows.last().map(|r| r.t).unwrap_or_default();
    assert!((v["duration"].as_f64().unwrap_or_default() - last).abs() < 1e-9, "slider end = episode length");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_input_gives_one_line_errors() {
    let d = tmp("bad");
    let check = |args: &[&str], needle: &str| {
        let out = hexapod(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && !err.contains("panicked") && err.contains(needle),
            "{args:?}: {err}"
        );
    };
    check(&["replay", "--out", s(&d.join("x.html"))], "nothing to replay");
    check(&["replay", "--controller", "tripod", "--layout", "grid"], "--layout `grid`");
    check(&["replay", "--controller", "walker"], "walker");
    let ev = d.join("old");
    ok(&hexapod(&["eval", "--controller", "tripod", "--episodes", "1", "--out-dir", s(&ev)]));
    std::fs::remove_file(ev.join("bodies.csv")).expect("remove");
    check(&["replay", "--eval-dir", s(&ev)], "bodies.csv");
    let _ = std::fs::remove_dir_all(&d);
}
