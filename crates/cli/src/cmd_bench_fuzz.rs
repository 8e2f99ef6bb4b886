//! `hexapod bench fuzz`: the long mutation run of every loader (the test suite runs a few
//! hundred mutants per loader; this runs as many as asked).

use anyhow::{anyhow, bail, Result};
use hexapod_fuzz::{all_loaders, fuzz_loader, Fixtures, LoaderStats};

/// Runs `per_loader` mutants of each loader; fails when any loader panicked or accepted changed
/// weights.
pub fn run(per_loader: usize, seed: u64) -> Result<Vec<LoaderStats>> {
    let fx = Fixtures::new("bench").map_err(|e| anyhow!(e))?;
    let loaders = all_loaders(&fx).map_err(|e| anyhow!(e))?;
    let mut out = Vec::new();
    for l in &loaders {
        let s = fuzz_loader(l, per_loader, seed).map_err(|e| anyhow!(e))?;
        eprintln!(
            "{:<18} {} mutants: {} rejected, {} same, {} changed, {} panics ({:.1} s)",
            s.loader, s.mutants, s.rejected, s.accepted_same, s.accepted_changed, s.panics, s.seconds
        );
        out.push(s);
    }
    println!("{}", serde_json::to_string_pretty(&out)?);
    if let Some(bad) = out.iter().find(|s| !s.passed()) {
        bail!("loader `{}` failed: {bad:?}", bad.loader);
    }
    Ok(out)
}
