//! The paper's figures, each written as PNG and SVG: training curves (Fig. 8), time series (Figs. 9–12) and
//! terrain maps with the path over them (Figs. 13–15), and the robustness table's bars.

mod contour;
mod curves;
mod heightgrid;
mod legend;
mod render;
mod robustness;
mod style;
mod terrain;
mod timeseries;

pub use contour::{contour_segments, nice_levels};
pub use curves::{band, AlgoCurves, BandPoint, SeedCurve, TrainingCurves};
pub use heightgrid::{DisplayGrid, HeightGrid};
pub use legend::{Entry, Icon};
pub use render::{render, Figure};
pub use robustness::{RobustnessCell, RobustnessFigure, RobustnessRun};
pub use terrain::{LabelledPath, TerrainMap};
pub use timeseries::{Quantity, Series, TimeSeries};
