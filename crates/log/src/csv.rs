//! Scalars as a long-format CSV: `step,wall_time_s,tag,value`, one row per logged value.
//!
//! The file is only ever appended to. A resumed run keeps every complete row; only a partial last line
//! (left by a writer killed mid-row) is cut before appending, so that the next row starts on a line of
//! its own. Tags holding a comma, quote or line break are quoted as in RFC 4180.

use crate::error::{LogError, Result};
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// Name of the scalar CSV inside a run folder.
pub const CSV_FILE_NAME: &str = "scalars.csv";

/// The CSV's first line.
pub const CSV_HEADER: &str = "step,wall_time_s,tag,value";

/// Appends scalar rows to a CSV file. Buffered: [`CsvWriter::flush`] pushes rows to the OS (also on drop).
#[derive(Debug)]
pub struct CsvWriter {
    path: PathBuf,
    out: BufWriter<File>,
}

impl CsvWriter {
    /// Opens `path` for appending.
    ///
    /// With `resume == false` the file must be absent or empty ([`LogError::AlreadyExists`] otherwise:
    /// nothing is overwritten). With `resume == true` an existing file must start with [`CSV_HEADER`]; its
    /// rows are kept and new ones appended after them. The header is written when the file is empty.
    pub fn create(path: &Path, resume: bool) -> Result<Self> {
        let existing_len = match std::fs::metadata(path) {
            Ok(meta) => meta.len(),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => 0,
            Err(e) => return Err(LogError::io("inspect", path, e)),
        };
        if !resume && existing_len > 0 {
            return Err(LogError::AlreadyExists { path: path.to_path_buf() });
        }
        let mut file = OpenOptions::new()
            .read(true)
            .append(true)
            .create(true)
            .open(path)
            .map_err(|e| LogError::io("create", path, e))?;
        let keep = complete_lines_len(&mut file, existing_len).map_err(|e| LogError::io("read", path, e))?;
        if keep < existing_len {
            file.set_len(keep).map_err(|e| LogError::io("cut the partial last line of", path, e))?;
        }
        if keep > 0 {
            check_header(&mut file, path)?;
        }
        let mut writer = Self { path: path.to_path_buf(), out: BufWriter::new(file) };
        if keep == 0 {
            writeln!(writer.out, "{CSV_HEADER}").map_err(|e| LogError::io("write", path, e))?;
            writer.flush()?;
        }
        Ok(writer)
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Appends one row. `wall_time_s` is written with millisecond precision, `value` with the shortest
    /// decimal that reads back as the same `f64` (`NaN`, `inf`, `-inf` for non-finite values).
    pub fn write_row(&mut self, step: u64, wall_time_s: f64, tag: &str, value: f64) -> Result<()> {
        writeln!(self.out, "{step},{wall_time_s:.3},{},{value}", quote(tag))
            .map_err(|e| LogError::io("write", &self.path, e))
    }

    /// Pushes buffered rows to the OS.
    pub fn flush(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| LogError::io("write", &self.path, e))
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        // Nothing to report to in a destructor; an explicit `flush` reports errors.
        let _ = self.out.flush();
    }
}

/// Every row `(step, tag, value)` of a scalar CSV, in file order.
///
/// A partial last line (no line break at its end: the writer was killed or is mid-write) is skipped;
/// any other malformed line is a [`LogError::Parse`] naming its line number.
pub fn read_csv_scalars(path: &Path) -> Result<Vec<(u64, String, f64)>> {
    let bytes = std::fs::read(path).map_err(|e| LogError::io("read", path, e))?;
    let complete = match bytes.iter().rposition(|&b| b == b'\n') {
        Some(last_newline) => &bytes[..last_newline],
        None => return Ok(Vec::new()), // empty, or only a partial header
    };
    let mut rows = Vec::new();
    for (index, raw) in complete.split(|&b| b == b'\n').enumerate() {
        let number = index + 1;
        let line = std::str::from_utf8(raw).map_err(|_| LogError::parse(path, number, "not UTF-8"))?;
        let line = line.strip_suffix('\r').unwrap_or(line);
        if index == 0 {
            if line != CSV_HEADER {
                return Err(LogError::parse(
                    path,
                    1,
                    format!("expected header `{CSV_HEADER}`, found `{line}`"),
                ));
            }
            continue;
        }
        rows.push(parse_row(line).map_err(|reason| LogError::parse(path, number, reason))?);
    }
    Ok(rows)
}

