//! Trace CSV round trip and errors, the summary's statistics, the eval JSON shape and the paper's data.

mod common;

use std::path::Path;

use common::{straight, trace_from};
use hexapod_eval::paper::PaperResults;
use hexapod_eval::{episode_metrics, summarise, EvalError, EvalFile, MetricParams, Obstacle, Task, Trace};

#[test]
fn trace_csv_round_trips_exactly() {
    let w = 7.3;
    let mut tr =
        trace_from(0.02, 50, 0.3, |t| [0.1 + t / 3.0, (w * t).sin(), 0.12, 1e-7 * t, -0.02, 0.4 * t, 0.01]);
    tr.fell = true;
    tr.rows[3].joints[17] = -1.234_567_890_123;
    let dir = std::env::temp_dir().join(format!("h-eval-trace-{}", std::process::id()));
    let path = dir.join("trace.csv");
    tr.write_csv(&path).expect("write");
    let back = Trace::read_csv(&path).expect("read");
    assert_eq!(back, tr);
    let text = std::fs::read_to_string(&path).expect("text");
    let header = text.lines().nth(1).expect("header");
    assert!(header.starts_with(
        "t_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,speed_mps,vert_acc_mps2,ground_z_m,foot0_x_m"
    ));
    assert!(header.ends_with("q17_rad"));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn malformed_trace_names_file_and_line() {
    let tr = straight(0.4, 0.0, 0.0, 0.0, 0.1);
    let mut text = tr.to_csv();
    text.push_str("1,2,oops\n");
    let err = Trace::from_csv(&text, Path::new("runs/x/trace.csv")).expect_err("bad row");
    let msg = err.to_string();
    assert!(msg.contains("runs/x/trace.csv") && msg.contains("line 9"), "{msg}");
    let err = Trace::from_csv("t_s,x_m\n", Path::new("a.csv")).expect_err("no meta");
    assert!(matches!(err, EvalError::TraceFormat { line: 1, .. }));
    let err = Trace::read_csv(Path::new("/nonexistent/trace.csv")).expect_err("missing");
    assert!(err.to_string().contains("/nonexistent/trace.csv"));
}

#[test]
fn summary_has_mean_std_interval_and_sums() {
    let p = MetricParams::default();
    let pit = Obstacle::Pit { centre: [1.5, 0.45], rim_radius: 0.4, approach_width: 0.0 };
    let eps: Vec<_> = [0.3, 0.4, 0.5]
        .iter()
        .map(|&v| {
            episode_metrics(&straight(v, 0.0, 0.0, 0.0, 8.0), &pit, Task::AvoidPit, &p).expect("metrics")
        })
        .collect();
    let s = summarise(&eps).expect("summary");
    let speed = &s["mean_speed_mps"];
    assert_eq!((speed.n, speed.missing), (3, 0));
    assert!((speed.mean.expect("mean") - 0.4).abs() < 1e-12);
    assert!((speed.std.expect("std") - 0.1).abs() < 1e-12);
    // t(0.975, 2) = 4.302653 → half width 4.302653·0.1/√3
    let [lo, hi] = speed.ci95.expect("ci");
    assert!((hi - lo - 2.0 * 4.302653 * 0.1 / 3f64.sqrt()).abs() < 1e-6);
    // every episode clips the rim once: 3 entries summed; no success
    assert_eq!(s["pit_entries"].sum, Some(3.0));
    assert_eq!(s["success"].sum, Some(0.0));
    assert_eq!(s["mean_speed_mps"].sum, None);
    // 0.3 and 0.5 m/s never enter the band: two missing times to target
    assert_eq!((s["time_to_target_s"].n, s["time_to_target_s"].missing), (1, 2));
}

#[test]
fn eval_json_has_episodes_summary_and_metadata() {
    let p = MetricParams::default();
    let ep = episode_metrics(&straight(0.4, 0.0, 0.0, 0.0, 4.0), &Obstacle::None, Task::Walk, &p)
        .expect("metrics");
    let file = EvalFile::new(Task::Walk, 7, "policies/sac_walk", p, vec![ep]).expect("file");
    let json = serde_json::to_value(&file).expect("json");
    for key in ["task", "seed", "policy", "episodes", "summary", "params"] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    assert_eq!(json["task"], "walk");
    assert_eq!(json["episodes"][0]["passed_obstacle"], serde_json::Value::Null);
    assert_eq!(json["summary"]["falls"]["sum"], 0.0);
    let dir = std::env::temp_dir().join(format!("h-eval-json-{}", std::process::id()));
    let path = dir.join("eval.json");
    file.write(&path).expect("write");
    assert_eq!(EvalFile::read(&path).expect("read"), file);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn paper_results_load_and_name_real_keys() {
    let paper = PaperResults::load().expect("paper data");
    assert!(paper.source.contains("Actuators 2023"));
    let p = MetricParams::default();
    let ep = episode_metrics(&straight(0.4, 0.0, 0.0, 0.0, 1.0), &Obstacle::None, Task::Walk, &p)
        .expect("metrics");
    let keys = serde_json::to_value(ep).expect("json");
    for r in &paper.results {
        assert!(keys.get(&r.key).is_some(), "paper key `{}` is not an episode metric", r.key);
    }
    assert_eq!(paper.get(Task::Walk, "roll_std_rad").map(|r| r.value), Some(0.033));
    assert_eq!(paper.get(Task::AvoidPit, "vertical_std_mm").map(|r| r.value), Some(2.67));
}
