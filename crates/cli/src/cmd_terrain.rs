//! `hexapod terrain`: generate a terrain, write PNG + sidecar + preview, print stats.

use std::path::Path;

use anyhow::Result;
use hexapod_terrain::{spec_with_overrides, write_terrain_files, TerrainKind, TerrainStats};

/// Generate `kind` from `seed` with `sets` overrides and write its files at `out`.
pub fn run(kind: &str, seed: u64, out: &Path, sets: &[String]) -> Result<TerrainStats> {
    let kind: TerrainKind = kind.parse()?;
    let terrain = spec_with_overrides(kind, sets)?.generate(seed)?;
    Ok(write_terrain_files(&terrain, out)?)
}
