//! File-level tests: CSV resume, TensorBoard round trip and framing, truncation, errors naming paths.

use hexapod_log::crc32c::masked_crc32c;
use hexapod_log::{
    find_event_files, log_json_line, read_csv_scalars, read_events, read_json_lines, LogError, ScalarLogger,
    CSV_FILE_NAME, CSV_HEADER,
};
use std::io::Write;
use std::path::{Path, PathBuf};

/// A fresh folder under the system temp dir, removed on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("hexapod-log-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir");
        Self(dir)
    }
    fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn rows(items: &[(u64, &str, f64)]) -> Vec<(u64, String, f64)> {
    items.iter().map(|&(s, t, v)| (s, t.to_string(), v)).collect()
}

#[test]
fn csv_and_events_hold_the_same_scalars() {
    let tmp = TempDir::new("round-trip");
    let logged = rows(&[
        (0, "charts/episode_return", 812.25),
        (0, "losses/critic", 0.5),
        (1000, "reward/speed", -1.75),
        (2000, "charts/episode_return", 901.0),
        (u64::from(u32::MAX) + 7, "a,\"quoted\" tag", 3.0),
    ]);
    let (csv_path, events_path) = {
        let mut logger = ScalarLogger::create(tmp.path(), false).expect("create");
        for (step, tag, value) in &logged {
            logger.log(*step, tag, *value).expect("log");
        }
        (logger.csv_path().to_path_buf(), logger.events_path().to_path_buf())
    }; // dropped: flushed
    assert_eq!(read_csv_scalars(&csv_path).expect("csv"), logged);
    assert_eq!(read_events(&events_path).expect("events"), logged);
    let name = events_path.file_name().and_then(|n| n.to_str()).expect("name");
    assert!(name.starts_with("events.out.tfevents."), "{name}");
    let first_line = std::fs::read_to_string(&csv_path).expect("read");
    assert_eq!(first_line.lines().next(), Some(CSV_HEADER));
}

#[test]
fn event_values_are_stored_as_f32() {
    let tmp = TempDir::new("f32");
    let path = {
        let mut logger = ScalarLogger::create(tmp.path(), false).expect("create");
        logger.log(5, "x", 0.1).expect("log");
        logger.events_path().to_path_buf()
    };
    assert_eq!(read_events(&path).expect("events"), rows(&[(5, "x", f64::from(0.1f32))]));
}

#[test]
fn event_file_framing_and_first_record() {
    let tmp = TempDir::new("framing");
    let path = {
        let mut logger = ScalarLogger::create(tmp.path(), false).expect("create");
        logger.log(3, "t", 1.0).expect("log");
        logger.events_path().to_path_buf()
    };
    let bytes = std::fs::read(&path).expect("read");
    // Walk the records by hand: length, masked CRC of the length, data, masked CRC of the data.
    let mut pos = 0;
    let mut records = Vec::new();
    while pos < bytes.len() {
        let len_bytes = &bytes[pos..pos + 8];
        let len = u64::from_le_bytes(len_bytes.try_into().expect("8 bytes")) as usize;
        assert_eq!(&bytes[pos + 8..pos + 12], masked_crc32c(len_bytes).to_le_bytes());
        let data = &bytes[pos + 12..pos + 12 + len];
        assert_eq!(&bytes[pos + 12 + len..pos + 16 + len], masked_crc32c(data).to_le_bytes());
        records.push(data.to_vec());
        pos += 16 + len;
    }
    assert_eq!(pos, bytes.len());
    assert_eq!(records.len(), 2);
    // file_version is field 3 (string): key 0x1a, length 13.
    let version = b"\x1a\x0dbrain.Event:2";
    assert!(records[0].windows(version.len()).any(|w| w == version), "{:?}", records[0]);
}