fn parse_row(line: &str) -> std::result::Result<(u64, String, f64), String> {
    let fields = split_fields(line)?;
    let [step, wall_time, tag, value] = <[String; 4]>::try_from(fields)
        .map_err(|f| format!("expected 4 fields ({CSV_HEADER}), found {}", f.len()))?;
    let step = step.parse::<u64>().map_err(|_| format!("step `{step}` is not a non-negative integer"))?;
    wall_time.parse::<f64>().map_err(|_| format!("wall_time_s `{wall_time}` is not a number"))?;
    let value = value.parse::<f64>().map_err(|_| format!("value `{value}` is not a number"))?;
    Ok((step, tag, value))
}

/// Splits one CSV line into fields, undoing RFC 4180 quoting.
fn split_fields(line: &str) -> std::result::Result<Vec<String>, String> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut chars = line.chars().peekable();
    let mut in_quotes = false;
    while let Some(c) = chars.next() {
        match (c, in_quotes) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', true) => in_quotes = false,
            ('"', false) if field.is_empty() => in_quotes = true,
            (',', false) => fields.push(std::mem::take(&mut field)),
            (c, _) => field.push(c),
        }
    }
    if in_quotes {
        return Err("unterminated quoted field".to_string());
    }
    fields.push(field);
    Ok(fields)
}

/// `tag` as a CSV field: unchanged unless it holds a comma, quote or line break.
fn quote(tag: &str) -> std::borrow::Cow<'_, str> {
    if tag.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", tag.replace('"', "\"\"")).into()
    } else {
        tag.into()
    }
}

/// Length of the prefix of the file (of `len` bytes) that ends with its last line break; 0 if none.
fn complete_lines_len(file: &mut File, len: u64) -> std::io::Result<u64> {
    const CHUNK: u64 = 4096;
    let mut end = len;
    let mut buf = vec![0u8; CHUNK as usize];
    while end > 0 {
        let start = end.saturating_sub(CHUNK);
        let chunk = &mut buf[..(end - start) as usize];
        file.seek(SeekFrom::Start(start))?;
        file.read_exact(chunk)?;
        if let Some(i) = chunk.iter().rposition(|&b| b == b'\n') {
            return Ok(start + i as u64 + 1);
        }
        end = start;
    }
    Ok(0)
}

/// Checks that the file's first line is [`CSV_HEADER`].
fn check_header(file: &mut File, path: &Path) -> Result<()> {
    let mut first = vec![0u8; CSV_HEADER.len() + 1];
    file.seek(SeekFrom::Start(0)).map_err(|e| LogError::io("read", path, e))?;
    let got = file.read(&mut first).map_err(|e| LogError::io("read", path, e))?;
    let first = &first[..got];
    if first.strip_suffix(b"\n").or_else(|| first.strip_suffix(b"\r")) != Some(CSV_HEADER.as_bytes()) {
        let shown = String::from_utf8_lossy(first);
        return Err(LogError::parse(
            path,
            1,
            format!("expected header `{CSV_HEADER}`, found `{}`", shown.trim()),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting_round_trips() {
        for tag in ["charts/episode_return", "a,b", "say \"hi\"", "", "x\"", "\"lead"] {
            let line = format!("1,0.000,{},2.5", quote(tag));
            assert_eq!(parse_row(&line), Ok((1, tag.to_string(), 2.5)), "{line}");
        }
    }

    #[test]
    fn non_finite_values_round_trip() {
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0, 1e-300, 0.1 + 0.2] {
            let line = format!("7,1.000,t,{v}");
            let (_, _, back) = parse_row(&line).expect("parses");
            assert!(back.to_bits() == v.to_bits() || (v.is_nan() && back.is_nan()), "{v} -> {back}");
        }
    }

    #[test]
    fn malformed_rows_say_why() {
        assert!(parse_row("1,2,3").expect_err("rejected").contains("4 fields"));
        assert!(parse_row("-1,0,t,1").expect_err("rejected").contains("step"));
        assert!(parse_row("1,0,t,abc").expect_err("rejected").contains("value"));
        assert!(parse_row("1,0,\"t,1").expect_err("rejected").contains("unterminated"));
    }
}
