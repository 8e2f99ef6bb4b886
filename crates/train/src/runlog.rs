//! A run's logs: scalars (CSV + TensorBoard), a JSON-lines event log, the progress line.

use std::path::{Path, PathBuf};

use hexapod_eval::EvalFile;
use hexapod_log::{log_json_line, Progress, ScalarLogger};

use crate::adapter::EpisodeStats;
use crate::TrainError;

/// Log one update's losses every this many updates (keeps the CSV small).
const LOSS_EVERY: u64 = 100;

/// The logs of one run folder.
pub struct RunLog {
    scalars: ScalarLogger,
    events: PathBuf,
    progress: Progress,
    last_return: f64,
    last_speed: f64,
    error: Option<hexapod_log::LogError>,
}

impl RunLog {
    /// Open (append to, when resuming) the logs in `dir`.
    pub fn open(dir: &Path, resume: bool, total_steps: u64) -> Result<Self, TrainError> {
        Ok(Self {
            scalars: ScalarLogger::create(dir, resume)?,
            events: dir.join("events.jsonl"),
            progress: Progress::new(total_steps),
            last_return: f64::NAN,
            last_speed: f64::NAN,
            error: None,
        })
    }

    /// One update's scalars (sampled every [`LOSS_EVERY`] updates); errors surface at the next
    /// fallible call.
    pub fn losses(&mut self, update: u64, scalars: &[(String, f64)]) {
        if !update.is_multiple_of(LOSS_EVERY) || self.error.is_some() {
            return;
        }
        for (k, v) in scalars {
            if let Err(e) = self.scalars.log(update, &format!("losses/{k}"), *v) {
                self.error = Some(e);
            }
        }
    }

    /// Episodes finished in the last chunk, and its throughput, at env step `step`.
    pub fn episodes(&mut self, step: u64, eps: &[EpisodeStats], steps_per_s: f64) -> Result<(), TrainError> {
        if let Some(e) = self.error.take() {
            return Err(e.into());
        }
        for ep in eps {
            self.scalars.log(step, "charts/episode_return", ep.ret)?;
            self.scalars.log(step, "charts/episode_length", f64::from(ep.len))?;
            self.scalars.log(step, "charts/mean_speed_mps", ep.mean_speed)?;
            self.scalars.log(step, "charts/fell", f64::from(u8::from(ep.terminated)))?;
            for (name, v) in &ep.terms {
                self.scalars.log(step, &format!("reward/{name}"), *v)?;
            }
            (self.last_return, self.last_speed) = (ep.ret, ep.mean_speed);
        }
        self.scalars.log(step, "charts/steps_per_s", steps_per_s)?;
        let fields =
            [("ret", format!("{:.1}", self.last_return)), ("speed", format!("{:.2} m/s", self.last_speed))];
        self.progress.update(step, &fields.iter().map(|(k, v)| (*k, v.clone())).collect::<Vec<_>>());
        Ok(())
    }

    /// A held-out evaluation at env step `step`.
    pub fn eval(&mut self, step: u64, mean_return: f64, file: &EvalFile) -> Result<(), TrainError> {
        self.scalars.log(step, "eval/mean_return", mean_return)?;
        let s = serde_json::to_value(&file.summary).map_err(|e| TrainError::Serialize(e.to_string()))?;
        for key in
            ["mean_speed_mps", "lateral_deviation_max_m", "roll_std_rad", "pitch_std_rad", "falls", "success"]
        {
            if let Some(v) = s.get(key).and_then(|v| v.get("mean")).and_then(|v| v.as_f64()) {
                self.scalars.log(step, &format!("eval/{key}"), v)?;
            }
        }
        self.scalars.flush()?;
        Ok(())
    }

    /// Append a JSON event line.
    pub fn event(&mut self, v: serde_json::Value) -> Result<(), TrainError> {
        log_json_line(&self.events, &v)?;
        Ok(())
    }

    /// Flush everything and end the progress line.
    pub fn finish(&mut self) -> Result<(), TrainError> {
        self.scalars.flush()?;
        self.progress.finish();
        Ok(())
    }
}
