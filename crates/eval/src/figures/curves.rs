//! Fig. 8: episode return against environment steps, one colour per algorithm, the seeds as a shaded band.
//!
//! Each seed's points are averaged into `BINS` equal bins over the algorithm's step range (which also smooths
//! the noisy per-episode returns); a bin a seed has no point in is filled by linear interpolation between its
//! neighbouring bins, never extrapolated past the seed's own range. The line is the mean over the seeds with a
//! value in that bin, the band spans their minimum to maximum (no band for a single seed).

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use super::legend::{column_width, draw_column, Entry, Icon};
use super::render::{DrawResult, Figure};
use super::style::{algo_colour, fmt_steps, tick, FAMILY, LABEL, LINE, MAJOR_GRID, MINOR_GRID, TICK, TITLE};

/// Number of bins along the step axis.
const BINS: usize = 100;

/// One seed's training curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeedCurve {
    /// The run's seed.
    pub seed: u64,
    /// (environment step, episode return) pairs, in any order.
    pub points: Vec<(f64, f64)>,
}

/// All seeds of one algorithm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlgoCurves {
    /// Algorithm name (`SAC`, `PPO`, `TD3`).
    pub algo: String,
    /// One curve per seed.
    pub seeds: Vec<SeedCurve>,
}

/// One bin of an algorithm's band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandPoint {
    /// Bin centre [env steps].
    pub step: f64,
    /// Mean over seeds.
    pub mean: f64,
    /// Lowest seed.
    pub low: f64,
    /// Highest seed.
    pub high: f64,
}

/// The band of one algorithm (see the module doc); empty without finite points.
pub fn band(curves: &AlgoCurves) -> Vec<BandPoint> {
    let finite = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite();
    let steps = curves.seeds.iter().flat_map(|s| s.points.iter().filter(finite).map(|p| p.0));
    let (lo, hi) = steps.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    if !lo.is_finite() {
        return Vec::new();
    }
    let width = ((hi - lo) / BINS as f64).max(f64::MIN_POSITIVE);
    let per_seed: Vec<Vec<Option<f64>>> = curves.seeds.iter().map(|s| binned(&s.points, lo, width)).collect();
    (0..BINS)
        .filter_map(|b| {
            let vals: Vec<f64> = per_seed.iter().filter_map(|s| s[b]).collect();
            if vals.is_empty() {
                return None;
            }
            let mean = vals.iter().sum::<f64>() / vals.len() as f64;
            let low = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let high = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            Some(BandPoint { step: lo + (b as f64 + 0.5) * width, mean, low, high })
        })
        .collect()
}

/// Bin means of one seed, gaps inside its range filled linearly.
fn binned(points: &[(f64, f64)], lo: f64, width: f64) -> Vec<Option<f64>> {
    let mut sum = vec![(0.0, 0usize); BINS];
    for &(x, y) in points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
        let b = (((x - lo) / width) as usize).min(BINS - 1);
        sum[b] = (sum[b].0 + y, sum[b].1 + 1);
    }
    let mut out: Vec<Option<f64>> = sum.iter().map(|&(s, n)| (n > 0).then(|| s / n as f64)).collect();
    let filled: Vec<usize> = (0..BINS).filter(|&b| out[b].is_some()).collect();
    for pair in filled.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let (ya, yb) = (out[a].unwrap_or(0.0), out[b].unwrap_or(0.0));
        for (k, slot) in out.iter_mut().enumerate().take(b).skip(a + 1) {
            *slot = Some(ya + (yb - ya) * (k - a) as f64 / (b - a) as f64);
        }
    }
    out
}

/// Fig. 8 as a [`Figure`]: the line is the mean over seeds, the band their min–max.
#[derive(Debug, Clone)]
pub struct TrainingCurves {
    /// Title above the plot.
    pub title: String,
    /// One entry per algorithm.
    pub algos: Vec<AlgoCurves>,
}

impl TrainingCurves {
    fn legend(&self) -> Vec<Entry> {
        let plural = |n: usize| if n == 1 { "" } else { "s" };
        self.algos
            .iter()
            .enumerate()
            .map(|(i, a)| Entry {
                label: format!("{} ({} seed{})", a.algo, a.seeds.len(), plural(a.seeds.len())),
                colour: algo_colour(&a.algo, i),
                icon: Icon::Band,
            })
            .collect()
    }

    fn legend_width(&self) -> u32 {
        column_width(self.legend().iter().map(|e| e.label.chars().count()))
    }
}

impl Figure for TrainingCurves {
    fn size(&self) -> (u32, u32) {
        (1400 + self.legend_width(), 900)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (w, _) = root.dim_in_pixel();
        let (plot, side) = root.split_horizontally(w.saturating_sub(self.legend_width()));
        let bands: Vec<(usize, &AlgoCurves, Vec<BandPoint>)> = self
            .algos
            .iter()
            .enumerate()
            .map(|(i, a)| (i, a, band(a)))
            .filter(|(_, _, b)| !b.is_empty())
            .collect();
        let all = bands.iter().flat_map(|(_, _, b)| b.iter());
        let (x0, x1, y0, y1) = all
            .fold((f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY), |r, p| {
                (r.0.min(p.step), r.1.max(p.step), r.2.min(p.low), r.3.max(p.high))
            });
        let (x0, x1) = if x0 < x1 { (x0.min(0.0), x1) } else { (0.0, 1.0) };
        let pad = if y1 > y0 { 0.05 * (y1 - y0) } else { 1.0 };
        let (y0, y1) = if y0.is_finite() { (y0 - pad, y1 + pad) } else { (0.0, 1.0) };
        let mut chart = ChartBuilder::on(&plot)
            .caption(&self.title, (FAMILY, TITLE))
            .margin(24)
            .x_label_area_size(90)
            .y_label_area_size(130)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc("environment steps")
            .y_desc("episode return")
            .axis_desc_style((FAMILY, LABEL))
            .label_style((FAMILY, TICK))
            .x_label_formatter(&|x| fmt_steps(*x))
            .y_label_formatter(&|y| tick(*y, y1 - y0))
            .light_line_style(MINOR_GRID)
            .bold_line_style(MAJOR_GRID)
            .draw()?;
        for (i, algo, pts) in &bands {
            let c = algo_colour(&algo.algo, *i);
            if algo.seeds.len() > 1 {
                let mut outline: Vec<(f64, f64)> = pts.iter().map(|p| (p.step, p.high)).collect();
                outline.extend(pts.iter().rev().map(|p| (p.step, p.low)));
                chart.draw_series(std::iter::once(Polygon::new(outline, c.mix(0.22).filled())))?;
            }
            // Segment by segment: plotters joins a thick polyline with unlimited miters, so a noisy single-seed
            // curve's sharp zig-zags drew spikes far past the plot area.
            let style = c.stroke_width(LINE);
            let segments = pts
                .windows(2)
                .map(|w| PathElement::new(vec![(w[0].step, w[0].mean), (w[1].step, w[1].mean)], style));
            chart.draw_series(segments)?;
        }
        draw_column(&side, &self.legend(), 90)
    }
}
