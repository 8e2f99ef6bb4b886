//! Small statistics used by the metrics and the summary.
//!
//! Per-episode spreads ([`std_pop`]) are population standard deviations over the time samples,
//! √(Σ(xᵢ − x̄)²/n): a sinusoid of amplitude A sampled over whole periods gives A/√2 exactly. Across episodes
//! ([`std_sample`]) the n − 1 (Bessel) form is used, as that estimates the spread of the next episode.

/// Arithmetic mean; NaN for an empty slice.
pub fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

/// Population standard deviation (divide by n); NaN for an empty slice.
pub fn std_pop(x: &[f64]) -> f64 {
    let m = mean(x);
    (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64).sqrt()
}

/// Sample standard deviation (divide by n − 1); `None` for fewer than two values.
pub fn std_sample(x: &[f64]) -> Option<f64> {
    if x.len() < 2 {
        return None;
    }
    let m = mean(x);
    Some((x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (x.len() - 1) as f64).sqrt())
}

/// Residuals of `y` about its least-squares line in `t`. With fewer than two distinct `t` the mean is removed.
pub fn detrend_linear(t: &[f64], y: &[f64]) -> Vec<f64> {
    let (tm, ym) = (mean(t), mean(y));
    let stt: f64 = t.iter().map(|ti| (ti - tm).powi(2)).sum();
    let sty: f64 = t.iter().zip(y).map(|(ti, yi)| (ti - tm) * (yi - ym)).sum();
    let slope = if stt > 0.0 { sty / stt } else { 0.0 };
    t.iter().zip(y).map(|(ti, yi)| yi - ym - slope * (ti - tm)).collect()
}

/// Centred moving average over `window` samples (made odd), truncated at the ends. `window` ≤ 1 returns `x`.
pub fn moving_average(x: &[f64], window: usize) -> Vec<f64> {
    let half = window / 2;
    if half == 0 {
        return x.to_vec();
    }
    let mut prefix = Vec::with_capacity(x.len() + 1);
    prefix.push(0.0);
    for v in x {
        prefix.push(prefix[prefix.len() - 1] + v);
    }
    (0..x.len())
        .map(|i| {
            let (lo, hi) = (i.saturating_sub(half), (i + half + 1).min(x.len()));
            (prefix[hi] - prefix[lo]) / (hi - lo) as f64
        })
        .collect()
}

/// Two-sided 95 % quantile of Student's t with `df` degrees of freedom, t₀.₉₇₅(df).
///
/// Exact table values (scipy.stats.t.ppf(0.975, df)) for df ≤ 30; above that the Cornish–Fisher expansion
/// z + (z³ + z)/(4 df) + (5z⁵ + 16z³ + 3z)/(96 df²) with z = 1.959964, which is within 1e-4 of the exact value.
pub fn t975(df: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157, 2.228139,
        2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922, 2.093024, 2.085963,
        2.079614, 2.073873, 2.068658, 2.063899, 2.059539, 2.055529, 2.051831, 2.048407, 2.045230, 2.042272,
    ];
    match df {
        0 => f64::NAN,
        1..=30 => TABLE[df - 1],
        _ => {
            let (z, d) = (1.959964_f64, df as f64);
            z + (z.powi(3) + z) / (4.0 * d) + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * d * d)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detrend_removes_a_line() {
        let t: Vec<f64> = (0..50).map(|i| i as f64 * 0.1).collect();
        let y: Vec<f64> = t.iter().map(|t| 3.0 - 0.5 * t).collect();
        assert!(detrend_linear(&t, &y).iter().all(|r| r.abs() < 1e-12));
    }

    #[test]
    fn moving_average_keeps_a_line_inside() {
        let x: Vec<f64> = (0..20).map(|i| i as f64).collect();
        let m = moving_average(&x, 5);
        assert!((2..18).all(|i| (m[i] - x[i]).abs() < 1e-12));
    }

    #[test]
    fn t_quantile_continues_the_table() {
        // scipy.stats.t.ppf(0.975, 31) = 2.039513, ppf(0.975, 100) = 1.983972
        assert!((t975(31) - 2.039513).abs() < 2e-4);
        assert!((t975(100) - 1.983972).abs() < 1e-4);
        assert!((t975(5) - 2.570582).abs() < 1e-9);
    }
}
