//! A legend drawn in its own column beside the plot, so it never hides data.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::render::DrawResult;
use super::style::{FAMILY, LEGEND, LEGEND_ICON, LINE};

/// How an entry's icon looks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Icon {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
    /// A filled box over a line (a band with its mean).
    Band,
}

/// One legend entry.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// Text.
    pub label: String,
    /// Colour of the icon.
    pub colour: RGBColor,
    /// Icon kind.
    pub icon: Icon,
}

/// Width [px] of a legend column for these labels: icon, gap, text (≈ 0.62 em per character), padding.
pub fn column_width(labels: impl Iterator<Item = usize>) -> u32 {
    let chars = labels.max().unwrap_or(0) as f64;
    (LEGEND_ICON as f64 + 20.0 + 0.62 * LEGEND as f64 * chars + 40.0) as u32
}

/// Draws the entries top-down in `area`, starting `top` px from its top.
pub fn draw_column<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
    top: i32,
) -> DrawResult<DB> {
    let row = (LEGEND as f64 * 1.5) as i32;
    let text = TextStyle::from((FAMILY, LEGEND).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    for (k, e) in entries.iter().enumerate() {
        let (x, y) = (12, top + k as i32 * row + row / 2);
        let line = [(x, y), (x + LEGEND_ICON, y)];
        match e.icon {
            Icon::Line => area.draw(&PathElement::new(line, e.colour.stroke_width(LINE + 1)))?,
            Icon::Band => {
                area.draw(&Rectangle::new(
                    [(x, y - 10), (x + LEGEND_ICON, y + 10)],
                    e.colour.mix(0.25).filled(),
                ))?;
                area.draw(&PathElement::new(line, e.colour.stroke_width(LINE + 1)))?;
            }
            Icon::Dashed => {
                for s in (0..LEGEND_ICON).step_by(16) {
                    let seg = [(x + s, y), (x + (s + 10).min(LEGEND_ICON), y)];
                    area.draw(&PathElement::new(seg, e.colour.stroke_width(LINE)))?;
                }
            }
        }
        area.draw_text(&e.label, &text, (x + LEGEND_ICON + 14, y))?;
    }
    Ok(())
}
