//! Writing a terrain's files (PNG, sidecar, preview) atomically, and reading a height map back.
//!
//! `map.png` → `map.png` (16-bit heights), `map.json` (the [`Sidecar`], with the obstacles) and `map.preview.png`
//! (shaded relief).
//! Each file is first written in full to a hidden temporary file in the same directory and only then renamed
//! over its final name, so a failure leaves no partial file behind (the temporaries are removed).

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{Result, TerrainError};
use crate::heightmap::Heightmap;
use crate::png_io::{encode_png16, heightmap_from_grey, read_grey_png};
use crate::preview::encode_preview_png;
use crate::sidecar::Sidecar;
use crate::spec::Terrain;
use crate::stats::TerrainStats;

/// The three paths written for one output PNG.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TerrainFiles {
    /// The 16-bit height-map PNG.
    pub png: PathBuf,
    /// The JSON sidecar (`map.json`).
    pub sidecar: PathBuf,
    /// The preview (`map.preview.png`).
    pub preview: PathBuf,
}

impl TerrainFiles {
    /// The paths for `out_png`, which must end in `.png`.
    pub fn for_png(out_png: &Path) -> Result<Self> {
        let is_png = out_png.extension().is_some_and(|e| e.eq_ignore_ascii_case("png"));
        let stem = out_png.file_stem().and_then(|s| s.to_str()).filter(|s| !s.is_empty());
        let (true, Some(stem)) = (is_png, stem) else {
            return Err(TerrainError::Png {
                path: out_png.to_path_buf(),
                reason: "output path must be a file name ending in .png".into(),
            });
        };
        Ok(Self {
            png: out_png.to_path_buf(),
            sidecar: Sidecar::path_for(out_png),
            preview: out_png.with_file_name(format!("{stem}.preview.png")),
        })
    }
}

/// Writes the height-map PNG, its sidecar and the preview beside it, atomically; returns the stats.
pub fn write_terrain_files(terrain: &Terrain, out_png: &Path) -> Result<TerrainStats> {
    let files = TerrainFiles::for_png(out_png)?;
    let sidecar = Sidecar::for_terrain(terrain);
    let png = encode_png16(&terrain.heightmap, &sidecar)?;
    let preview = encode_preview_png(terrain)?;
    write_all_atomic(&[
        (&files.png, png.as_slice()),
        (&files.preview, preview.as_slice()),
        (&files.sidecar, sidecar.to_json().as_bytes()),
    ])?;
    Ok(terrain.stats())
}

/// Writes just a height map as PNG + sidecar, atomically; returns the sidecar written.
pub fn write_heightmap_files(map: &Heightmap, out_png: &Path) -> Result<Sidecar> {
    let files = TerrainFiles::for_png(out_png)?;
    let sidecar = Sidecar::for_heightmap(map);
    let png = encode_png16(map, &sidecar)?;
    write_all_atomic(&[(&files.png, png.as_slice()), (&files.sidecar, sidecar.to_json().as_bytes())])?;
    Ok(sidecar)
}

/// Reads `png` (8- or 16-bit grayscale) at the scale of the sidecar beside it (`map.json` for `map.png`).
pub fn read_heightmap(png: &Path) -> Result<Heightmap> {
    let sidecar = Sidecar::read(&Sidecar::path_for(png))?;
    read_heightmap_with(png, &sidecar)
}

/// Reads `png` (8- or 16-bit grayscale) at the scale of `sidecar`.
pub fn read_heightmap_with(png: &Path, sidecar: &Sidecar) -> Result<Heightmap> {
    sidecar.validate(&Sidecar::path_for(png))?;
    heightmap_from_grey(&read_grey_png(png)?, sidecar, png)
}

/// Writes every `(path, bytes)` to a temporary beside it, then renames them all into place; on error removes
/// the temporaries, and if a rename fails, the files of this set already renamed.
fn write_all_atomic(files: &[(&PathBuf, &[u8])]) -> Result<()> {
    let mut temps: Vec<PathBuf> = Vec::new();
    let result = (|| {
        for (path, bytes) in files {
            let temp = temp_path(path);
            temps.push(temp.clone());
            write_synced(&temp, bytes)?;
        }
        for (i, ((path, _), temp)) in files.iter().zip(&temps).enumerate() {
            if let Err(source) = std::fs::rename(temp, path) {
                // Do not leave a half-updated set: drop the files already moved into place.
                for (done, _) in &files[..i] {
                    let _ = std::fs::remove_file(done);
                }
                return Err(TerrainError::Io { action: "rename into place", path: (*path).clone(), source });
            }
        }
        Ok(())
    })();
    if result.is_err() {
        for temp in &temps {
            let _ = std::fs::remove_file(temp);
        }
    }
    result
}

fn temp_path(path: &Path) -> PathBuf {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("terrain");
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    path.with_file_name(format!(".{name}.tmp-{}-{n}", std::process::id()))
}

fn write_synced(path: &Path, bytes: &[u8]) -> Result<()> {
    let io_err = |source| TerrainError::Io { action: "write", path: path.to_path_buf(), source };
    let mut file = std::fs::File::create(path).map_err(io_err)?;
    file.write_all(bytes).map_err(io_err)?;
    file.sync_all().map_err(io_err)
}
