//! The paper's published numbers, shipped as data (`data/paper_results.toml`, compiled in) with their source.

use serde::{Deserialize, Serialize};

use crate::error::{EvalError, Result};
use crate::metrics::Task;

/// The TOML text, embedded at build time.
const PAPER_TOML: &str = include_str!("../data/paper_results.toml");

/// One published number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperResult {
    /// The task it belongs to.
    pub task: Task,
    /// The eval JSON key it compares with.
    pub key: String,
    /// The value, in `unit`.
    pub value: f64,
    /// Unit as printed.
    pub unit: String,
    /// How the paper states it: `=` reported, `~` approximate reading, `<=` a bound.
    pub qualifier: String,
    /// Section and figure.
    pub location: String,
    /// Quote or caveat.
    #[serde(default)]
    pub note: Option<String>,
}

/// All published numbers and where they come from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperResults {
    /// Citation of the paper and section.
    pub source: String,
    /// The numbers.
    #[serde(rename = "result")]
    pub results: Vec<PaperResult>,
}

impl PaperResults {
    /// Parses the embedded table.
    pub fn load() -> Result<Self> {
        toml::from_str(PAPER_TOML).map_err(|e| EvalError::parse("data/paper_results.toml", e))
    }

    /// The published value for `task` and `key`, if the paper gives one.
    pub fn get(&self, task: Task, key: &str) -> Option<&PaperResult> {
        self.results.iter().find(|r| r.task == task && r.key == key)
    }

    /// The value as printed: qualifier, number, unit (e.g. `≈ 0.4 m/s`).
    pub fn display(r: &PaperResult) -> String {
        let q = match r.qualifier.as_str() {
            "~" => "≈ ",
            "<=" => "≤ ",
            _ => "",
        };
        format!("{q}{} {}", r.value, r.unit)
    }
}
