//! The report: every figure there is data for, and `report.md` with the measured numbers next to the paper's.

mod inputs;
mod markdown;
mod replays;
mod write;

pub use inputs::{EvalRun, ReplayLink, ReportInputs};
pub use markdown::{comparison_table, fmt_num, full_table, report_markdown};
pub use write::write_report;
