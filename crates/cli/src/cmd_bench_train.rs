//! `hexapod bench train`: SAC training throughput on a config's task.

use std::path::Path;

use anyhow::Result;
use hexapod_train::bench::{bench_train, TrainBench};

/// Loads `config` with `sets` applied (as `hexapod train` does) and runs [`bench_train`] for
/// `repeats` rounds of `steps` env steps.
pub fn run(config: &Path, sets: &[String], steps: u64, repeats: usize) -> Result<TrainBench> {
    let cfg = crate::cmd_train::load(config, sets)?;
    Ok(bench_train(&cfg, steps, repeats)?)
}
