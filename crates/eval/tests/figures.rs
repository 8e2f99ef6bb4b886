//! Figure inputs: the training band, grid validation, a report with no data, a bad grid.

mod common;

use common::{grid_of, straight};
use hexapod_eval::figures::{band, render, AlgoCurves, HeightGrid, LabelledPath, SeedCurve, TerrainMap};
use hexapod_eval::report::{write_report, EvalRun, ReportInputs};
use hexapod_eval::{episode_metrics, EvalFile, MetricParams, Obstacle, Task};

#[test]
fn band_spans_the_seeds_and_averages_them() {
    // Two seeds, constant returns 10 and 30 over the same steps: mean 20, band [10, 30] in every bin.
    let seed =
        |s: u64, y: f64| SeedCurve { seed: s, points: (0..=200).map(|k| (k as f64 * 50.0, y)).collect() };
    let algo = AlgoCurves { algo: "SAC".into(), seeds: vec![seed(0, 10.0), seed(1, 30.0)] };
    let b = band(&algo);
    assert_eq!(b.len(), 100);
    for p in &b {
        assert!((p.mean - 20.0).abs() < 1e-12 && p.low == 10.0 && p.high == 30.0);
    }
    // A seed that logs sparsely is interpolated between its points, not extrapolated past them.
    let sparse = SeedCurve { seed: 2, points: vec![(0.0, 0.0), (5000.0, 100.0)] };
    let b = band(&AlgoCurves { algo: "PPO".into(), seeds: vec![sparse] });
    assert!(b.len() >= 99);
    assert!(b.windows(2).all(|w| w[1].mean >= w[0].mean));
    assert!(band(&AlgoCurves { algo: "TD3".into(), seeds: vec![] }).is_empty());
}

#[test]
fn grid_validation_names_the_problem() {
    let mut g = grid_of(|_, _| 0.0);
    assert!(g.validate().is_ok());
    g.z.pop();
    assert!(g.validate().expect_err("short").to_string().contains("rows·cols"));
    let g = HeightGrid { rows: 2, cols: 2, half_x: 0.0, half_y: 1.0, centre: [0.0; 2], z: vec![0.0; 4] };
    assert!(g.validate().is_err());
    let g = HeightGrid {
        rows: 2,
        cols: 2,
        half_x: 1.0,
        half_y: 1.0,
        centre: [0.0; 2],
        z: vec![0.0, f64::NAN, 0.0, 0.0],
    };
    assert!(g.validate().is_err());
}

#[test]
fn flat_terrain_and_an_empty_path_still_draw() {
    let keep = std::env::var_os("HEXAPOD_EVAL_REPORT_DIR");
    let dir = keep
        .clone()
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join(format!("h-eval-flat-{}", std::process::id())));
    let fig = TerrainMap {
        title: "flat".into(),
        grid: grid_of(|_, _| 0.0),
        obstacle: Obstacle::None,
        paths: vec![LabelledPath { label: "none".into(), points: vec![] }],
    };
    let files = render(&fig, &dir, "flat").expect("render");
    assert_eq!(files.len(), 2);
    if keep.is_none() {
        let _ = std::fs::remove_dir_all(dir);
    }
}

#[test]
fn report_without_data_writes_only_the_page() {
    let dir = std::env::temp_dir().join(format!("h-eval-empty-{}", std::process::id()));
    let written = write_report(&ReportInputs::default(), &dir).expect("report");
    assert_eq!(written, vec![dir.join("report.md")]);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn report_rejects_a_malformed_terrain() {
    let tr = straight(0.4, 0.0, 0.0, 0.0, 2.0);
    let p = MetricParams::default();
    let ep = episode_metrics(&tr, &Obstacle::None, Task::Walk, &p).expect("metrics");
    let mut grid = grid_of(|_, _| 0.0);
    grid.rows = 3;
    let run = EvalRun {
        label: "SAC".into(),
        eval: EvalFile::new(Task::Walk, 0, "p", p, vec![ep]).expect("eval"),
        trace: Some(tr),
        terrain: Some(grid),
        obstacle: Obstacle::None,
    };
    let dir = std::env::temp_dir().join(format!("h-eval-bad-{}", std::process::id()));
    let inputs = ReportInputs { runs: vec![run], ..Default::default() };
    assert!(write_report(&inputs, &dir).is_err());
    let _ = std::fs::remove_dir_all(dir);
}
