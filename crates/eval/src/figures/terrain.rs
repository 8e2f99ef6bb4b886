//! Figs. 13–15 (and the course's figure): the terrain as a shaded height map with contour lines, the
//! centre-of-mass path(s) over it, and every pit rim and hill base drawn as a dashed circle. Equal scale on both axes; a colour bar gives the height.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::contour::{contour_segments, nice_levels};
use super::heightgrid::HeightGrid;
use super::render::{DrawResult, Figure};
use super::style::{tick, FAMILY, LABEL, LEGEND, LEGEND_AREA, LEGEND_ICON, TICK, TITLE};
use crate::obstacle::Obstacle;
use crate::trace::Trace;

/// Most display cells per axis (bounds the SVG to ≈ 14 k rectangles).
const MAX_CELLS: usize = 120;
/// Width of the plot area [px]; the height follows from the map's aspect ratio.
const PLOT_W: f64 = 1150.0;
/// Width of the colour-bar column [px].
const BAR_W: u32 = 240;
/// Height of the title band [px].
const TITLE_H: u32 = 70;
/// Path colours: strong against the earth colour map.
const PATH_COLOURS: [RGBColor; 4] =
    [RGBColor(200, 0, 160), RGBColor(230, 60, 0), RGBColor(20, 20, 20), RGBColor(255, 215, 0)];

/// A labelled path of the torso (centre of mass) in world (x, y) [m].
#[derive(Debug, Clone, PartialEq)]
pub struct LabelledPath {
    /// Legend text.
    pub label: String,
    /// World (x, y) points [m].
    pub points: Vec<[f64; 2]>,
}

impl LabelledPath {
    /// The torso's path in a trace.
    pub fn from_trace(label: impl Into<String>, trace: &Trace) -> Self {
        Self { label: label.into(), points: trace.rows.iter().map(|r| [r.pos[0], r.pos[1]]).collect() }
    }
}

/// A terrain figure.
#[derive(Debug, Clone, PartialEq)]
pub struct TerrainMap {
    /// Title above the plot.
    pub title: String,
    /// The terrain (validate it with [`HeightGrid::validate`] first).
    pub grid: HeightGrid,
    /// Its obstacle (or a course's obstacles), each drawn as a dashed circle.
    pub obstacle: Obstacle,
    /// One or more paths.
    pub paths: Vec<LabelledPath>,
}

/// Height → colour: navy, teal, green, tan, off-white (a muted "earth" ramp; `t` in [0, 1]).
fn earth(t: f64) -> RGBColor {
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [43.0, 58.0, 103.0]),
        (0.25, [59.0, 125.0, 140.0]),
        (0.5, [127.0, 183.0, 126.0]),
        (0.75, [217.0, 196.0, 138.0]),
        (1.0, [245.0, 239.0, 230.0]),
    ];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let k = STOPS.iter().rposition(|s| s.0 <= t).unwrap_or(0).min(STOPS.len() - 2);
    let ((t0, a), (t1, b)) = (STOPS[k], STOPS[k + 1]);
    let s = (t - t0) / (t1 - t0);
    let mix = |i: usize| (a[i] + s * (b[i] - a[i])).round() as u8;
    RGBColor(mix(0), mix(1), mix(2))
}

impl TerrainMap {
    /// Plot-area height [px] for an equal-scale map, kept within [350, 1100].
    fn plot_h(&self) -> f64 {
        (PLOT_W * self.grid.half_y / self.grid.half_x).clamp(350.0, 1100.0)
    }

    /// Height range shown, never empty.
    fn z_limits(&self) -> (f64, f64) {
        let (lo, hi) = self.grid.z_range();
        if hi > lo {
            (lo, hi)
        } else {
            (lo - 0.01, lo + 0.01)
        }
    }

