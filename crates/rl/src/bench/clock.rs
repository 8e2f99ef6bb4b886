//! The clocks of the benchmarks: wall-clock time, or the calling thread's CPU time on a
//! machine shared with other jobs (time sliced away to other processes does not count).

use std::time::Instant;

/// Which clock a measurement used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Clock {
    /// Elapsed real time.
    Wall,
    /// CPU time of the calling thread (one-thread measurements only).
    ThreadCpu,
}

impl Clock {
    /// The clock for a measurement on `threads` threads: thread CPU time for one thread
    /// (all the work runs on the caller), wall-clock time otherwise.
    pub fn for_threads(threads: usize) -> Self {
        if threads <= 1 && thread_cpu_seconds().is_finite() {
            Clock::ThreadCpu
        } else {
            Clock::Wall
        }
    }

    /// Seconds on this clock since an arbitrary origin (`origin` for the wall clock).
    pub fn now(self, origin: Instant) -> f64 {
        match self {
            Clock::Wall => origin.elapsed().as_secs_f64(),
            Clock::ThreadCpu => thread_cpu_seconds(),
        }
    }

    /// Name as written in JSON (`wall`, `thread-cpu`).
    pub fn name(self) -> &'static str {
        match self {
            Clock::Wall => "wall",
            Clock::ThreadCpu => "thread-cpu",
        }
    }
}

/// On-CPU seconds of the calling thread (`CLOCK_THREAD_CPUTIME_ID`, ns resolution), NaN if
/// the clock is missing.
pub fn thread_cpu_seconds() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `ts` is a valid out-pointer; the clock id is a constant of every Linux.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    if rc != 0 {
        return f64::NAN;
    }
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// CPU seconds (user + system) of this process so far, from `/proc/self/stat` (ticks of 10 ms).
pub fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name: state is field 3, utime 14, stime 15.
    let rest = &stat[stat.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}
