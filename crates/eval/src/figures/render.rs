//! Drawing a [`Figure`] once into an RGB buffer (encoded as PNG) and once into SVG text, each written atomically.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::style::ensure_font;
use crate::error::{EvalError, Result};
use crate::io::write_atomic;

/// Result of drawing on a backend.
pub type DrawResult<DB> = std::result::Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Something that can draw itself on any plotters backend.
pub trait Figure {
    /// Size in pixels (width, height).
    fn size(&self) -> (u32, u32) {
        (1500, 900)
    }

    /// Draws the whole figure on `root` (already sized to [`Figure::size`]).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// Writes `<dir>/<stem>.png` and `<dir>/<stem>.svg`, returning both paths.
pub fn render(fig: &impl Figure, dir: &Path, stem: &str) -> Result<Vec<PathBuf>> {
    ensure_font();
    let (png_path, svg_path) = (dir.join(format!("{stem}.png")), dir.join(format!("{stem}.svg")));
    write_atomic(&png_path, &render_png(fig, &png_path)?)?;
    write_atomic(&svg_path, render_svg(fig, &svg_path)?.as_bytes())?;
    Ok(vec![png_path, svg_path])
}

fn plot_err(path: &Path, e: impl ToString) -> EvalError {
    EvalError::Plot { path: path.into(), reason: e.to_string() }
}

fn render_png(fig: &impl Figure, path: &Path) -> Result<Vec<u8>> {
    let (w, h) = fig.size();
    let mut buf = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
        fig.draw(&root).map_err(|e| plot_err(path, e))?;
        root.present().map_err(|e| plot_err(path, e))?;
    }
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, w, h);
    enc.set_compression(png::Compression::Best);
    enc.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().map_err(|e| plot_err(path, e))?;
    writer.write_image_data(&buf).map_err(|e| plot_err(path, e))?;
    writer.finish().map_err(|e| plot_err(path, e))?;
    Ok(out)
}

fn render_svg(fig: &impl Figure, path: &Path) -> Result<String> {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, fig.size()).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
        fig.draw(&root).map_err(|e| plot_err(path, e))?;
        root.present().map_err(|e| plot_err(path, e))?;
    }
    Ok(text)
}
