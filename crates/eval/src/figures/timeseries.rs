//! Figs. 9–12: a quantity of the torso over time, one line per episode (typically one per task), with an
//! optional horizontal target line (the 0.4 m/s of Fig. 9).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::render::{DrawResult, Figure};
use super::style::{colour, FAMILY, LABEL, LEGEND, LINE, TICK, TITLE};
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
}

impl TimeSeries {
    /// The figure of `q` for labelled traces; Fig. 9 gets the first trace's target speed as its target line.
    pub fn from_traces(q: Quantity, traces: &[(String, &Trace)]) -> Self {
        let series = traces
            .iter()
            .map(|(label, tr)| Series { label: label.clone(), points: tr.rows.iter().map(|r| (r.t, q.value(r))).collect() })
            .collect();
        let target = match (q, traces.first()) {
            (Quantity::Speed, Some((_, tr))) => Some((tr.v_target, format!("target {} m/s", tr.v_target))),
            _ => None,
        };
        Self { title: q.title().into(), y_desc: q.axis().into(), series, target }
    }

    /// (x0, x1, y0, y1) over every finite point and the target, padded by 8 % in y.
    fn ranges(&self) -> (f64, f64, f64, f64) {
        let pts = self.series.iter().flat_map(|s| s.points.iter()).filter(|p| p.0.is_finite() && p.1.is_finite());
        let init = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        let (mut x0, mut x1, mut y0, mut y1) =
            pts.fold(init, |r, p| (r.0.min(p.0), r.1.max(p.0), r.2.min(p.1), r.3.max(p.1)));
        if let Some((v, _)) = self.target {
            (y0, y1) = (y0.min(v), y1.max(v));
        }
        if !(x0 < x1) {
            (x0, x1) = (0.0, 1.0);
        }
        if !y0.is_finite() {
            (y0, y1) = (-1.0, 1.0);
        }
        let pad = if y1 > y0 { 0.08 * (y1 - y0) } else { 0.1 * y0.abs().max(0.01) };
        (x0, x1, y0 - pad, y1 + pad)
    }
}

impl Figure for TimeSeries {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (x0, x1, y0, y1) = self.ranges();
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, (FAMILY, TITLE))
            .margin(24)
            .x_label_area_size(90)
            .y_label_area_size(130)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc(&self.y_desc)
            .axis_desc_style((FAMILY, LABEL))
            .label_style((FAMILY, TICK))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (i, s) in self.series.iter().enumerate() {
            let c = colour(i);
            chart
                .draw_series(LineSeries::new(s.points.iter().copied(), c.stroke_width(LINE)))?
                .label(&s.label)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 36, y)], c.stroke_width(LINE + 1)));
        }
        if let Some((v, label)) = &self.target {
            let style = BLACK.stroke_width(LINE);
            chart
                .draw_series(DashedLineSeries::new([(x0, *v), (x1, *v)], 14, 10, style))?
                .label(label)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 36, y)], style));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font((FAMILY, LEGEND))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .margin(16)
            .draw()?;
        Ok(())
    }
}