    fn draw_map<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (x0, x1, y0, y1) = self.grid.extent();
        let (zlo, zhi) = self.z_limits();
        let mut chart = ChartBuilder::on(area)
            .margin(20)
            .x_label_area_size(90)
            .y_label_area_size(120)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("x [m]")
            .y_desc("y [m]")
            .x_label_formatter(&|v| tick(*v, x1 - x0))
            .y_label_formatter(&|v| tick(*v, y1 - y0))
            .axis_desc_style((FAMILY, LABEL))
            .label_style((FAMILY, TICK))
            .draw()?;
        let d = self.grid.display(MAX_CELLS);
        chart.draw_series((0..d.ny).flat_map(|i| (0..d.nx).map(move |j| (i, j))).map(|(i, j)| {
            let (cx, cy) = (d.x0 + j as f64 * d.dx, d.y0 + i as f64 * d.dy);
            let c = earth((d.z[i * d.nx + j] - zlo) / (zhi - zlo));
            Rectangle::new([(cx, cy), (cx + d.dx, cy + d.dy)], c.filled())
        }))?;
        let (xs, ys) = (d.xs(), d.ys());
        for level in nice_levels(zlo, zhi, 8) {
            // dark lines on the light end of the colour map, light ones on the dark end
            let shade = if (level - zlo) / (zhi - zlo) > 0.4 {
                RGBColor(30, 30, 30).mix(0.45)
            } else {
                WHITE.mix(0.5)
            };
            let contour_style = shade.stroke_width(1);
            let segs = contour_segments(&d.z, &xs, &ys, level);
            chart.draw_series(segs.into_iter().map(|s| PathElement::new(s.to_vec(), contour_style)))?;
        }
        self.draw_obstacle(&mut chart)?;
        self.draw_paths(&mut chart)?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .label_font((FAMILY, LEGEND))
            .legend_area_size(LEGEND_AREA)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .margin(14)
            .draw()?;
        Ok(())
    }

    fn draw_obstacle<DB: DrawingBackend>(
        &self,
        chart: &mut ChartContext<
            '_,
            DB,
            Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
        >,
    ) -> DrawResult<DB> {
        // One legend entry per kind of line, however many obstacles carry it.
        let (mut approach_labelled, mut pit_labelled, mut hill_labelled) = (false, false, false);
        for part in self.obstacle.parts() {
            let Some((c, r)) = part.footprint() else { continue };
            let circle = |r: f64| -> Vec<(f64, f64)> {
                (0..=144)
                    .map(|k| {
                        let a = k as f64 / 144.0 * std::f64::consts::TAU;
                        (c[0] + r * a.cos(), c[1] + r * a.sin())
                    })
                    .collect()
            };
            if let Obstacle::Pit { approach_width, .. } = *part {
                if approach_width > 0.0 {
                    let style = RGBColor(220, 0, 0).mix(0.6).stroke_width(2);
                    let series =
                        chart.draw_series(DashedLineSeries::new(circle(r + approach_width), 6, 8, style))?;
                    if !std::mem::replace(&mut approach_labelled, true) {
                        series
                            .label("pit approach (ground falls to the rim)")
                            .legend(move |(x, y)| PathElement::new([(x, y), (x + LEGEND_ICON, y)], style));
                    }
                }
            }
            let ring = circle(r);
            let style = RGBColor(220, 0, 0).stroke_width(4);
            chart.draw_series(std::iter::once(PathElement::new(ring.clone(), WHITE.stroke_width(8))))?;
            let series = chart.draw_series(DashedLineSeries::new(ring, 16, 10, style))?;
            let is_pit = matches!(part, Obstacle::Pit { .. });
            let labelled = if is_pit { &mut pit_labelled } else { &mut hill_labelled };
            if !std::mem::replace(labelled, true) {
                series
                    .label(if is_pit { "pit rim" } else { "hill base" })
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + LEGEND_ICON, y)], style));
            }
        }
        Ok(())
    }

    fn draw_paths<DB: DrawingBackend>(
        &self,
        chart: &mut ChartContext<
            '_,
            DB,
            Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
        >,
    ) -> DrawResult<DB> {
        for (i, p) in self.paths.iter().enumerate() {
            let c = PATH_COLOURS[i % PATH_COLOURS.len()];
            let pts: Vec<(f64, f64)> = p.points.iter().map(|q| (q[0], q[1])).collect();
            chart.draw_series(std::iter::once(PathElement::new(pts.clone(), WHITE.stroke_width(8))))?;
            chart
                .draw_series(std::iter::once(PathElement::new(pts.clone(), c.stroke_width(4))))?
                .label(&p.label)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + LEGEND_ICON, y)], c.stroke_width(5)));
        }
        // start and end markers on top of every path, in the legend once
        let ends: Vec<((f64, f64), (f64, f64))> = self
            .paths
            .iter()
            .filter_map(|p| Some(((*p.points.first()?).into(), (*p.points.last()?).into())))
            .collect();
        if ends.is_empty() {
            return Ok(());
        }
        chart.draw_series(ends.iter().map(|e| Circle::new(e.0, 9, WHITE.filled())))?;
        chart
            .draw_series(ends.iter().map(|e| Circle::new(e.0, 9, BLACK.stroke_width(3))))?
            .label("start")
            .legend(|(x, y)| Circle::new((x + LEGEND_ICON / 2, y), 9, BLACK.stroke_width(3)));
        chart
            .draw_series(ends.iter().map(|e| Cross::new(e.1, 10, BLACK.stroke_width(4))))?
            .label("end")
            .legend(|(x, y)| Cross::new((x + LEGEND_ICON / 2, y), 10, BLACK.stroke_width(4)));
        Ok(())
    }

    fn draw_bar<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (zlo, zhi) = self.z_limits();
        let mut bar = ChartBuilder::on(area)
            .margin(20)
            .margin_right(60)
            .x_label_area_size(90)
            .y_label_area_size(130)
            .build_cartesian_2d(0.0..1.0, zlo..zhi)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc("terrain height [m]")
            .y_label_formatter(&|v| tick(*v, zhi - zlo))
            .axis_desc_style((FAMILY, LABEL))
            .label_style((FAMILY, TICK))
            .y_labels(8)
            .draw()?;
        let n = 100;
        let dz = (zhi - zlo) / n as f64;
        bar.draw_series((0..n).map(|k| {
            let z = zlo + k as f64 * dz;
            Rectangle::new([(0.0, z), (1.0, z + dz)], earth((k as f64 + 0.5) / n as f64).filled())
        }))?;
        Ok(())
    }
}

impl Figure for TerrainMap {
    fn size(&self) -> (u32, u32) {
        let w = PLOT_W as u32 + 120 + 40 + BAR_W;
        let h = self.plot_h() as u32 + 90 + 40 + TITLE_H;
        (w, h)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let (top, body) = root.split_vertically(TITLE_H);
        let (tw, th) = top.dim_in_pixel();
        let style = TextStyle::from((FAMILY, TITLE).into_font()).pos(Pos::new(HPos::Center, VPos::Center));
        top.draw_text(&self.title, &style, ((tw / 2) as i32, (th / 2 + 6) as i32))?;
        let (w, _) = body.dim_in_pixel();
        let (map, bar) = body.split_horizontally(w.saturating_sub(BAR_W));
        self.draw_map(&map)?;
        self.draw_bar(&bar)
    }
}
