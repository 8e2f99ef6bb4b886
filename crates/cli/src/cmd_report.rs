//! `hexapod report`: the paper's figures and a results page from run and eval folders.

use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use hexapod_eval::report::{write_report, ReplayLink, ReportInputs};
use hexapod_train::artifacts::{group_curves, read_eval_dir, read_training_curve};

/// Collect eval folders and training-curve folders under `inputs` (searched two levels deep).
pub fn collect(inputs: &[PathBuf]) -> Result<ReportInputs> {
    let mut curves = Vec::new();
    let mut runs = Vec::new();
    let mut stack: Vec<(PathBuf, usize)> = inputs.iter().map(|p| (p.clone(), 0)).collect();
    while let Some((dir, depth)) = stack.pop() {
        if !dir.is_dir() {
            bail!("`{}` is not a folder", dir.display());
        }
        let mut matched = false;
        if dir.join("eval.json").is_file() {
            runs.push(read_eval_dir(&dir, None)?);
            matched = true;
        }
        if dir.join("scalars.csv").is_file() && dir.join("config.toml").is_file() {
            curves.extend(read_training_curve(&dir)?);
            matched = true;
        }
        if !matched && depth < 2 {
            let mut children: Vec<PathBuf> = std::fs::read_dir(&dir)?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_dir())
                .collect();
            children.sort();
            stack.extend(children.into_iter().rev().map(|c| (c, depth + 1)));
        }
    }
    runs.sort_by(|a, b| (a.eval.task, &a.label).cmp(&(b.eval.task, &b.label)));
    Ok(ReportInputs {
        title: "hexapod: blind JetHexa results".into(),
        training: group_curves(curves),
        runs,
        replays: Vec::new(),
    })
}

/// Write the report for `inputs` into `out`; returns the files written.
pub fn run(inputs: &[PathBuf], out: &Path) -> Result<Vec<PathBuf>> {
    run_with_replays(inputs, out, Vec::new())
}

/// [`run`], with links to replay pages already written under `out`.
pub fn run_with_replays(inputs: &[PathBuf], out: &Path, replays: Vec<ReplayLink>) -> Result<Vec<PathBuf>> {
    let r = ReportInputs { replays, ..collect(inputs)? };
    if r.runs.is_empty() && r.training.is_empty() {
        bail!("no eval folders (eval.json) or run folders (scalars.csv + config.toml) found");
    }
    Ok(write_report(&r, out)?)
}
