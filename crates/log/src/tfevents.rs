//! TensorBoard event files: writing scalar summaries and reading them back.
//!
//! A file is a sequence of TFRecords, each
//! `u64 length (LE) | u32 masked CRC-32C of the length bytes (LE) | data | u32 masked CRC-32C of data (LE)`,
//! whose data is one serialized `tensorflow.Event`. The first event carries only
//! `file_version = "brain.Event:2"`; each scalar is then
//!
//! ```text
//! Event   { wall_time: double = 1, step: int64 = 2, summary: Summary = 5 }
//! Summary { value: repeated Value = 1 }
//! Value   { tag: string = 1, simple_value: float = 2 }
//! ```
//!
//! The same layout that TensorFlow's and PyTorch's `SummaryWriter` produce, so `tensorboard --logdir` reads it.

use crate::crc32c::masked_crc32c;
use crate::error::{LogError, Result};
use crate::proto::{put_bytes, put_double, put_float, put_int64, FieldReader, FieldValue};
use std::fs::{File, OpenOptions};
use std::io::{BufReader, BufWriter, ErrorKind, Read, Write};
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

/// Every event file's name starts with this; TensorBoard looks for `tfevents` in the name.
pub const EVENT_FILE_PREFIX: &str = "events.out.tfevents.";

/// The `file_version` of the first event of a file.
pub const FILE_VERSION: &str = "brain.Event:2";

/// Bytes of a record's length header plus its CRC.
const HEADER_LEN: usize = 12;

/// Appends scalar summaries to a new event file.
///
/// Buffered: call [`EventWriter::flush`] to push records to the OS (also done on drop).
#[derive(Debug)]
pub struct EventWriter {
    path: PathBuf,
    out: BufWriter<File>,
}

impl EventWriter {
    /// Creates `dir/events.out.tfevents.<unix_ts>.<hostname>` (a new file each time, as TensorBoard
    /// does; a `.1`, `.2`, ... suffix if that name is taken) and writes the `file_version` event.
    pub fn create(dir: &Path) -> Result<Self> {
        let now = unix_time_s();
        let base = format!("{EVENT_FILE_PREFIX}{}.{}", now as u64, hostname());
        let mut attempt = 0u32;
        let (path, file) = loop {
            let name = if attempt == 0 { base.clone() } else { format!("{base}.{attempt}") };
            let path = dir.join(name);
            match OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(file) => break (path, file),
                Err(e) if e.kind() == ErrorKind::AlreadyExists && attempt < 1000 => attempt += 1,
                Err(e) => return Err(LogError::io("create", path, e)),
            }
        };
        let mut writer = Self { path, out: BufWriter::new(file) };
        let mut event = Vec::with_capacity(32);
        put_double(&mut event, 1, now);
        put_bytes(&mut event, 3, FILE_VERSION.as_bytes());
        writer.write_record(&event)?;
        writer.flush()?;
        Ok(writer)
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Appends one scalar event. `value` is stored as a 32-bit float (`simple_value`), as TensorBoard does;
    /// steps beyond `i64::MAX` are clamped.
    pub fn write_scalar(&mut self, step: u64, wall_time: f64, tag: &str, value: f64) -> Result<()> {
        let mut summary_value = Vec::with_capacity(tag.len() + 8);
        put_bytes(&mut summary_value, 1, tag.as_bytes());
        put_float(&mut summary_value, 2, value as f32);
        let mut summary = Vec::with_capacity(summary_value.len() + 2);
        put_bytes(&mut summary, 1, &summary_value);
        let mut event = Vec::with_capacity(summary.len() + 24);
        put_double(&mut event, 1, wall_time);
        put_int64(&mut event, 2, i64::try_from(step).unwrap_or(i64::MAX));
        put_bytes(&mut event, 5, &summary);
        self.write_record(&event)
    }

