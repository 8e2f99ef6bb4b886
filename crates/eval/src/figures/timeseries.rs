//! Figs. 9–12: a quantity of the torso over time, one line per episode (typically one per task), with an
//! optional horizontal target line (the 0.4 m/s of Fig. 9).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::legend::{column_width, draw_column, Entry, Icon};
use super::render::{DrawResult, Figure};
use super::style::{colour, tick, FAMILY, LABEL, LINE, MAJOR_GRID, MINOR_GRID, TICK, TITLE};
use crate::trace::{Trace, TraceRow};

/// What a time-series figure shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Forward speed along the start heading, with the target line (Fig. 9).
    Speed,
    /// Torso vertical acceleration (Fig. 10).
    VerticalAcc,
    /// Roll (Fig. 11).
    Roll,
    /// Pitch (Fig. 12).
    Pitch,
}

impl Quantity {
    /// All four, in figure order.
    pub const ALL: [Quantity; 4] = [Quantity::Speed, Quantity::VerticalAcc, Quantity::Roll, Quantity::Pitch];

    /// Figure file stem.
    pub fn stem(self) -> &'static str {
        match self {
            Quantity::Speed => "fig09_speed",
            Quantity::VerticalAcc => "fig10_vertical_acc",
            Quantity::Roll => "fig11_roll",
            Quantity::Pitch => "fig12_pitch",
        }
    }

    /// Title of the figure.
    pub fn title(self) -> &'static str {
        match self {
            Quantity::Speed => "Fig. 9 – forward speed",
            Quantity::VerticalAcc => "Fig. 10 – vertical acceleration of the torso",
            Quantity::Roll => "Fig. 11 – oscillation around roll",
            Quantity::Pitch => "Fig. 12 – oscillation around pitch",
        }
    }

    /// Y-axis description with unit.
    pub fn axis(self) -> &'static str {
        match self {
            Quantity::Speed => "forward speed [m/s]",
            Quantity::VerticalAcc => "vertical acceleration [m/s²]",
            Quantity::Roll => "roll [rad]",
            Quantity::Pitch => "pitch [rad]",
        }
    }

    /// The value of one trace row.
    pub fn value(self, r: &TraceRow) -> f64 {
        match self {
            Quantity::Speed => r.speed,
            Quantity::VerticalAcc => r.vert_acc,
            Quantity::Roll => r.rpy[0],
            Quantity::Pitch => r.rpy[1],
        }
    }
}

/// One labelled line.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// (t [s], value) pairs.
    pub points: Vec<(f64, f64)>,
}

/// A time-series figure.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeSeries {
    /// Title above the plot.
    pub title: String,
    /// Y-axis description with unit.
    pub y_desc: String,
    /// The lines.
    pub series: Vec<Series>,
    /// A horizontal reference line: (value, legend text).
    pub target: Option<(f64, String)>,
    /// One panel per series (same axes, stacked) instead of all lines over each other.
    pub stacked: bool,
}

/// Height of one stacked panel [px].
const PANEL_H: u32 = 250;
/// Height of the time axis under the last panel [px].
const X_AXIS_H: u32 = 90;
/// Height of the title band of a stacked figure [px].
const TITLE_H: u32 = 70;
/// Width of the band holding the rotated y description of a stacked figure [px].
const Y_BAND_W: u32 = 60;

impl TimeSeries {
    /// The figure of `q` for labelled traces, stacked one panel per trace; Fig. 9 gets the first trace's target
    /// speed as its target line.
    pub fn from_traces(q: Quantity, traces: &[(String, &Trace)]) -> Self {
        let series = traces
            .iter()
            .map(|(label, tr)| Series {
                label: label.clone(),
                points: tr.rows.iter().map(|r| (r.t, q.value(r))).collect(),
            })
            .collect();
        let target = match (q, traces.first()) {
            (Quantity::Speed, Some((_, tr))) => Some((tr.v_target, format!("target {} m/s", tr.v_target))),
            _ => None,
        };
        Self { title: q.title().into(), y_desc: q.axis().into(), series, target, stacked: true }
    }

    /// (x0, x1, y0, y1) over every finite point and the target, padded by 8 % in y (30 % above when stacked,
    /// to leave room for the panel's label).
    fn ranges(&self) -> (f64, f64, f64, f64) {
        let pts =
            self.series.iter().flat_map(|s| s.points.iter()).filter(|p| p.0.is_finite() && p.1.is_finite());
        let init = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        let (mut x0, mut x1, mut y0, mut y1) =
            pts.fold(init, |r, p| (r.0.min(p.0), r.1.max(p.0), r.2.min(p.1), r.3.max(p.1)));
        if let Some((v, _)) = self.target {
            (y0, y1) = (y0.min(v), y1.max(v));
        }
        if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less) {
            (x0, x1) = (0.0, 1.0);
        }
        if !y0.is_finite() {
            (y0, y1) = (-1.0, 1.0);
        }
        let pad = if y1 > y0 { 0.08 * (y1 - y0) } else { 0.1 * y0.abs().max(0.01) };
        let top = if self.is_stacked() { 0.3 / 0.08 * pad } else { pad };
        (x0, x1, y0 - pad, y1 + top)
    }
}

