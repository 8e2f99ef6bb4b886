//! Column gathers of a branched network: each branch reads a concatenation of column ranges of the
//! `[n, d]` input, and its input gradient is scattered back into those columns.

use std::ops::Range;

/// Width of a branch's gathered columns.
pub(crate) fn gathered(cols: &[Range<usize>]) -> usize {
    cols.iter().map(|r| r.len()).sum()
}

/// `out[i, :] = concat_r x[i, r]` for the column ranges `cols`.
pub(crate) fn gather(x: &[f32], d: usize, n: usize, cols: &[Range<usize>], out: &mut [f32]) {
    let w = gathered(cols);
    for i in 0..n {
        let mut j = 0;
        for r in cols {
            out[i * w + j..i * w + j + r.len()].copy_from_slice(&x[i * d + r.start..i * d + r.end]);
            j += r.len();
        }
    }
}

/// `dx[i, r] += g[i, ·]` for the column ranges `cols` (inverse of [`gather`]).
pub(crate) fn scatter_add(g: &[f32], d: usize, n: usize, cols: &[Range<usize>], dx: &mut [f32]) {
    let w = gathered(cols);
    for i in 0..n {
        let mut j = 0;
        for r in cols {
            let src = &g[i * w + j..i * w + j + r.len()];
            dx[i * d + r.start..i * d + r.end].iter_mut().zip(src).for_each(|(a, b)| *a += b);
            j += r.len();
        }
    }
}
