//! Structured run events as JSON lines: one compact JSON object per line (`{"event":"checkpoint",...}`).
//!
//! Each call opens the file for appending, writes the whole line with one `write` and closes it, so the
//! line is on disk (in the OS) when the call returns and a killed run leaves at most one partial line,
//! which [`read_json_lines`] skips.

use crate::error::{LogError, Result};
use std::io::Write;
use std::path::Path;

/// Appends `value` as one line to `path` (created if absent).
///
/// ```no_run
/// # fn main() -> Result<(), hexapod_log::LogError> {
/// let event = serde_json::json!({"event": "checkpoint", "step": 50_000, "file": "ckpt_50000.safetensors"});
/// hexapod_log::log_json_line(std::path::Path::new("runs/sac_walk/events.jsonl"), &event)?;
/// # Ok(())
/// # }
/// ```
pub fn log_json_line(path: &Path, value: &serde_json::Value) -> Result<()> {
    // A `Value` always serializes (its map keys are strings); compact output holds no raw line break.
    let mut line = value.to_string();
    line.push('\n');
    let mut file = std::fs::OpenOptions::new()
        .append(true)
        .create(true)
        .open(path)
        .map_err(|e| LogError::io("open for appending", path, e))?;
    file.write_all(line.as_bytes()).map_err(|e| LogError::io("append to", path, e))?;
    file.flush().map_err(|e| LogError::io("append to", path, e))
}

/// Every line of a JSON-lines file, parsed. A partial last line (no line break at its end) is skipped;
/// blank lines are ignored; any other malformed line is a [`LogError::Parse`] naming its number.
pub fn read_json_lines(path: &Path) -> Result<Vec<serde_json::Value>> {
    let bytes = std::fs::read(path).map_err(|e| LogError::io("read", path, e))?;
    let complete = match bytes.iter().rposition(|&b| b == b'\n') {
        Some(last_newline) => &bytes[..last_newline],
        None => return Ok(Vec::new()),
    };
    let mut values = Vec::new();
    for (index, line) in complete.split(|&b| b == b'\n').enumerate() {
        if line.iter().all(u8::is_ascii_whitespace) {
            continue;
        }
        let value = serde_json::from_slice(line).map_err(|e| LogError::parse(path, index + 1, e))?;
        values.push(value);
    }
    Ok(values)
}
