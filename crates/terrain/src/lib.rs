//! Seeded terrain for the blind-hexapod experiments: height maps, the four generators of the paper's Fig. 5
//! (flat, perlin, hill/slope, pit) and a course of several pits and hills, ground truth for evaluation, grayscale PNG I/O with a scale sidecar, a
//! shaded-relief preview and `key=value` parameter overrides. No MuJoCo dependency: the scene code loads
//! [`MujocoHfield`] into an `<hfield>`.
//!
//! # Conventions
//! - World frame: x forward, y left, z up, metres; the robot spawns at the origin heading +x, on level ground.
//! - [`Heightmap`] is MuJoCo's hfield layout: row-major, columns along x, rows along y, row 0 at −y, column 0
//!   at −x; vertex `(r, c)` at `x = cx − size_x + 2·size_x·c/(ncol−1)`, `y = cy − size_y + 2·size_y·r/(nrow−1)`.
//! - [`MujocoHfield`]: `size = [radius_x, radius_y, elevation_z, base_z]` as in `<hfield size>`, `data` in
//!   [0, 1], and the geom at `geom_pos = [cx, cy, z_min]` reproduces the world heights.
//! - PNG: image row 0 (top) is the +y edge (a top view, as MuJoCo reads an hfield PNG); 0 = lowest, max =
//!   highest; the [`Sidecar`] (`map.json`) holds `size` and `pos` in the same MuJoCo terms.
//!
//! # Use
//! ```
//! use hexapod_terrain::{spec_with_overrides, TerrainKind};
//! let spec = spec_with_overrides(TerrainKind::Pit, &["pit.depth_m=0.2", "base.amplitude_m=0.01"])?;
//! let terrain = spec.generate(42)?;
//! let hfield = terrain.heightmap.to_mujoco_hfield();
//! assert_eq!(hfield.data.len(), hfield.nrow * hfield.ncol);
//! let pit = terrain.pit().expect("a pit terrain has a pit");
//! assert!(terrain.inside_pit(pit.centre_m[0], pit.centre_m[1]));
//! # Ok::<(), hexapod_terrain::TerrainError>(())
//! ```
#![warn(missing_docs)]

mod course;
mod error;
mod files;
mod grid;
mod heightmap;
mod hfield;
mod hill;
mod obstacle;
mod overrides;
mod perlin;
mod pit;
mod png_io;
mod preview;
mod range;
mod seeds;
mod sidecar;
mod spec;
mod stats;

pub use course::{draw_course, generate_course, CourseLayout, CourseParams, MAX_COURSE_OBSTACLES};
pub use error::{Result, TerrainError};
pub use files::{
    read_heightmap, read_heightmap_with, write_heightmap_files, write_terrain_files, TerrainFiles,
};
pub use grid::GridParams;
pub use heightmap::{HeightRange, Heightmap, MAX_SIDE, MAX_VERTICES};
pub use hfield::{MujocoHfield, DEFAULT_BASE_Z, MIN_ELEVATION};
pub use hill::{generate_hill, Hill, HillParams, HillShape, HillSize};
pub use overrides::{apply_overrides, spec_with_overrides};
pub use perlin::{generate_perlin, NoiseParams, PerlinParams};
pub use pit::{generate_pit, Pit, PitParams, PitShape, PitSize};
pub use png_io::{
    decode_grey_png, encode_png16, heightmap_from_grey, read_grey_png, GreyImage, MAX_PNG_BYTES,
};
pub use preview::{encode_preview_png, shaded_relief, RgbImage, PREVIEW_MAX_SIDE};
pub use range::SeedRange;
pub use sidecar::{Sidecar, CONVENTION};
pub use spec::{FlatParams, Obstacle, Terrain, TerrainKind, TerrainSpec};
pub use stats::TerrainStats;
