//! `hexapod train`: config file + overrides → a run folder; Ctrl-C checkpoints, then exits.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use anyhow::{bail, Context, Result};
use hexapod_train::driver::RunFiles;
use hexapod_train::{train_staged, RunSummary, TrainConfig};

use crate::overrides;

/// Where the config comes from and where the run goes.
pub struct TrainArgs {
    /// Config file (fresh runs).
    pub config: Option<PathBuf>,
    /// Run folder (fresh runs).
    pub out: Option<PathBuf>,
    /// Run folder to resume.
    pub resume: Option<PathBuf>,
    /// `key=value` overrides.
    pub sets: Vec<String>,
}

fn stop_flag() -> Result<Arc<AtomicBool>> {
    let stop = Arc::new(AtomicBool::new(false));
    let s = stop.clone();
    ctrlc::set_handler(move || {
        if s.swap(true, Ordering::SeqCst) {
            eprintln!("\nsecond interrupt: exiting without a final checkpoint");
            std::process::exit(130);
        }
        eprintln!("\ninterrupt: finishing the current step and writing a checkpoint ...");
    })
    .context("cannot install the Ctrl-C handler")?;
    Ok(stop)
}

/// Loads a training config and applies `key=value` overrides, then validates the result.
pub fn load(path: &Path, sets: &[String]) -> Result<TrainConfig> {
    let base = TrainConfig::load(path)?;
    let cfg = overrides::apply(&base, sets)?;
    cfg.validate().map_err(|e| anyhow::anyhow!("config `{}` after overrides: {e}", path.display()))?;
    Ok(cfg)
}

/// Run (or resume) a training.
pub fn run(args: TrainArgs) -> Result<RunSummary> {
    let (cfg, dir, resume) = match (&args.resume, &args.config, &args.out) {
        (Some(dir), None, None) => (load(&RunFiles::new(dir).config, &args.sets)?, dir.clone(), true),
        (None, Some(cfg), Some(out)) => (load(cfg, &args.sets)?, out.clone(), false),
        (Some(_), _, _) => bail!("--resume takes the run folder alone (its config.toml is used)"),
        _ => bail!("give --config FILE --out DIR, or --resume DIR"),
    };
    let stop = stop_flag()?;
    let summary = train_staged(&cfg, &dir, resume, &stop)?;
    eprintln!(
        "{} after {} env steps, {} updates, {:.0} s; run folder {}",
        if summary.stopped { "stopped" } else { "finished" },
        summary.env_steps,
        summary.updates,
        summary.wall_s,
        dir.display()
    );
    Ok(summary)
}
