//! [`ScalarLogger`]: each scalar to the run folder's CSV and TensorBoard event file at once.

use crate::csv::{CsvWriter, CSV_FILE_NAME};
use crate::error::{LogError, Result};
use crate::tfevents::{find_event_files, unix_time_s, EventWriter};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Most time between two flushes to the OS while logging: a killed run loses at most this much.
/// (TensorBoard's own writers default to 120 s; 2 s costs nothing at a few hundred rows per second.)
pub const FLUSH_INTERVAL: Duration = Duration::from_secs(2);

/// Writes scalars to `<dir>/scalars.csv` and to a TensorBoard event file in `<dir>`.
///
/// Tags carry a prefix by kind, as CleanRL does: `charts/episode_return`, `losses/critic`,
/// `reward/speed`. Both files are flushed at least every [`FLUSH_INTERVAL`] while logging, on
/// [`ScalarLogger::flush`] and on drop.
#[derive(Debug)]
pub struct ScalarLogger {
    dir: PathBuf,
    csv: CsvWriter,
    events: EventWriter,
    last_flush: Instant,
}

impl ScalarLogger {
    /// Opens the logs of the run folder `dir` (created if absent).
    ///
    /// A fresh run (`resume == false`) refuses a folder that already holds scalars — a non-empty CSV or an
    /// event file — with [`LogError::AlreadyExists`], touching nothing. A resumed run appends to the CSV
    /// (keeping every complete row) and starts a new event file beside the old ones, as TensorBoard does;
    /// rows of steps past the checkpoint being resumed from are kept, so readers may see a step twice.
    pub fn create(dir: &Path, resume: bool) -> Result<Self> {
        std::fs::create_dir_all(dir).map_err(|e| LogError::io("create folder", dir, e))?;
        if !resume {
            if let Some(existing) = find_event_files(dir)?.into_iter().next() {
                return Err(LogError::AlreadyExists { path: existing });
            }
        }
        let csv = CsvWriter::create(&dir.join(CSV_FILE_NAME), resume)?;
        let events = EventWriter::create(dir)?;
        Ok(Self { dir: dir.to_path_buf(), csv, events, last_flush: Instant::now() })
    }

    /// Logs `value` under `tag` at `step`, stamped with the current wall time.
    pub fn log(&mut self, step: u64, tag: &str, value: f64) -> Result<()> {
        let wall_time = unix_time_s();
        self.csv.write_row(step, wall_time, tag, value)?;
        self.events.write_scalar(step, wall_time, tag, value)?;
        if self.last_flush.elapsed() >= FLUSH_INTERVAL {
            self.flush()?;
        }
        Ok(())
    }

    /// Pushes everything logged so far to the OS.
    pub fn flush(&mut self) -> Result<()> {
        self.last_flush = Instant::now();
        self.csv.flush()?;
        self.events.flush()
    }

    /// The run folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The CSV file.
    pub fn csv_path(&self) -> &Path {
        self.csv.path()
    }

    /// The event file this logger writes.
    pub fn events_path(&self) -> &Path {
        self.events.path()
    }
}
