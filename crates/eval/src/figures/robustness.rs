//! The robustness figure: success rate under each perturbation (`hexapod robustness` rows), one bar
//! per controller, with the episode count in the title so that coarse cells read as coarse.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Deserialize;

use super::legend::{column_width, draw_column, Entry, Icon};
use super::render::{DrawResult, Figure};
use super::style::{colour, FAMILY, LABEL, MAJOR_GRID, MINOR_GRID, TICK, TITLE};
use crate::error::{EvalError, Result};

/// One cell of a robustness table.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RobustnessCell {
    /// Perturbation group (`nominal`, `mass`, …, `deploy`).
    pub perturbation: String,
    /// Magnitude (1 = the deploy ranges).
    pub magnitude: f64,
    /// Fraction of successful episodes (`None`: no episode).
    pub success_rate: Option<f64>,
}

/// One controller's table, as `hexapod robustness --json` writes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RobustnessRun {
    /// Episodes per cell.
    pub episodes: usize,
    /// Task.
    pub task: String,
    /// The cells, in the order they were run.
    pub rows: Vec<RobustnessCell>,
}

impl RobustnessRun {
    /// Parses a robustness JSON file's text (`origin` names it in errors).
    pub fn from_json(text: &str, origin: &str) -> Result<Self> {
        serde_json::from_str(text).map_err(|e| EvalError::parse(origin, e))
    }
}

/// Grouped bars: for each cell of the first run, one bar per labelled run.
#[derive(Debug, Clone)]
pub struct RobustnessFigure {
    /// Title above the plot.
    pub title: String,
    /// `(label, run)` per controller; every run must hold the first run's cells in its order.
    pub runs: Vec<(String, RobustnessRun)>,
}

impl RobustnessFigure {
    /// Checks that every run has the first run's cells (perturbation and magnitude, in order).
    pub fn validate(&self) -> Result<()> {
        let Some((_, first)) = self.runs.first() else {
            return Err(EvalError::Input("robustness figure: no run".into()));
        };
        let key = |c: &RobustnessCell| (c.perturbation.clone(), c.magnitude.to_bits());
        let want: Vec<_> = first.rows.iter().map(key).collect();
        for (label, run) in &self.runs[1..] {
            if run.rows.iter().map(key).collect::<Vec<_>>() != want {
                let reason =
                    format!("robustness figure: `{label}` has other perturbation rows than the first run");
                return Err(EvalError::Input(reason));
            }
        }
        Ok(())
    }

    fn categories(&self) -> Vec<String> {
        let rows = self.runs.first().map_or(&[][..], |(_, r)| &r.rows[..]);
        rows.iter()
            .map(|c| match c.magnitude {
                0.0 => c.perturbation.clone(),
                m => format!("{} ×{m}", c.perturbation),
            })
            .collect()
    }

    fn legend(&self) -> Vec<Entry> {
        let entry = |(i, (label, run)): (usize, &(String, RobustnessRun))| Entry {
            label: format!("{label} ({}, {} ep.)", run.task, run.episodes),
            colour: colour(i),
            icon: Icon::Line,
        };
        self.runs.iter().enumerate().map(entry).collect()
    }
}

impl Figure for RobustnessFigure {
    fn size(&self) -> (u32, u32) {
        let legend = column_width(self.legend().iter().map(|e| e.label.chars().count()));
        (1500 + legend, 900)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let legend = self.legend();
        let (w, _) = root.dim_in_pixel();
        let lw = column_width(legend.iter().map(|e| e.label.chars().count()));
        let (plot, side) = root.split_horizontally(w.saturating_sub(lw));
        let cats = self.categories();
        let n = cats.len().max(1) as f64;
        let mut chart = ChartBuilder::on(&plot)
            .caption(&self.title, (FAMILY, TITLE))
            .margin(24)
            .x_label_area_size(150)
            .y_label_area_size(120)
            .build_cartesian_2d(0.0..n, 0.0..100.0)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(0)
            .y_desc("success [%]")
            .y_label_formatter(&|y| format!("{y:.0}"))
            .axis_desc_style((FAMILY, LABEL))
            .label_style((FAMILY, TICK))
            .light_line_style(MINOR_GRID)
            .bold_line_style(MAJOR_GRID)
            .draw()?;
        let k = self.runs.len().max(1) as f64;
        let bar = 0.8 / k;
        for (i, (_, run)) in self.runs.iter().enumerate() {
            let c = colour(i);
            let bars = run.rows.iter().enumerate().filter_map(|(j, cell)| {
                // A rate of 0 stays visible as a sliver, apart from a cell with no episode.
                let y = (100.0 * cell.success_rate?).max(0.6);
                let x0 = j as f64 + 0.1 + i as f64 * bar;
                Some(Rectangle::new([(x0, 0.0), (x0 + bar * 0.92, y)], c.filled()))
            });
            chart.draw_series(bars)?;
        }
        let text = TextStyle::from((FAMILY, TICK).into_font())
            .transform(FontTransform::Rotate270)
            .pos(Pos::new(HPos::Right, VPos::Center));
        for (j, name) in cats.iter().enumerate() {
            let (x, y) = chart.backend_coord(&(j as f64 + 0.5, 0.0));
            plot.draw_text(name, &text, (x, y + 12))?;
        }
        draw_column(&side, &legend, 90)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(rates: &[(&str, f64, f64)]) -> RobustnessRun {
        let rows = rates
            .iter()
            .map(|&(p, m, s)| RobustnessCell { perturbation: p.into(), magnitude: m, success_rate: Some(s) })
            .collect();
        RobustnessRun { episodes: 5, task: "walk".into(), rows }
    }

    #[test]
    fn runs_with_other_rows_are_refused_and_categories_name_the_magnitude() {
        let a = run(&[("nominal", 0.0, 1.0), ("mass", 1.0, 0.8)]);
        let b = run(&[("nominal", 0.0, 1.0), ("mass", 0.5, 0.8)]);
        let fig =
            RobustnessFigure { title: "t".into(), runs: vec![("a".into(), a.clone()), ("b".into(), b)] };
        assert!(fig.validate().is_err());
        let ok = RobustnessFigure { title: "t".into(), runs: vec![("a".into(), a.clone()), ("c".into(), a)] };
        ok.validate().expect("same rows");
        assert_eq!(ok.categories(), vec!["nominal".to_string(), "mass ×1".to_string()]);
        assert!(RobustnessFigure { title: "t".into(), runs: vec![] }.validate().is_err());
    }
}
