//! Grayscale PNG height maps: 16-bit written and read, 8-bit read (the paper's images), 0 = lowest, max =
//! highest. Image row 0 is the +y edge (top view), so row i holds height-map row `rows − 1 − i`. The physical
//! scale lives in the [`Sidecar`].
//!
//! A height h is stored as `round((h − pos[2]) / size[2] · 65535)`, so it reads back within half a grey level,
//! `size[2] / 131070` (2 µm for a 0.27 m range).

use std::io::Cursor;
use std::path::Path;

use crate::error::{Result, TerrainError};
use crate::heightmap::{Heightmap, MAX_SIDE, MAX_VERTICES};
use crate::sidecar::Sidecar;

/// Largest PNG file read [bytes].
pub const MAX_PNG_BYTES: u64 = 256 << 20;

/// A decoded grayscale image, row 0 at the top.
#[derive(Debug, Clone, PartialEq)]
pub struct GreyImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// 8 or 16.
    pub bit_depth: u8,
    /// Grey levels, row-major from the top row; 0..=255 or 0..=65535.
    pub samples: Vec<u16>,
}

impl GreyImage {
    /// The largest grey level of this depth (255 or 65535).
    pub fn max_level(&self) -> u16 {
        if self.bit_depth == 8 {
            255
        } else {
            u16::MAX
        }
    }
}

/// Encodes `map` as a 16-bit grayscale PNG at the scale of `sidecar` (heights outside its range are clamped).
pub fn encode_png16(map: &Heightmap, sidecar: &Sidecar) -> Result<Vec<u8>> {
    let (rows, cols) = (map.rows(), map.cols());
    let mut bytes = Vec::with_capacity(rows * cols * 2);
    for i in 0..rows {
        let r = rows - 1 - i;
        for c in 0..cols {
            let t = (map.get(r, c) - sidecar.pos[2]) / sidecar.size[2];
            let g = (t * 65535.0).round().clamp(0.0, 65535.0) as u16;
            bytes.extend_from_slice(&g.to_be_bytes());
        }
    }
    let mut out = Vec::new();
    let encode_error = |e: png::EncodingError| TerrainError::Heightmap(format!("PNG encoding failed: {e}"));
    let mut encoder = png::Encoder::new(&mut out, cols as u32, rows as u32);
    encoder.set_color(png::ColorType::Grayscale);
    encoder.set_depth(png::BitDepth::Sixteen);
    let mut writer = encoder.write_header().map_err(encode_error)?;
    writer.write_image_data(&bytes).map_err(encode_error)?;
    writer.finish().map_err(encode_error)?;
    Ok(out)
}

/// Decodes a grayscale 8- or 16-bit PNG; `path` names the source in errors. Rejects other colour types and bit
/// depths, 0-sized, oversized (> [`MAX_SIDE`] per side or > [`MAX_VERTICES`]) and truncated images.
pub fn decode_grey_png(bytes: &[u8], path: &Path) -> Result<GreyImage> {
    let err = |reason: String| TerrainError::Png { path: path.to_path_buf(), reason };
    check_header_size(bytes).map_err(err)?;
    let mut decoder = png::Decoder::new(Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(|e| err(format!("not a readable PNG: {e}")))?;
    let info = reader.info();
    let (width, height) = (info.width as usize, info.height as usize);
    let (color, depth) = (info.color_type, info.bit_depth);
    if color != png::ColorType::Grayscale {
        return Err(err(format!("colour type {color:?}; a height map must be grayscale without alpha")));
    }
    let bit_depth = match depth {
        png::BitDepth::Eight => 8,
        png::BitDepth::Sixteen => 16,
        other => return Err(err(format!("bit depth {other:?}; expected 8 or 16"))),
    };
    let mut buf = vec![0u8; reader.output_buffer_size()];
    reader.next_frame(&mut buf).map_err(|e| err(format!("image data unreadable (truncated?): {e}")))?;
    let n = width * height;
    let samples: Vec<u16> = if bit_depth == 8 {
        buf[..n].iter().map(|&b| u16::from(b)).collect()
    } else {
        buf[..2 * n].chunks_exact(2).map(|p| u16::from_be_bytes([p[0], p[1]])).collect()
    };
    Ok(GreyImage { width, height, bit_depth, samples })
}

/// Reads the IHDR dimensions ahead of the decoder, so that a 0-sized or absurd image is refused by its size.
fn check_header_size(bytes: &[u8]) -> std::result::Result<(), String> {
    const SIGNATURE: [u8; 8] = [137, 80, 78, 71, 13, 10, 26, 10];
    if bytes.len() < 24 || bytes[..8] != SIGNATURE || &bytes[12..16] != b"IHDR" {
        return Err("not a PNG file (missing signature or IHDR header)".into());
    }
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]) as usize;
    let (w, h) = (be(16), be(20));
    if w == 0 || h == 0 {
        return Err(format!("image is {w}×{h}; both sides must be positive"));
    }
    if w > MAX_SIDE || h > MAX_SIDE || w.saturating_mul(h) > MAX_VERTICES {
        return Err(format!("image is {w}×{h}: larger than {MAX_SIDE} per side or {MAX_VERTICES} pixels"));
    }
    Ok(())
}

/// Reads a grayscale PNG file.
pub fn read_grey_png(path: &Path) -> Result<GreyImage> {
    let io_err =
        |source| TerrainError::Io { action: "read height-map PNG", path: path.to_path_buf(), source };
    let len = std::fs::metadata(path).map_err(io_err)?.len();
    if len > MAX_PNG_BYTES {
        return Err(TerrainError::Png {
            path: path.to_path_buf(),
            reason: format!("file is {len} bytes, more than {MAX_PNG_BYTES}"),
        });
    }
    let bytes = std::fs::read(path).map_err(io_err)?;
    decode_grey_png(&bytes, path)
}

/// The height map of `image` at the scale of `sidecar` (the image's top row becomes the +y edge). `path` names
/// the image in errors, e.g. when its size disagrees with the sidecar's `rows`/`cols`.
pub fn heightmap_from_grey(image: &GreyImage, sidecar: &Sidecar, path: &Path) -> Result<Heightmap> {
    let err = |reason: String| TerrainError::Png { path: path.to_path_buf(), reason };
    if image.width < 2 || image.height < 2 {
        return Err(err(format!("image is {}×{}; need at least 2×2", image.width, image.height)));
    }
    for (name, want, got) in [("rows", sidecar.rows, image.height), ("cols", sidecar.cols, image.width)] {
        if want.is_some_and(|w| w != got) {
            return Err(err(format!("{got} pixels but the sidecar's `{name}` says {want:?}")));
        }
    }
    let (rows, cols) = (image.height, image.width);
    let scale = sidecar.size[2] / f64::from(image.max_level());
    let mut heights = vec![0.0; rows * cols];
    for (i, line) in image.samples.chunks_exact(cols).enumerate() {
        let r = rows - 1 - i;
        for (c, &g) in line.iter().enumerate() {
            heights[r * cols + c] = sidecar.pos[2] + f64::from(g) * scale;
        }
    }
    Heightmap::new(rows, cols, [sidecar.pos[0], sidecar.pos[1]], [sidecar.size[0], sidecar.size[1]], heights)
}
