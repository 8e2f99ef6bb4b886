//! Short human-readable counts and durations for the progress line.

use std::time::Duration;

/// A count with an SI suffix and three significant digits at most: `999`, `1.2k`, `12.3k`, `100k`,
/// `2.5M`, `1G`. A trailing `.0` is dropped.
pub fn format_count(n: u64) -> String {
    const UNITS: [&str; 6] = ["k", "M", "G", "T", "P", "E"];
    if n < 1000 {
        return n.to_string();
    }
    let mut scaled = n as f64;
    for (i, unit) in UNITS.iter().enumerate() {
        scaled /= 1000.0;
        let decimals = if scaled < 99.95 { 1 } else { 0 };
        let text = format!("{scaled:.decimals$}");
        // Rounding may carry into the next unit (999_950 -> "1000k"): move up unless this is the last.
        if text.parse::<f64>().is_ok_and(|v| v >= 1000.0) && i + 1 < UNITS.len() {
            continue;
        }
        let text = text.strip_suffix(".0").unwrap_or(&text);
        return format!("{text}{unit}");
    }
    n.to_string()
}

/// A duration at the two largest non-zero units, rounded down to whole seconds: `0s`, `45s`, `1m05s`,
/// `2h03m`, `3d04h`.
pub fn format_duration(d: Duration) -> String {
    let s = d.as_secs();
    let (days, hours, minutes, seconds) = (s / 86_400, s / 3600 % 24, s / 60 % 60, s % 60);
    if days > 0 {
        format!("{days}d{hours:02}h")
    } else if hours > 0 {
        format!("{hours}h{minutes:02}m")
    } else if minutes > 0 {
        format!("{minutes}m{seconds:02}s")
    } else {
        format!("{seconds}s")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts() {
        let cases = [
            (0, "0"),
            (999, "999"),
            (1000, "1k"),
            (1234, "1.2k"),
            (12_345, "12.3k"),
            (99_949, "99.9k"),
            (99_950, "100k"),
            (100_000, "100k"),
            (123_456, "123k"),
            (999_499, "999k"),
            (999_500, "1M"),
            (2_500_000, "2.5M"),
            (1_000_000_000, "1G"),
            (u64::MAX, "18.4E"),
        ];
        for (n, expected) in cases {
            assert_eq!(format_count(n), expected, "{n}");
        }
    }

    #[test]
    fn durations() {
        let cases = [
            (0, "0s"),
            (45, "45s"),
            (60, "1m00s"),
            (72, "1m12s"),
            (3599, "59m59s"),
            (3600, "1h00m"),
            (7380, "2h03m"),
            (86_400 + 4 * 3600 + 59, "1d04h"),
        ];
        for (s, expected) in cases {
            assert_eq!(format_duration(Duration::from_secs(s)), expected, "{s}s");
        }
        assert_eq!(format_duration(Duration::from_millis(1999)), "1s");
    }
}
