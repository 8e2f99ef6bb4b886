//! A small shaded-relief RGB preview: hypsometric colours (blue low → green → tan → white high) lit from the
//! north-west (upper left) at 45°, with 3× vertical exaggeration so that gentle perlin ground shows. Top of the
//! image is +y, like the height-map PNG. Every obstacle's footprint (pit rim, hill base) is outlined in red and the spawn (origin)
//! marked with a black cross.

use crate::error::{Result, TerrainError};
use crate::heightmap::Heightmap;
use crate::spec::{Obstacle, Terrain};

/// Longest side of the preview [pixels]; larger maps are subsampled. 512 keeps every default map at full
/// resolution (the course's 401 columns included).
pub const PREVIEW_MAX_SIDE: usize = 512;
/// Vertical exaggeration used for the shading.
const EXAGGERATION: f64 = 3.0;

/// An 8-bit RGB image, row 0 at the top.
#[derive(Debug, Clone, PartialEq)]
pub struct RgbImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `width × height × 3` bytes.
    pub rgb: Vec<u8>,
}

/// The shaded relief of `terrain`, with the obstacle outlines and spawn marker.
pub fn shaded_relief(terrain: &Terrain) -> RgbImage {
    let map = &terrain.heightmap;
    let step = map.rows().max(map.cols()).div_ceil(PREVIEW_MAX_SIDE);
    let (width, height) = (map.cols().div_ceil(step), map.rows().div_ceil(step));
    let range = map.height_range();
    let span = (range.max - range.min).max(1e-9);
    let pixel = step as f64 * map.resolution();
    let mut rgb = Vec::with_capacity(width * height * 3);
    for i in 0..height {
        let r = map.rows() - 1 - (i * step).min(map.rows() - 1);
        for j in 0..width {
            let c = (j * step).min(map.cols() - 1);
            let (x, y) = (map.x_of_col(c), map.y_of_row(r));
            let colour = match marks(terrain, x, y, pixel) {
                Mark::Spawn => [0, 0, 0],
                Mark::Outline => [220, 30, 30],
                Mark::None => {
                    let base = ramp((map.get(r, c) - range.min) / span);
                    let shade = 0.35 + 0.65 * lambert(map, x, y);
                    base.map(|v| (v * shade).round().clamp(0.0, 255.0) as u8)
                }
            };
            rgb.extend_from_slice(&colour);
        }
    }
    RgbImage { width, height, rgb }
}

/// The preview as PNG bytes.
pub fn encode_preview_png(terrain: &Terrain) -> Result<Vec<u8>> {
    let image = shaded_relief(terrain);
    let encode_error =
        |e: png::EncodingError| TerrainError::Heightmap(format!("preview encoding failed: {e}"));
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, image.width as u32, image.height as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(encode_error)?;
    writer.write_image_data(&image.rgb).map_err(encode_error)?;
    writer.finish().map_err(encode_error)?;
    Ok(out)
}

enum Mark {
    None,
    Spawn,
    Outline,
}

fn marks(terrain: &Terrain, x: f64, y: f64, pixel: f64) -> Mark {
    let arm = 4.0 * pixel;
    if (x.abs() < 0.6 * pixel && y.abs() <= arm) || (y.abs() < 0.6 * pixel && x.abs() <= arm) {
        return Mark::Spawn;
    }
    let outlined = terrain.obstacles.iter().any(|o| {
        let (centre, radius) = match o {
            Obstacle::Hill(h) => (h.centre_m, h.base_radius_m),
            Obstacle::Pit(p) => (p.centre_m, p.rim_radius_m),
        };
        ((x - centre[0]).hypot(y - centre[1]) - radius).abs() < 0.5 * pixel
    });
    if outlined {
        Mark::Outline
    } else {
        Mark::None
    }
}

/// Lambert term for light from azimuth north-west (−x, +y), elevation 45°.
fn lambert(map: &Heightmap, x: f64, y: f64) -> f64 {
    let [gx, gy] = map.gradient_at(x, y);
    let n = [-gx * EXAGGERATION, -gy * EXAGGERATION, 1.0];
    let norm = (n[0] * n[0] + n[1] * n[1] + 1.0).sqrt();
    let l = [-0.5, 0.5, std::f64::consts::FRAC_1_SQRT_2];
    ((n[0] * l[0] + n[1] * l[1] + n[2] * l[2]) / norm).max(0.0)
}

/// Hypsometric colour for normalised height t ∈ [0, 1].
fn ramp(t: f64) -> [f64; 3] {
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [40.0, 60.0, 150.0]),
        (0.3, [60.0, 140.0, 90.0]),
        (0.55, [130.0, 180.0, 90.0]),
        (0.8, [180.0, 140.0, 90.0]),
        (1.0, [250.0, 250.0, 250.0]),
    ];
    let t = t.clamp(0.0, 1.0);
    for w in STOPS.windows(2) {
        let ((t0, c0), (t1, c1)) = (w[0], w[1]);
        if t <= t1 {
            let f = (t - t0) / (t1 - t0);
            return [0, 1, 2].map(|k| c0[k] + f * (c1[k] - c0[k]));
        }
    }
    STOPS[4].1
}
