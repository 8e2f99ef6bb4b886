//! `write_report` on tiny synthetic data produces every figure file, non-empty (issue 6, Tests).
//! Set HEXAPOD_EVAL_REPORT_DIR to keep the output for looking at.

mod common;

use std::path::PathBuf;

use common::{grid_of, rough, walking};
use hexapod_eval::figures::{AlgoCurves, SeedCurve};
use hexapod_eval::report::{write_report, EvalRun, ReportInputs};
use hexapod_eval::{episode_metrics, EvalFile, MetricParams, Obstacle, Task};

fn curves(algo: &str, top: f64, seeds: u64) -> AlgoCurves {
    let seeds = (0..seeds)
        .map(|s| {
            let points = (0..300)
                .map(|k| {
                    let step = k as f64 * 10_000.0 + s as f64 * 3_000.0;
                    let noise = 40.0 * ((k as f64 * 1.7 + s as f64).sin())
                        + 60.0 * (s as f64 - 1.0) * (k as f64 / 300.0);
                    (step, top * (1.0 - (-step / 8e5).exp()) + noise - 100.0)
                })
                .collect();
            SeedCurve { seed: s, points }
        })
        .collect();
    AlgoCurves { algo: algo.into(), seeds }
}

/// Synthetic ground: each pit a bowl, each hill a cone, on rough ground.
fn height(obstacle: &Obstacle, x: f64, y: f64) -> f64 {
    match obstacle {
        Obstacle::Pit { centre, rim_radius, .. } => {
            let d = (x - centre[0]).hypot(y - centre[1]);
            if d < *rim_radius {
                -0.25 * (1.0 - (d / rim_radius).powi(2))
            } else {
                rough(x, y) * 0.3
            }
        }
        Obstacle::Hill { centre, base_radius, height } => {
            let d = (x - centre[0]).hypot(y - centre[1]);
            (height * (1.0 - d / base_radius)).max(0.0) + rough(x, y) * 0.3
        }
        Obstacle::Course { obstacles } => {
            obstacles.iter().map(|o| height(o, x, y) - rough(x, y) * 0.3).sum::<f64>() + rough(x, y) * 0.3
        }
        Obstacle::None => rough(x, y),
    }
}

fn run(label: &str, phase: f64, task: Task, obstacle: Obstacle, bend: impl Fn(f64) -> f64) -> EvalRun {
    let terrain = |x: f64, y: f64| -> f64 { height(&obstacle, x, y) };
    let secs = if task == Task::Walk { 8.0 } else { 10.0 };
    let mut trace = walking(secs, phase, terrain, bend);
    for (i, r) in trace.rows.iter_mut().enumerate() {
        r.vert_acc = 0.8 * (1.0 + phase) * (i as f64 * 0.5 + phase).sin() * (-(i as f64) * 0.002).exp();
    }
    let p = MetricParams::default();
    let eps = vec![episode_metrics(&trace, &obstacle, task, &p).expect("metrics"); 3];
    let eval = EvalFile::new(task, 1, format!("policies/{label}"), p, eps).expect("eval");
    EvalRun { label: label.into(), eval, trace: Some(trace), terrain: Some(grid_of(terrain)), obstacle }
}

fn detour(centre_x: f64, width: f64, side: f64) -> impl Fn(f64) -> f64 {
    move |x: f64| side * width * (-((x - centre_x) / 0.6).powi(2)).exp()
}

#[test]
fn report_writes_every_figure_non_empty() {
    let pit = Obstacle::Pit { centre: [1.6, 0.0], rim_radius: 0.35, approach_width: 0.0 };
    let hill = Obstacle::Hill { centre: [1.8, 0.05], base_radius: 0.45, height: 0.3 };
    let course = Obstacle::Course {
        obstacles: vec![
            Obstacle::Pit { centre: [1.0, 0.1], rim_radius: 0.3, approach_width: 0.15 },
            Obstacle::Hill { centre: [2.6, -0.1], base_radius: 0.4, height: 0.25 },
        ],
    };
    let inputs = ReportInputs {
        title: "Synthetic report".into(),
        training: vec![curves("SAC", 900.0, 3), curves("PPO", 600.0, 3), curves("TD3", 750.0, 2)],
        runs: vec![
            run("SAC", 0.0, Task::Walk, Obstacle::None, |x| 0.04 * x),
            run("tripod", 0.3, Task::Walk, Obstacle::None, |x| -0.02 * x),
            run("SAC", 0.15, Task::AvoidPit, pit, detour(1.6, 0.55, 1.0)),
            run("SAC", 0.45, Task::AvoidSlope, hill, detour(1.8, 0.65, -1.0)),
            run("reflex", 0.2, Task::Mixed, course, detour(1.0, 0.6, -1.0)),
        ],
        replays: vec![],
    };
    let dir = std::env::var_os("HEXAPOD_EVAL_REPORT_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join(format!("h-eval-report-{}", std::process::id())));
    let written = write_report(&inputs, &dir).expect("report");
    let stems = [
        "fig08_training",
        "fig09_speed",
        "fig10_vertical_acc",
        "fig11_roll",
        "fig12_pitch",
        "fig13_path_walk",
        "fig14_path_pit",
        "fig15_path_slope",
        "fig_path_mixed",
    ];
    for stem in stems {
        for ext in ["png", "svg"] {
            let p = dir.join(format!("{stem}.{ext}"));
            assert!(written.contains(&p), "{} not reported", p.display());
            let len = std::fs::metadata(&p).map(|m| m.len()).unwrap_or(0);
            assert!(len > 1000, "{} is {len} bytes", p.display());
        }
    }
    let md = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
    assert!(md.contains("| **paper** |") && md.contains("![fig14_path_pit.png](fig14_path_pit.png)"));
    assert!(md.contains("### `mixed`") && md.contains("obstacles passed"), "{md}");
    assert!(md.contains("0.033"), "paper's walk roll std in the table");
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .expect("dir")
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left behind");
    if std::env::var_os("HEXAPOD_EVAL_REPORT_DIR").is_none() {
        let _ = std::fs::remove_dir_all(dir);
    }
}
