//! One progress line on stderr:
//! `[#####.....] 12.3k/100k steps  1.2k steps/s  ret 812.3  speed 0.38 m/s  ETA 1m12s`.
//!
//! On a terminal the line is redrawn in place (`\r`) at most every 0.5 s; otherwise (CI logs, a file) a
//! plain line is printed at most every 10 s. The rate is measured from the first [`Progress::update`], so a
//! resumed run that starts at step 50k does not report a huge rate. Write errors are ignored: progress is
//! cosmetic and must never stop a training run.

use crate::format::{format_count, format_duration};
use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// Least time between two redraws on a terminal.
const TTY_INTERVAL: Duration = Duration::from_millis(500);

/// Least time between two lines when stderr is not a terminal (keeps CI logs short).
const PLAIN_INTERVAL: Duration = Duration::from_secs(10);

/// Characters of the bar between the brackets.
const BAR_WIDTH: usize = 10;

/// A progress line for a run of `total` steps. See the module docs.
pub struct Progress {
    total: u64,
    out: Box<dyn Write + Send>,
    tty: bool,
    /// Steps and time of the first update: the origin of the rate.
    origin: Option<(u64, Instant)>,
    last_print: Option<Instant>,
    /// The last values passed to `update`, for `finish`.
    steps: u64,
    fields: Vec<(String, String)>,
    /// Width of the last line drawn on a terminal, to blank what a shorter line leaves.
    drawn_width: usize,
    finished: bool,
}

impl Progress {
    /// A progress line on stderr for a run of `total_steps` steps.
    pub fn new(total_steps: u64) -> Self {
        let tty = std::io::stderr().is_terminal();
        Self::with_output(total_steps, Box::new(std::io::stderr()), tty)
    }

    /// A progress line written to `out`, redrawn in place when `tty` (for tests and custom sinks).
    pub fn with_output(total_steps: u64, out: Box<dyn Write + Send>, tty: bool) -> Self {
        Self {
            total: total_steps,
            out,
            tty,
            origin: None,
            last_print: None,
            steps: 0,
            fields: Vec::new(),
            drawn_width: 0,
            finished: false,
        }
    }

    /// Reports `steps` done so far with extra `(label, value)` fields (`("ret", "812.3")`,
    /// `("speed", "0.38 m/s")`); prints only if the interval since the last print has passed.
    pub fn update(&mut self, steps: u64, fields: &[(&str, String)]) {
        self.update_at(Instant::now(), steps, fields);
    }

    /// Prints the last reported state once more (ended by a line break) and stops further output.
    /// Called by drop if not called before.
    pub fn finish(&mut self) {
        if self.finished {
            return;
        }
        self.finished = true;
        if self.origin.is_none() {
            return; // never updated: nothing to show
        }
        let line = self.render(Instant::now());
        self.print(&line);
        if self.tty {
            let _ = writeln!(self.out);
        }
        let _ = self.out.flush();
    }

    fn update_at(&mut self, now: Instant, steps: u64, fields: &[(&str, String)]) {
        if self.finished {
            return;
        }
        self.origin.get_or_insert((steps, now));
        self.steps = steps;
        self.fields.clear();
        self.fields.extend(fields.iter().map(|(k, v)| (k.to_string(), v.clone())));
        let interval = if self.tty { TTY_INTERVAL } else { PLAIN_INTERVAL };
        if self.last_print.is_some_and(|last| now.duration_since(last) < interval) {
            return;
        }
        self.last_print = Some(now);
        let line = self.render(now);
        self.print(&line);
        let _ = self.out.flush();
    }

    fn print(&mut self, line: &str) {
        if self.tty {
            let width = line.chars().count();
            let blank = self.drawn_width.saturating_sub(width);
            let _ = write!(self.out, "\r{line}{:blank$}", "");
            self.drawn_width = width;
        } else {
            let _ = writeln!(self.out, "{line}");
        }
    }

    /// Steps per second since the first update; `None` before any time has passed.
    fn rate(&self, now: Instant) -> Option<f64> {
        let (steps0, t0) = self.origin?;
        let elapsed = now.duration_since(t0).as_secs_f64();
        (elapsed > 0.0 && self.steps > steps0).then(|| (self.steps - steps0) as f64 / elapsed)
    }

