//! Writing the report folder: the figures there is data for, then `report.md`.

use std::path::{Path, PathBuf};

use super::inputs::{EvalRun, ReportInputs};
use super::markdown::report_markdown;
use crate::error::Result;
use crate::figures::{render, LabelledPath, Quantity, TerrainMap, TimeSeries, TrainingCurves};
use crate::io::write_atomic;
use crate::metrics::Task;
use crate::paper::PaperResults;

/// Writes into `out_dir` (created if needed), each file atomically:
/// - `fig08_training.{png,svg}` when there are training curves;
/// - `fig09_speed`, `fig10_vertical_acc`, `fig11_roll`, `fig12_pitch` when any run has a trace, one line per
///   such run;
/// - `fig13_path_walk`, `fig14_path_pit`, `fig15_path_slope`, `fig_path_mixed` for each task with a run that
///   has both a trace and a terrain: that run's terrain and obstacles, with the paths of every run of the task on
///   the same terrain;
/// - `report.md`.
///
/// Returns every path written, report last.
pub fn write_report(inputs: &ReportInputs, out_dir: &Path) -> Result<Vec<PathBuf>> {
    let paper = PaperResults::load()?;
    let mut written = Vec::new();
    if inputs.training.iter().any(|a| a.seeds.iter().any(|s| !s.points.is_empty())) {
        let fig =
            TrainingCurves { title: "Fig. 8 – training curves".into(), algos: inputs.training.clone() };
        written.extend(render(&fig, out_dir, "fig08_training")?);
    }
    let traced: Vec<(String, &crate::trace::Trace)> = inputs
        .runs
        .iter()
        .filter_map(|r| r.trace.as_ref().map(|t| (format!("{} {}", r.label, r.eval.task.name()), t)))
        .collect();
    if !traced.is_empty() {
        for q in Quantity::ALL {
            written.extend(render(&TimeSeries::from_traces(q, &traced), out_dir, q.stem())?);
        }
    }
    for task in Task::ALL {
        if let Some(fig) = terrain_figure(task, &inputs.runs)? {
            written.extend(render(&fig, out_dir, terrain_stem(task))?);
        }
    }
    let figures: Vec<String> = written
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    let md_path = out_dir.join("report.md");
    write_atomic(&md_path, report_markdown(inputs, &figures, &paper).as_bytes())?;
    written.push(md_path);
    Ok(written)
}

/// File stem of a task's terrain figure.
fn terrain_stem(task: Task) -> &'static str {
    match task {
        Task::Walk => "fig13_path_walk",
        Task::AvoidPit => "fig14_path_pit",
        Task::AvoidSlope => "fig15_path_slope",
        Task::Mixed => "fig_path_mixed",
    }
}

/// The terrain figure of `task` from its first run with a trace and a terrain, if any.
fn terrain_figure(task: Task, runs: &[EvalRun]) -> Result<Option<TerrainMap>> {
    let of_task: Vec<&EvalRun> = runs.iter().filter(|r| r.eval.task == task).collect();
    let Some((base, grid)) = of_task.iter().find_map(|r| match (&r.trace, &r.terrain) {
        (Some(_), Some(g)) => Some((*r, g)),
        _ => None,
    }) else {
        return Ok(None);
    };
    grid.validate()?;
    let paths = of_task
        .iter()
        .filter(|r| r.terrain.as_ref() == Some(grid) && r.obstacle == base.obstacle)
        .filter_map(|r| {
            r.trace.as_ref().map(|t| LabelledPath::from_trace(format!("{} path of the torso", r.label), t))
        })
        .collect();
    let figure = match task {
        Task::Walk => "Fig. 13",
        Task::AvoidPit => "Fig. 14",
        Task::AvoidSlope => "Fig. 15",
        Task::Mixed => "Course",
    };
    let title = format!("{figure} – path of the centre of mass, {}", task.name());
    Ok(Some(TerrainMap { title, grid: grid.clone(), obstacle: base.obstacle.clone(), paths }))
}
