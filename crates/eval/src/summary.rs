//! Statistics over the episodes of one evaluation, and the eval JSON file that holds both.
//!
//! For every key of [`EpisodeMetrics`] the summary holds the number of episodes with a value (`n`; a null such as
//! a never-reached `time_to_target_s` counts in `missing`), the mean, the sample standard deviation (n − 1) and a
//! 95 % confidence interval of the mean, mean ± t₀.₉₇₅(n − 1)·std/√n (Student's t, exact for normally distributed
//! episodes, conservative for few of them). Booleans count as 0/1, so their mean is a rate. The count keys
//! (`falls`, `pit_entries`, `hill_climbed`, `passed_obstacle`, `success`, and on a course `obstacle_count`,
//! `obstacles_passed`) also carry their `sum`. Lists (a course's per-obstacle records) are not summarised.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{EvalError, Result};
use crate::io::{read_text, write_atomic};
use crate::metrics::{EpisodeMetrics, MetricParams, Task};
use crate::stats::{mean, std_sample, t975};

/// Keys whose per-episode values are counts, summed in the summary.
pub const COUNT_KEYS: [&str; 7] = [
    "falls",
    "pit_entries",
    "hill_climbed",
    "passed_obstacle",
    "success",
    "obstacle_count",
    "obstacles_passed",
];

/// The statistics of one key over the episodes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stat {
    /// Episodes with a value.
    pub n: usize,
    /// Episodes where the value was null.
    pub missing: usize,
    /// Mean; null when `n` = 0.
    pub mean: Option<f64>,
    /// Sample standard deviation; null when `n` < 2.
    pub std: Option<f64>,
    /// 95 % confidence interval of the mean, [low, high]; null when `n` < 2.
    pub ci95: Option<[f64; 2]>,
    /// Sum, for the count keys only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sum: Option<f64>,
}

/// Per-key statistics over the episodes, keyed as in [`EpisodeMetrics`].
pub type Summary = BTreeMap<String, Stat>;

/// Summarises the episodes (see the module doc).
pub fn summarise(episodes: &[EpisodeMetrics]) -> Result<Summary> {
    let mut values: BTreeMap<String, Vec<Option<f64>>> = BTreeMap::new();
    for ep in episodes {
        let json = serde_json::to_value(ep).map_err(|e| EvalError::Input(format!("episode metrics: {e}")))?;
        let Some(obj) = json.as_object() else { continue };
        for (key, v) in obj {
            let x = match v {
                serde_json::Value::Bool(b) => Some(f64::from(u8::from(*b))),
                serde_json::Value::Array(_) | serde_json::Value::Object(_) => continue,
                other => other.as_f64(),
            };
            values.entry(key.clone()).or_default().push(x);
        }
    }
    Ok(values.into_iter().map(|(k, v)| (k.clone(), stat(&v, COUNT_KEYS.contains(&k.as_str())))).collect())
}

fn stat(values: &[Option<f64>], is_count: bool) -> Stat {
    let x: Vec<f64> = values.iter().flatten().copied().collect();
    let n = x.len();
    let std = std_sample(&x);
    let m = (n > 0).then(|| mean(&x));
    let ci95 = match (m, std) {
        (Some(m), Some(s)) => {
            let half = t975(n - 1) * s / (n as f64).sqrt();
            Some([m - half, m + half])
        }
        _ => None,
    };
    Stat {
        n,
        missing: values.len() - n,
        mean: m,
        std,
        ci95,
        sum: is_count.then(|| x.iter().fold(0.0, |a, b| a + b)),
    }
}

/// The eval JSON: `{ task, seed, policy, controller, params, episodes: [...], summary: {...} }`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EvalFile {
    /// The task evaluated.
    pub task: Task,
    /// Seed the episodes' terrains were drawn from.
    pub seed: u64,
    /// The policy: its folder, or a name such as `tripod` for the scripted gait.
    pub policy: String,
    /// Controller kind (`policy`, `tripod`, ...), for the report's rows.
    #[serde(default)]
    pub controller: Option<String>,
    /// Thresholds the metrics used.
    #[serde(default)]
    pub params: MetricParams,
    /// One object per episode.
    pub episodes: Vec<EpisodeMetrics>,
    /// Ground truth of each episode's obstacle, in the order of `episodes` (absent from files
    /// written before it was recorded), so a failure can be traced to where the obstacle was.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub obstacles: Vec<crate::obstacle::Obstacle>,
    /// The observation slices the evaluated actor reads (`history/<slice>` for its window), so
    /// that anyone can check that nothing privileged is among them; empty for scripted
    /// controllers and for files written before it was recorded.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub actor_inputs: Vec<String>,
    /// `KEY=VALUE` overrides of the task's terrain the episodes ran on (`hexapod eval
    /// --terrain-set`); empty: the task's own terrain, the one every figure is reported on.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub terrain_overrides: Vec<String>,
    /// Per-key statistics over `episodes`.
    pub summary: Summary,
}

impl EvalFile {
    /// Builds the file, computing the summary from `episodes`.
    pub fn new(
        task: Task,
        seed: u64,
        policy: impl Into<String>,
        params: MetricParams,
        episodes: Vec<EpisodeMetrics>,
    ) -> Result<Self> {
        let summary = summarise(&episodes)?;
        Ok(Self {
            task,
            seed,
            policy: policy.into(),
            controller: None,
            params,
            episodes,
            obstacles: Vec::new(),
            actor_inputs: Vec::new(),
            terrain_overrides: Vec::new(),
            summary,
        })
    }

    /// Writes pretty JSON atomically.
    pub fn write(&self, path: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self).map_err(|e| EvalError::parse(path, e))?;
        write_atomic(path, text.as_bytes())
    }

    /// Reads an eval JSON.
    pub fn read(path: &Path) -> Result<Self> {
        serde_json::from_str(&read_text(path)?).map_err(|e| EvalError::parse(path, e))
    }
}
