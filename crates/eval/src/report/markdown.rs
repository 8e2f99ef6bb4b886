//! The markdown page: figures, a comparison table per task (the measured runs next to the paper), and the full
//! statistics of every run.

use std::fmt::Write as _;

use super::inputs::{EvalRun, ReportInputs};
use crate::metrics::Task;
use crate::paper::PaperResults;
use crate::summary::{Stat, COUNT_KEYS};

/// Columns of the comparison table: (key, header with unit).
const COLUMNS: [(&str, &str); 13] = [
    ("mean_speed_mps", "speed [m/s]"),
    ("speed_error_mps", "speed error [m/s]"),
    ("time_to_target_s", "time to target [s]"),
    ("lateral_deviation_max_m", "max lateral [m]"),
    ("evasion_onset_m", "evasion onset [m]"),
    ("vertical_std_mm", "vertical std [mm]"),
    ("roll_std_rad", "roll std [rad]"),
    ("pitch_std_rad", "pitch std [rad]"),
    ("vertical_acc_std_mps2", "vert. acc. std [m/s²]"),
    ("pit_entries", "pit entries"),
    ("hill_climbed", "hill climbed"),
    ("obstacles_passed", "obstacles passed"),
    ("success", "success"),
];

/// Decimals that give `x` about three significant digits (at most 4 decimals).
fn decimals(x: f64) -> usize {
    let a = x.abs();
    if !a.is_finite() || a == 0.0 {
        2
    } else {
        (2.0 - a.log10().floor()).clamp(0.0, 4.0) as usize
    }
}

/// A number with about three significant digits.
pub fn fmt_num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.*}", decimals(x))
    } else {
        "—".into()
    }
}

/// A summary cell: counts as `sum/n`, values as `mean ± std` (just the mean for one episode), `—` if none.
fn cell(key: &str, s: Option<&Stat>) -> String {
    let Some(s) = s else { return "—".into() };
    match (COUNT_KEYS.contains(&key), s.mean, s.std) {
        (true, _, _) if s.n > 0 => format!("{:.0}/{}", s.sum.unwrap_or(0.0), s.n),
        (false, Some(m), Some(sd)) => {
            let d = decimals(m); // the std at the mean's precision
            format!("{m:.d$} ± {sd:.d$}")
        }
        (false, Some(m), None) => fmt_num(m),
        _ => "—".into(),
    }
}

/// Columns that mean something for `task`.
fn columns_for(task: Task) -> Vec<(&'static str, &'static str)> {
    COLUMNS
        .iter()
        .copied()
        .filter(|(k, _)| match *k {
            "pit_entries" => matches!(task, Task::AvoidPit | Task::Mixed),
            "hill_climbed" => matches!(task, Task::AvoidSlope | Task::Mixed),
            "evasion_onset_m" => task != Task::Walk,
            "obstacles_passed" => task == Task::Mixed,
            _ => true,
        })
        .collect()
}

/// The comparison table of one task: a row per run, then the paper's row.
pub fn comparison_table(task: Task, runs: &[&EvalRun], paper: &PaperResults) -> String {
    let cols = columns_for(task);
    let mut out = String::new();
    let head: Vec<&str> = cols.iter().map(|c| c.1).collect();
    let _ = writeln!(out, "| policy | episodes | {} |", head.join(" | "));
    let _ = writeln!(out, "|---|---:|{}", "---:|".repeat(cols.len()));
    for run in runs {
        let cells: Vec<String> = cols.iter().map(|(k, _)| cell(k, run.eval.summary.get(*k))).collect();
        let _ = writeln!(out, "| {} | {} | {} |", run.label, run.eval.episodes.len(), cells.join(" | "));
    }
    let cells: Vec<String> = cols
        .iter()
        .map(|(k, _)| {
            paper.get(task, k).map(|r| PaperResults::display(r).replace(&format!(" {}", r.unit), ""))
        })
        .map(|c| c.unwrap_or_else(|| "—".into()))
        .collect();
    let _ = writeln!(out, "| **paper** | — | {} |", cells.join(" | "));
    out
}

/// Every key of one run: n, missing, mean, std, 95 % interval, sum.
pub fn full_table(run: &EvalRun) -> String {
    let mut out = String::from(
        "| key | n | missing | mean | std | 95 % interval | sum |\n|---|---:|---:|---:|---:|---:|---:|\n",
    );
    for (key, s) in &run.eval.summary {
        let opt = |v: Option<f64>| v.map(fmt_num).unwrap_or_else(|| "—".into());
        let ci =
            s.ci95.map(|[a, b]| format!("[{}, {}]", fmt_num(a), fmt_num(b))).unwrap_or_else(|| "—".into());
        let _ = writeln!(
            out,
            "| `{key}` | {} | {} | {} | {} | {ci} | {} |",
            s.n,
            s.missing,
            opt(s.mean),
            opt(s.std),
            opt(s.sum)
        );
    }
    out
}

/// The whole page; `figures` are the file names (relative to the page) of the PNGs written.
pub fn report_markdown(inputs: &ReportInputs, figures: &[String], paper: &PaperResults) -> String {
    let mut out = format!(
        "# {}\n\n",
        if inputs.title.is_empty() { "Hexapod evaluation report" } else { &inputs.title }
    );
    out.push_str("## Measured numbers next to the paper's\n\n");
    out.push_str(
        "Cells are mean ± sample std over episodes (counts: sum/episodes). Paper values: ≈ an approximate reading \
         of a figure or its text, ≤ a bound; sources below.\n\n",
    );
    for task in Task::ALL {
        let runs: Vec<&EvalRun> = inputs.runs.iter().filter(|r| r.eval.task == task).collect();
        if runs.is_empty() {
            continue;
        }
        let _ = writeln!(out, "### `{}`\n\n{}", task.name(), comparison_table(task, &runs, paper));
    }
    if !figures.is_empty() {
        out.push_str("## Figures\n\nEach figure is also written as SVG next to the PNG.\n\n");
        for f in figures {
            let _ = writeln!(out, "![{f}]({f})\n");
        }
    }
    out.push_str(&super::replays::replay_section(&inputs.replays));
    out.push_str("## Every statistic of every run\n\n");
    for run in &inputs.runs {
        let _ = writeln!(
            out,
            "### {} on `{}` (seed {}, policy `{}`)\n",
            run.label,
            run.eval.task.name(),
            run.eval.seed,
            run.eval.policy
        );
        out.push_str(&full_table(run));
        out.push('\n');
    }
    let _ = writeln!(out, "## Source of the paper's numbers\n\n{}\n", paper.source);
    for r in &paper.results {
        let note = r.note.as_deref().map(|n| format!(" — {n}")).unwrap_or_default();
        let _ = writeln!(
            out,
            "- `{}` `{}`: {} ({}){note}",
            r.task.name(),
            r.key,
            PaperResults::display(r),
            r.location
        );
    }
    out
}