    fn render(&self, now: Instant) -> String {
        let rate = self.rate(now);
        let remaining = self.total.saturating_sub(self.steps);
        let eta = match rate {
            _ if remaining == 0 => Some(Duration::ZERO),
            Some(r) => Duration::try_from_secs_f64(remaining as f64 / r).ok(),
            None => None,
        };
        render_line(self.steps, self.total, rate, eta, &self.fields)
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

impl std::fmt::Debug for Progress {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Progress").field("total", &self.total).field("steps", &self.steps).finish()
    }
}

/// `[#####.....] 12.3k/100k steps  1.2k steps/s  <fields>  ETA 1m12s`; `?` for an unknown rate or ETA.
fn render_line(
    steps: u64,
    total: u64,
    rate: Option<f64>,
    eta: Option<Duration>,
    fields: &[(String, String)],
) -> String {
    let fraction = if total == 0 { 1.0 } else { (steps as f64 / total as f64).min(1.0) };
    let filled = ((fraction * BAR_WIDTH as f64) as usize).min(BAR_WIDTH);
    let mut line = format!(
        "[{}{}] {}/{} steps  {} steps/s",
        "#".repeat(filled),
        ".".repeat(BAR_WIDTH - filled),
        format_count(steps),
        format_count(total),
        rate.map_or("?".to_string(), |r| format_count(r.round() as u64)),
    );
    for (label, value) in fields {
        line.push_str(&format!("  {label} {value}"));
    }
    line.push_str(&format!("  ETA {}", eta.map_or("?".to_string(), format_duration)));
    line
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    /// A sink whose contents the test can read after handing it to `Progress`.
    #[derive(Clone, Default)]
    struct Shared(Arc<Mutex<Vec<u8>>>);

    impl Write for Shared {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0.lock().map_err(|_| std::io::Error::other("poisoned"))?.extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    impl Shared {
        fn text(&self) -> String {
            String::from_utf8(self.0.lock().expect("not poisoned").clone()).expect("UTF-8")
        }
    }

    #[test]
    fn line_layout() {
        let fields =
            [("ret".to_string(), "812.3".to_string()), ("speed".to_string(), "0.38 m/s".to_string())];
        let line = render_line(12_345, 100_000, Some(1234.0), Some(Duration::from_secs(72)), &fields);
        assert_eq!(line, "[#.........] 12.3k/100k steps  1.2k steps/s  ret 812.3  speed 0.38 m/s  ETA 1m12s");
        let line = render_line(0, 10, None, None, &[]);
        assert_eq!(line, "[..........] 0/10 steps  ? steps/s  ETA ?");
        let line = render_line(20, 10, Some(5.0), Some(Duration::ZERO), &[]);
        assert_eq!(line, "[##########] 20/10 steps  5 steps/s  ETA 0s");
    }

    #[test]
    fn plain_output_is_throttled_to_ten_seconds() {
        let sink = Shared::default();
        let mut progress = Progress::with_output(1000, Box::new(sink.clone()), false);
        let t0 = Instant::now();
        progress.update_at(t0, 0, &[]);
        progress.update_at(t0 + Duration::from_secs(5), 100, &[]);
        progress.update_at(t0 + Duration::from_secs(10), 200, &[("ret", "1.5".to_string())]);
        let text = sink.text();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 2, "{text}");
        assert!(!text.contains('\r'));
        // 200 steps in 10 s = 20 steps/s; 800 left = 40 s.
        assert_eq!(lines[1], "[##........] 200/1k steps  20 steps/s  ret 1.5  ETA 40s");
        progress.finish();
        assert_eq!(sink.text().lines().count(), 3);
        progress.update_at(t0 + Duration::from_secs(60), 300, &[]);
        assert_eq!(sink.text().lines().count(), 3, "nothing after finish");
    }

    #[test]
    fn terminal_output_redraws_in_place() {
        let sink = Shared::default();
        let mut progress = Progress::with_output(100, Box::new(sink.clone()), true);
        let t0 = Instant::now();
        progress.update_at(t0, 0, &[("ret", "123456.7".to_string())]);
        progress.update_at(t0 + Duration::from_millis(200), 10, &[]);
        progress.update_at(t0 + Duration::from_millis(600), 50, &[]);
        let text = sink.text();
        assert_eq!(text.matches('\r').count(), 2, "{text:?}");
        assert!(!text.contains('\n'));
        // The shorter second line is padded to blank the end of the first.
        let drawn: Vec<&str> = text.split('\r').skip(1).collect();
        assert_eq!(drawn[0].chars().count(), drawn[1].chars().count());
        drop(progress);
        assert!(sink.text().ends_with('\n'), "drop finishes the line");
    }
}
