//! `hexapod bench train`: SAC training throughput on a config's task.

use std::path::Path;

use anyhow::Result;
use hexapod_train::bench::{bench_train, TrainBench};
use hexapod_train::TrainConfig;

/// Loads `config` and runs [`bench_train`] for `repeats` rounds of `steps` env steps.
pub fn run(config: &Path, steps: u64, repeats: usize) -> Result<TrainBench> {
    let cfg = TrainConfig::load(config)?;
    Ok(bench_train(&cfg, steps, repeats)?)
}
