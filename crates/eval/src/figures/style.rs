//! Shared look: the shipped font, sizes chosen to stay legible when a 1500 px figure is shown at half width, and
//! the colour cycle.

use std::sync::Once;

use plotters::style::{register_font, FontStyle, RGBColor};

/// DejaVu Sans (Bitstream Vera licence, `assets/DejaVuSans-LICENSE.txt`), so text renders with no system fonts.
static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
/// Family name every text style uses.
pub const FAMILY: &str = "sans-serif";

/// Figure title size [px].
pub const TITLE: u32 = 40;
/// Axis description size [px].
pub const LABEL: u32 = 34;
/// Tick label size [px].
pub const TICK: u32 = 28;
/// Legend text size [px].
pub const LEGEND: u32 = 28;
/// Width of data lines [px].
pub const LINE: u32 = 3;

/// Registers the shipped font once per process (plotters' `ab_glyph` backend has no system fonts).
pub fn ensure_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The embedded file is a valid TrueType font; a failure would only leave text undrawn, so ignore it.
        let _ = register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

/// Tableau-10 colours, for series in order.
const CYCLE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

/// The i-th colour of the cycle.
pub fn colour(i: usize) -> RGBColor {
    CYCLE[i % CYCLE.len()]
}

/// Fixed colours for the algorithms so that SAC is the same blue in every figure; others take the cycle.
pub fn algo_colour(name: &str, index: usize) -> RGBColor {
    match name.to_ascii_lowercase().as_str() {
        "sac" => CYCLE[0],
        "ppo" => CYCLE[1],
        "td3" => CYCLE[2],
        "tripod" => CYCLE[7],
        _ => colour(index + 3),
    }
}

/// Formats an environment step count compactly: 950, 12k, 1.5M.
pub fn fmt_steps(x: f64) -> String {
    let a = x.abs();
    if a >= 1e6 {
        format!("{}M", trim(x / 1e6))
    } else if a >= 1e3 {
        format!("{}k", trim(x / 1e3))
    } else {
        trim(x)
    }
}

fn trim(x: f64) -> String {
    let s = format!("{x:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Width of the legend's icon column [px]; icons are drawn `LEGEND_ICON` wide inside it.
pub const LEGEND_AREA: u32 = 60;
/// Width of a legend icon [px].
pub const LEGEND_ICON: i32 = 40;

/// Tick label for value `v` on an axis spanning `span`: as many decimals as a step of about span/8 needs.
pub fn tick(v: f64, span: f64) -> String {
    let step = (span.abs() / 8.0).max(1e-12);
    let decimals = (-step.log10().floor()).clamp(0.0, 6.0) as usize;
    let s = format!("{v:.decimals$}");
    // avoid "-0" / "-0.00"
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// Colour of the minor grid lines.
pub const MINOR_GRID: RGBColor = RGBColor(242, 242, 242);
/// Colour of the major grid lines.
pub const MAJOR_GRID: RGBColor = RGBColor(205, 205, 205);