#[test]
fn corrupt_event_record_is_an_error_naming_file_and_offset() {
    let tmp = TempDir::new("corrupt");
    let path = {
        let mut logger = ScalarLogger::create(tmp.path(), false).expect("create");
        logger.log(1, "t", 1.0).expect("log");
        logger.events_path().to_path_buf()
    };
    let mut bytes = std::fs::read(&path).expect("read");
    let last = bytes.len() - 6; // inside the last record's data
    bytes[last] ^= 0xFF;
    std::fs::write(&path, &bytes).expect("write");
    match read_events(&path) {
        Err(err @ LogError::Record { offset, .. }) => {
            assert!(offset > 0);
            let message = err.to_string();
            assert!(
                message.contains(&path.display().to_string()) && message.contains("checksum"),
                "{message}"
            );
        }
        other => panic!("expected a record error, got {other:?}"),
    }
}

#[test]
fn truncated_last_event_record_is_tolerated() {
    let tmp = TempDir::new("truncated-events");
    let mut logger = ScalarLogger::create(tmp.path(), false).expect("create");
    logger.log(1, "a", 1.0).expect("log");
    logger.flush().expect("flush");
    let path = logger.events_path().to_path_buf();
    let before_last = std::fs::metadata(&path).expect("stat").len() as usize;
    logger.log(2, "a", 2.0).expect("log");
    drop(logger);
    let full = std::fs::read(&path).expect("read");
    assert_eq!(read_events(&path).expect("events").len(), 2);
    // Every cut inside the last record (header, data or CRC) drops that record only.
    for keep in before_last..full.len() {
        std::fs::write(&path, &full[..keep]).expect("write");
        assert_eq!(read_events(&path).expect("tolerated"), rows(&[(1, "a", 1.0)]), "kept {keep} bytes");
    }
}

#[test]
fn resume_appends_and_keeps_old_rows() {
    let tmp = TempDir::new("resume");
    {
        let mut logger = ScalarLogger::create(tmp.path(), false).expect("create");
        logger.log(1, "charts/episode_return", 10.0).expect("log");
        logger.log(2, "charts/episode_return", 20.0).expect("log");
    }
    let first_events = find_event_files(tmp.path()).expect("list");
    assert_eq!(first_events.len(), 1);
    {
        let mut logger = ScalarLogger::create(tmp.path(), true).expect("resume");
        logger.log(3, "charts/episode_return", 30.0).expect("log");
        assert_ne!(logger.events_path(), first_events[0], "a new event file per create");
    }
    let csv = tmp.path().join(CSV_FILE_NAME);
    let expected = rows(&[(1, "charts/episode_return", 10.0), (2, "charts/episode_return", 20.0)]);
    let mut all = expected.clone();
    all.push((3, "charts/episode_return".to_string(), 30.0));
    assert_eq!(read_csv_scalars(&csv).expect("csv"), all);
    let text = std::fs::read_to_string(&csv).expect("read");
    assert_eq!(text.matches(CSV_HEADER).count(), 1, "header written once:\n{text}");
    let files = find_event_files(tmp.path()).expect("list");
    assert_eq!(files.len(), 2);
    assert_eq!(read_events(&files[0]).expect("old"), expected, "old event file untouched");
}

#[test]
fn fresh_run_refuses_a_folder_with_scalars_and_touches_nothing() {
    let tmp = TempDir::new("refuse");
    {
        let mut logger = ScalarLogger::create(tmp.path(), false).expect("create");
        logger.log(1, "t", 1.0).expect("log");
    }
    let csv = tmp.path().join(CSV_FILE_NAME);
    let before = std::fs::read(&csv).expect("read");
    let err = ScalarLogger::create(tmp.path(), false).expect_err("refused");
    assert!(matches!(err, LogError::AlreadyExists { .. }), "{err}");
    assert_eq!(std::fs::read(&csv).expect("read"), before);
    assert_eq!(find_event_files(tmp.path()).expect("list").len(), 1, "no new event file");
    // The CSV alone also counts.
    for file in find_event_files(tmp.path()).expect("list") {
        std::fs::remove_file(file).expect("remove");
    }
    let err = ScalarLogger::create(tmp.path(), false).expect_err("refused");
    assert!(err.to_string().contains(CSV_FILE_NAME), "{err}");
}

