//! Batched tanh-Gaussian head: rows of the actor output `[n, 2A]` → actions `[n, A]` and
//! `log π` `[n]` (eq. 6 and the log-prob correction), and the backward pass (eq. 10). Inside a
//! multi-thread pool the rows are processed in two halves in parallel.

use hexapod_nn::tanh_gaussian::{backward_row_aux, sample_row_aux, RowAux};

/// Per-row buffers of the head for `n` rows.
#[derive(Debug)]
pub struct HeadRows<'a> {
    /// Noise ε `[n, A]`.
    pub eps: &'a [f32],
    /// Actions `[n, A]`.
    pub act: &'a mut [f32],
    /// `log π` `[n]`.
    pub logp: &'a mut [f32],
    /// σ `[n, A]` (kept for the backward pass).
    pub std: &'a mut [f32],
    /// `∂ℓ/∂h` `[n, A]` (kept for the backward pass).
    pub dls_dh: &'a mut [f32],
    /// Scratch `[n, A]`.
    pub terms: &'a mut [f32],
}

fn parallel(n: usize) -> bool {
    n >= 64 && rayon::current_thread_index().is_some() && rayon::current_num_threads() > 1
}

/// Samples every row of `head` (`[n, 2A]`, `A = act_dim`).
pub fn sample_rows(head: &[f32], rows: HeadRows<'_>, act_dim: usize) {
    let n = rows.logp.len();
    if !parallel(n) {
        for i in 0..n {
            let (r, r2) = (i * act_dim..(i + 1) * act_dim, i * 2 * act_dim..(i + 1) * 2 * act_dim);
            let terms = &mut rows.terms[r.clone()];
            let aux = RowAux { std: &mut rows.std[r.clone()], dls_dh: &mut rows.dls_dh[r.clone()], terms };
            rows.logp[i] = sample_row_aux(&head[r2], &rows.eps[r.clone()], &mut rows.act[r], aux);
        }
        return;
    }
    let (lo, hi) = split(rows, n / 2, act_dim);
    let (h_lo, h_hi) = head.split_at(n / 2 * 2 * act_dim);
    rayon::join(|| sample_rows(h_lo, lo, act_dim), || sample_rows(h_hi, hi, act_dim));
}

fn split(r: HeadRows<'_>, mid: usize, a: usize) -> (HeadRows<'_>, HeadRows<'_>) {
    let (e0, e1) = r.eps.split_at(mid * a);
    let (a0, a1) = r.act.split_at_mut(mid * a);
    let (l0, l1) = r.logp.split_at_mut(mid);
    let (s0, s1) = r.std.split_at_mut(mid * a);
    let (d0, d1) = r.dls_dh.split_at_mut(mid * a);
    let (t0, t1) = r.terms.split_at_mut(mid * a);
    (
        HeadRows { eps: e0, act: a0, logp: l0, std: s0, dls_dh: d0, terms: t0 },
        HeadRows { eps: e1, act: a1, logp: l1, std: s1, dls_dh: d1, terms: t1 },
    )
}

/// `∂L/∂head` (`[n, 2A]`) from `∂L/∂a` (`g_a`, `[n, A]`) and a common `∂L/∂log π` (`g_p`).
pub fn backward_rows(rows: &HeadRows<'_>, g_a: &[f32], g_p: f32, d_head: &mut [f32], act_dim: usize) {
    let a = act_dim;
    for (i, dh) in d_head.chunks_exact_mut(2 * a).take(rows.logp.len()).enumerate() {
        let r = i * a..(i + 1) * a;
        let (std, dls) = (&rows.std[r.clone()], &rows.dls_dh[r.clone()]);
        backward_row_aux(&rows.eps[r.clone()], &rows.act[r.clone()], std, dls, &g_a[r], g_p, dh);
    }
}
