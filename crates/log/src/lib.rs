//! Logging for training runs, with no heavy dependencies.
//!
//! - [`ScalarLogger`]: every scalar (`charts/episode_return`, `losses/critic`, `reward/speed`, ...) goes to
//!   `scalars.csv` (long format `step,wall_time_s,tag,value`) **and** to a TensorBoard event file
//!   `events.out.tfevents.<unix_ts>.<hostname>` in the run folder, so both a spreadsheet and the usual
//!   viewer (`tensorboard --logdir runs/`) work. Read them back with [`read_csv_scalars`] and
//!   [`read_events`].
//! - [`Progress`]: one progress line on stderr (`\r` redraw on a terminal, plain lines every 10 s in CI).
//! - [`log_json_line`]: one JSON object per line for run events (checkpoint written, eval result, ...).
//!
//! Every file is written by appending and flushed periodically and on drop, so a killed run loses at most
//! the last second or two of rows, and the readers tolerate the partial last line or record it may leave.
//!
//! ```no_run
//! # fn main() -> Result<(), hexapod_log::LogError> {
//! use hexapod_log::{Progress, ScalarLogger};
//! let mut scalars = ScalarLogger::create(std::path::Path::new("runs/sac_walk"), false)?;
//! let mut progress = Progress::new(100_000);
//! for step in (0..100_000u64).step_by(1000) {
//!     scalars.log(step, "charts/episode_return", 812.3)?;
//!     progress.update(step, &[("ret", "812.3".to_string())]);
//! }
//! progress.finish();
//! # Ok(())
//! # }
//! ```

pub mod crc32c;
mod csv;
mod error;
mod format;
mod jsonl;
mod progress;
mod proto;
mod scalars;
mod tfevents;

pub use csv::{read_csv_scalars, CsvWriter, CSV_FILE_NAME, CSV_HEADER};
pub use error::{LogError, Result};
pub use format::{format_count, format_duration};
pub use jsonl::{log_json_line, read_json_lines};
pub use progress::Progress;
pub use scalars::{ScalarLogger, FLUSH_INTERVAL};
pub use tfevents::{find_event_files, read_events, EventWriter, EVENT_FILE_PREFIX, FILE_VERSION};