impl TimeSeries {
    fn legend(&self) -> Vec<Entry> {
        let mut e: Vec<Entry> = self
            .series
            .iter()
            .enumerate()
            .map(|(i, s)| Entry { label: s.label.clone(), colour: colour(i), icon: Icon::Line })
            .collect();
        if let Some((_, label)) = &self.target {
            e.push(Entry { label: label.clone(), colour: BLACK, icon: Icon::Dashed });
        }
        e
    }

    fn legend_width(&self) -> u32 {
        column_width(self.legend().iter().map(|e| e.label.chars().count()))
    }
}

impl Figure for TimeSeries {
    fn size(&self) -> (u32, u32) {
        let h = if self.is_stacked() {
            TITLE_H + self.series.len() as u32 * PANEL_H + X_AXIS_H + 30
        } else {
            900
        };
        (1400 + self.legend_width(), h)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (w, _) = root.dim_in_pixel();
        let (plot, side) = root.split_horizontally(w.saturating_sub(self.legend_width()));
        let all: Vec<usize> = (0..self.series.len()).collect();
        if !self.is_stacked() {
            self.draw_panel(&plot, &all, true, Some(&self.title), Some(&self.y_desc))?;
            return draw_column(&side, &self.legend(), 90);
        }
        let (top, rest) = plot.split_vertically(TITLE_H);
        let (tw, th) = top.dim_in_pixel();
        let centre = |f: TextStyle<'static>| f.pos(Pos::new(HPos::Center, VPos::Center));
        top.draw_text(
            &self.title,
            &centre((FAMILY, TITLE).into_font().into()),
            (tw as i32 / 2, th as i32 / 2),
        )?;
        let (band, panels) = rest.split_horizontally(Y_BAND_W);
        let (bw, bh) = band.dim_in_pixel();
        let rotated =
            centre(TextStyle::from((FAMILY, LABEL).into_font()).transform(FontTransform::Rotate270));
        band.draw_text(&self.y_desc, &rotated, (bw as i32 / 2, (bh - X_AXIS_H) as i32 / 2))?;
        let breaks: Vec<u32> = (1..self.series.len() as u32).map(|k| k * PANEL_H).collect();
        let areas = panels.split_by_breakpoints(Vec::<u32>::new(), breaks);
        for (k, area) in areas.iter().enumerate() {
            self.draw_panel(area, &[k], k + 1 == self.series.len(), None, None)?;
        }
        draw_column(&side, &self.legend(), TITLE_H as i32)
    }
}

impl TimeSeries {
    /// One panel per series when there are several and `stacked` is set.
    fn is_stacked(&self) -> bool {
        self.stacked && self.series.len() > 1
    }

    /// A chart of the series `which` (shared ranges); the time axis only when `x_axis`.
    fn draw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        which: &[usize],
        x_axis: bool,
        caption: Option<&str>,
        y_desc: Option<&str>,
    ) -> DrawResult<DB> {
        let (x0, x1, y0, y1) = self.ranges();
        let mut builder = ChartBuilder::on(area);
        if let Some(c) = caption {
            builder.caption(c, (FAMILY, TITLE));
        }
        let mut chart = builder
            .margin(if caption.is_some() { 24 } else { 10 })
            .margin_right(24)
            .x_label_area_size(if x_axis { X_AXIS_H } else { 0 })
            .y_label_area_size(if y_desc.is_some() { 130 } else { 110 })
            .build_cartesian_2d(x0..x1, y0..y1)?;
        let (fx, fy) = (|x: &f64| tick(*x, x1 - x0), |y: &f64| tick(*y, y1 - y0));
        let mut mesh = chart.configure_mesh();
        mesh.x_desc("time [s]")
            .axis_desc_style((FAMILY, LABEL))
            .label_style((FAMILY, TICK))
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .y_labels(if caption.is_some() { 10 } else { 5 })
            .light_line_style(MINOR_GRID)
            .bold_line_style(MAJOR_GRID);
        if let Some(d) = y_desc {
            mesh.y_desc(d);
        }
        mesh.draw()?;
        for &i in which {
            let s = &self.series[i];
            chart.draw_series(LineSeries::new(s.points.iter().copied(), colour(i).stroke_width(LINE)))?;
        }
        if let Some((v, _)) = &self.target {
            let style = BLACK.stroke_width(LINE);
            chart.draw_series(DashedLineSeries::new([(x0, *v), (x1, *v)], 14, 10, style))?;
        }
        if let [only] = which {
            let c = colour(*only);
            let font = TextStyle::from((FAMILY, TICK).into_font()).color(&c);
            let at = (x0 + 0.01 * (x1 - x0), y1 - 0.04 * (y1 - y0));
            chart.draw_series(std::iter::once(Text::new(self.series[*only].label.clone(), at, font)))?;
        }
        Ok(())
    }
}
