//! Iso-lines of a gridded field by marching squares, and "nice" contour levels.
//!
//! Each grid cell's four corners are classed above / below the level; the level crosses every edge whose two
//! corners differ, at the linearly interpolated point. Two crossings make one segment; four (a saddle) are paired
//! by the class of the cell's centre value (mean of the corners), so that contours never cross.

/// Up to about `count` round levels (1, 2, 2.5 or 5 × 10ᵏ apart) strictly between `lo` and `hi`.
pub fn nice_levels(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && hi > lo) || count == 0 {
        return Vec::new();
    }
    let raw = (hi - lo) / count as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * mag).find(|s| *s >= raw).unwrap_or(10.0 * mag);
    let first = (lo / step).floor() as i64 + 1;
    (first..).map(|k| k as f64 * step).take_while(|v| *v < hi).filter(|v| *v > lo).collect()
}

/// Segments of the `level` iso-line of `values` (`ys.len()` rows × `xs.len()` columns, row-major, row i at
/// y = `ys[i]`, column j at x = `xs[j]`). Empty when the sizes do not match.
pub fn contour_segments(values: &[f64], xs: &[f64], ys: &[f64], level: f64) -> Vec<[(f64, f64); 2]> {
    let (rows, cols) = (ys.len(), xs.len());
    let mut out = Vec::new();
    if rows < 2 || cols < 2 || values.len() != rows * cols {
        return out;
    }
    let v = |i: usize, j: usize| values[i * cols + j];
    for i in 0..rows - 1 {
        for j in 0..cols - 1 {
            // corners counter-clockwise from (i, j): bottom-left, bottom-right, top-right, top-left
            let c = [
                (xs[j], ys[i], v(i, j)),
                (xs[j + 1], ys[i], v(i, j + 1)),
                (xs[j + 1], ys[i + 1], v(i + 1, j + 1)),
                (xs[j], ys[i + 1], v(i + 1, j)),
            ];
            cell_segments(&c, level, &mut out);
        }
    }
    out
}

/// Adds the segments of one cell (corners counter-clockwise, edge k joins corner k and k + 1).
fn cell_segments(c: &[(f64, f64, f64); 4], level: f64, out: &mut Vec<[(f64, f64); 2]>) {
    if c.iter().any(|p| !p.2.is_finite()) {
        return;
    }
    let above = |k: usize| c[k].2 >= level;
    let crossing = |k: usize| -> Option<(f64, f64)> {
        let (a, b) = (c[k], c[(k + 1) % 4]);
        if above(k) == above((k + 1) % 4) {
            return None;
        }
        let s = (level - a.2) / (b.2 - a.2);
        Some((a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1)))
    };
    let e: Vec<Option<(f64, f64)>> = (0..4).map(crossing).collect();
    let hits: Vec<(f64, f64)> = e.iter().flatten().copied().collect();
    match hits.len() {
        2 => out.push([hits[0], hits[1]]),
        4 => {
            let centre_above = c.iter().map(|p| p.2).sum::<f64>() / 4.0 >= level;
            let pairs = if centre_above == above(0) { [(0, 1), (2, 3)] } else { [(3, 0), (1, 2)] };
            for (a, b) in pairs {
                if let (Some(p), Some(q)) = (e[a], e[b]) {
                    out.push([p, q]);
                }
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_are_round_and_inside() {
        assert_eq!(nice_levels(-0.3, 0.3, 6), vec![-0.2, -0.1, 0.0, 0.1, 0.2]);
        assert!(nice_levels(1.0, 1.0, 5).is_empty());
    }

    #[test]
    fn a_cone_gives_a_circle() {
        // z = 1 − r on [−1, 1]²; the 0.5 level is the circle r = 0.5.
        let n = 41;
        let xs: Vec<f64> = (0..n).map(|i| -1.0 + 2.0 * i as f64 / (n - 1) as f64).collect();
        let z: Vec<f64> = xs.iter().flat_map(|y| xs.iter().map(move |x| 1.0 - x.hypot(*y))).collect();
        let segs = contour_segments(&z, &xs, &xs, 0.5);
        assert!(segs.len() > 20);
        for s in segs.iter().flatten() {
            assert!((s.0.hypot(s.1) - 0.5).abs() < 0.01, "{s:?}");
        }
    }
}