    /// Pushes buffered records to the OS.
    pub fn flush(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| LogError::io("write", &self.path, e))
    }

    fn write_record(&mut self, data: &[u8]) -> Result<()> {
        let len = (data.len() as u64).to_le_bytes();
        let mut record = Vec::with_capacity(data.len() + HEADER_LEN + 4);
        record.extend_from_slice(&len);
        record.extend_from_slice(&masked_crc32c(&len).to_le_bytes());
        record.extend_from_slice(data);
        record.extend_from_slice(&masked_crc32c(data).to_le_bytes());
        self.out.write_all(&record).map_err(|e| LogError::io("write", &self.path, e))
    }
}

impl Drop for EventWriter {
    fn drop(&mut self) {
        // Nothing to report to in a destructor; an explicit `flush` reports errors.
        let _ = self.out.flush();
    }
}

/// Every scalar `(step, tag, value)` of an event file, in file order.
///
/// Checks both CRCs of every record. A truncated last record (a writer killed mid-write) ends the read
/// without error, as TensorBoard does; a checksum mismatch or an undecodable event is a
/// [`LogError::Record`] with its byte offset. Events that hold no `simple_value` are skipped.
pub fn read_events(path: &Path) -> Result<Vec<(u64, String, f64)>> {
    let file = File::open(path).map_err(|e| LogError::io("open", path, e))?;
    let file_len = file.metadata().map_err(|e| LogError::io("inspect", path, e))?.len();
    let mut input = BufReader::new(file);
    let mut scalars = Vec::new();
    let mut offset = 0u64;
    let corrupt = |offset: u64, reason: String| LogError::Record { path: path.to_path_buf(), offset, reason };
    loop {
        let mut header = [0u8; HEADER_LEN];
        let got = read_full(&mut input, &mut header).map_err(|e| LogError::io("read", path, e))?;
        if got < HEADER_LEN {
            break; // clean end (0) or a truncated header
        }
        let (len_bytes, len_crc) = header.split_at(8);
        if masked_crc32c(len_bytes).to_le_bytes() != len_crc {
            return Err(corrupt(offset, "length checksum mismatch".to_string()));
        }
        let len = u64::from_le_bytes(header_part(len_bytes));
        if len.saturating_add(offset + HEADER_LEN as u64 + 4) > file_len {
            break; // truncated last record (checked before allocating `len` bytes)
        }
        let len =
            usize::try_from(len).map_err(|_| corrupt(offset, format!("record length {len} too large")))?;
        let mut data = vec![0u8; len.saturating_add(4)];
        let got = read_full(&mut input, &mut data).map_err(|e| LogError::io("read", path, e))?;
        if got < data.len() {
            break; // truncated last record
        }
        let (payload, data_crc) = data.split_at(len);
        if masked_crc32c(payload).to_le_bytes() != data_crc {
            return Err(corrupt(offset, "data checksum mismatch".to_string()));
        }
        decode_event(payload, &mut scalars).map_err(|reason| corrupt(offset, reason))?;
        offset += (HEADER_LEN + data.len()) as u64;
    }
    Ok(scalars)
}

/// The event files in `dir`, sorted by name (so by creation time), as TensorBoard reads them.
pub fn find_event_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let entries = std::fs::read_dir(dir).map_err(|e| LogError::io("list", dir, e))?;
    let mut files = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| LogError::io("list", dir, e))?;
        if entry.file_name().to_string_lossy().starts_with(EVENT_FILE_PREFIX) {
            files.push(entry.path());
        }
    }
    files.sort();
    Ok(files)
}