#[test]
fn truncated_csv_line_is_tolerated_by_reader_and_resume() {
    let tmp = TempDir::new("truncated-csv");
    let csv = tmp.path().join(CSV_FILE_NAME);
    std::fs::write(&csv, format!("{CSV_HEADER}\n5,1700000000.000,charts/x,1.5\n6,1700000001.0"))
        .expect("write");
    assert_eq!(read_csv_scalars(&csv).expect("tolerated"), rows(&[(5, "charts/x", 1.5)]));
    // Resume cuts the partial row so the next row starts on its own line.
    {
        let mut logger = ScalarLogger::create(tmp.path(), true).expect("resume");
        logger.log(6, "charts/x", 2.5).expect("log");
    }
    assert_eq!(read_csv_scalars(&csv).expect("csv"), rows(&[(5, "charts/x", 1.5), (6, "charts/x", 2.5)]));
    // A partial header alone reads as empty.
    std::fs::write(&csv, "step,wall").expect("write");
    assert_eq!(read_csv_scalars(&csv).expect("empty"), vec![]);
}

#[test]
fn malformed_csv_line_names_file_and_line() {
    let tmp = TempDir::new("malformed");
    let csv = tmp.path().join(CSV_FILE_NAME);
    std::fs::write(&csv, format!("{CSV_HEADER}\n1,0.0,t,1\n2,0.0,t,oops\n3,0.0,t,3\n")).expect("write");
    let err = read_csv_scalars(&csv).expect_err("malformed");
    assert!(matches!(err, LogError::Parse { line: 3, .. }), "{err}");
    assert!(err.to_string().contains(&csv.display().to_string()), "{err}");
    // Resuming onto a file the logger did not write is refused.
    std::fs::write(&csv, "time,loss\n1,2\n").expect("write");
    let err = ScalarLogger::create(tmp.path(), true).expect_err("not the logger's header");
    assert!(matches!(err, LogError::Parse { line: 1, .. }), "{err}");
}

#[test]
fn uncreatable_file_gives_an_error_naming_the_path() {
    let tmp = TempDir::new("uncreatable");
    // A regular file where the run folder should be: the folder cannot be created.
    let blocker = tmp.path().join("not_a_dir");
    std::fs::write(&blocker, b"x").expect("write");
    let run = blocker.join("run");
    let err = ScalarLogger::create(&run, false).expect_err("cannot create");
    assert!(matches!(err, LogError::Io { .. }), "{err}");
    assert!(err.to_string().contains(&run.display().to_string()), "{err}");

    let json = blocker.join("events.jsonl");
    let err = log_json_line(&json, &serde_json::json!({"event": "x"})).expect_err("cannot create");
    assert!(err.to_string().contains(&json.display().to_string()), "{err}");
}

#[test]
fn json_lines_append_and_tolerate_a_partial_last_line() {
    let tmp = TempDir::new("jsonl");
    let path = tmp.path().join("events.jsonl");
    let a = serde_json::json!({"event": "checkpoint", "step": 1000, "file": "ckpt\nname"});
    let b = serde_json::json!({"event": "eval", "step": 2000, "mean_speed_mps": 0.38});
    log_json_line(&path, &a).expect("append");
    log_json_line(&path, &b).expect("append");
    assert_eq!(read_json_lines(&path).expect("read"), vec![a.clone(), b.clone()]);
    let mut file = std::fs::OpenOptions::new().append(true).open(&path).expect("open");
    file.write_all(b"{\"event\":\"best_pol").expect("write");
    drop(file);
    assert_eq!(read_json_lines(&path).expect("tolerated"), vec![a, b]);
}