/// Appends the scalars of one encoded `Event` to `out`.
fn decode_event(data: &[u8], out: &mut Vec<(u64, String, f64)>) -> std::result::Result<(), String> {
    let mut step = 0i64;
    let mut summaries = Vec::new();
    let mut fields = FieldReader::new(data);
    while let Some((field, value)) = fields.next_field()? {
        match (field, value) {
            (2, FieldValue::Varint(v)) => step = v as i64,
            (5, FieldValue::Bytes(summary)) => summaries.push(summary),
            _ => {}
        }
    }
    let step = u64::try_from(step).map_err(|_| format!("negative step {step}"))?;
    for summary in summaries {
        let mut values = FieldReader::new(summary);
        while let Some((field, value)) = values.next_field()? {
            if let (1, FieldValue::Bytes(value)) = (field, value) {
                if let Some((tag, v)) = decode_value(value)? {
                    out.push((step, tag, v));
                }
            }
        }
    }
    Ok(())
}

/// `(tag, simple_value)` of one `Summary.Value`, `None` if it holds no `simple_value`.
fn decode_value(data: &[u8]) -> std::result::Result<Option<(String, f64)>, String> {
    let mut tag = None;
    let mut simple_value = None;
    let mut fields = FieldReader::new(data);
    while let Some((field, value)) = fields.next_field()? {
        match (field, value) {
            (1, FieldValue::Bytes(bytes)) => {
                tag = Some(String::from_utf8(bytes.to_vec()).map_err(|_| "tag is not UTF-8".to_string())?)
            }
            (2, FieldValue::Fixed32(bits)) => simple_value = Some(f64::from(f32::from_bits(bits))),
            _ => {}
        }
    }
    Ok(simple_value.map(|v| (tag.unwrap_or_default(), v)))
}

fn header_part(bytes: &[u8]) -> [u8; 8] {
    let mut out = [0u8; 8];
    out.copy_from_slice(&bytes[..8]);
    out
}

/// Reads until `buf` is full or the input ends; the number of bytes read.
fn read_full(input: &mut impl Read, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut filled = 0;
    while filled < buf.len() {
        match input.read(&mut buf[filled..]) {
            Ok(0) => break,
            Ok(n) => filled += n,
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(filled)
}

/// Seconds since the Unix epoch (0 if the clock is before it).
pub(crate) fn unix_time_s() -> f64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map_or(0.0, |d| d.as_secs_f64())
}

/// This machine's host name, reduced to characters safe in a file name.
fn hostname() -> String {
    let raw = ["/proc/sys/kernel/hostname", "/etc/hostname"]
        .iter()
        .find_map(|p| std::fs::read_to_string(p).ok())
        .or_else(|| std::env::var("HOSTNAME").ok())
        .or_else(|| std::env::var("COMPUTERNAME").ok())
        .unwrap_or_default();
    let name: String = raw
        .trim()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() || "-_.".contains(c) { c } else { '_' })
        .collect();
    if name.is_empty() {
        "localhost".to_string()
    } else {
        name
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hostname_is_file_name_safe() {
        let name = hostname();
        assert!(!name.is_empty());
        assert!(name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c)), "{name}");
    }

    #[test]
    fn scalar_event_bytes_match_protobuf() {
        // From tensorboard 2.22 (pip), its compiled protos:
        //   from tensorboard.compat.proto.event_pb2 import Event
        //   from tensorboard.compat.proto.summary_pb2 import Summary
        //   Event(wall_time=1.0, step=3,
        //         summary=Summary(value=[Summary.Value(tag="a", simple_value=2.0)])).SerializeToString()
        let mut value = Vec::new();
        put_bytes(&mut value, 1, b"a");
        put_float(&mut value, 2, 2.0);
        let mut summary = Vec::new();
        put_bytes(&mut summary, 1, &value);
        let mut event = Vec::new();
        put_double(&mut event, 1, 1.0);
        put_int64(&mut event, 2, 3);
        put_bytes(&mut event, 5, &summary);
        let expected = b"\t\x00\x00\x00\x00\x00\x00\xf0?\x10\x03*\n\n\x08\n\x01a\x15\x00\x00\x00@";
        assert_eq!(event, expected);
        let mut out = Vec::new();
        decode_event(&event, &mut out).expect("decodes");
        assert_eq!(out, vec![(3, "a".to_string(), 2.0)]);
    }
}
