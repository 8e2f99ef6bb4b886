//! Reparameterised tanh-squashed diagonal Gaussian (SAC's policy head; paper eq. 6, 9–10).
//!
//! The actor outputs `μ` and a raw log-std `h` per action dimension. The log-std is squashed
//! smoothly into `[LOG_STD_MIN, LOG_STD_MAX]` (CleanRL's `sac_continuous_action.py`):
//! `ℓ = ℓ_min + ½(ℓ_max − ℓ_min)(tanh h + 1)`, `σ = exp ℓ`.
//! Reparameterisation (eq. 6, which prints `μ + σ` without the noise factor): `u = μ + σ·ε`,
//! `ε ~ N(0, I)`, action `a = tanh u`.
//! Log-probability with the change-of-variables correction (Haarnoja et al. 2018, app. C):
//! `log π(a|s) = Σ_j [−½ε_j² − ℓ_j − ½log 2π − log(1 − tanh² u_j)]`, using the stable form
//! `log(1 − tanh² u) = 2(log 2 − |u| − log(1 + e^{−2|u|}))`, with one exponential shared by
//! `tanh u` (see [`crate::fastmath`]).
//!
//! Backward, for upstream `g_a = ∂L/∂a` and `g_p = ∂L/∂log π` (ε fixed):
//! `g_u = g_a(1 − a²) + 2a·g_p`, `∂L/∂μ = g_u`, `∂L/∂ℓ = g_u σ ε − g_p`,
//! `∂L/∂h = ∂L/∂ℓ · ½(ℓ_max − ℓ_min)(1 − tanh² h)`.

use crate::fastmath;
use crate::simd::elementwise;

/// Lower bound of the log-std.
pub const LOG_STD_MIN: f32 = -5.0;
/// Upper bound of the log-std.
pub const LOG_STD_MAX: f32 = 2.0;
const HALF_LOG_2PI: f32 = 0.918_938_5;

/// `log(1 − tanh² u)` without cancellation.
pub fn log1m_tanh_sq(u: f32) -> f32 {
    tanh_and_log1m_tanh_sq(u).1
}

/// `(tanh u, log(1 − tanh² u))` from one exponential: with `e = exp(−2|u|)`,
/// `tanh u = sign(u)(1 − e)/(1 + e)` and `log(1 − tanh² u) = 2(log 2 − |u| − log(1 + e))`.
#[inline(always)]
pub fn tanh_and_log1m_tanh_sq(u: f32) -> (f32, f32) {
    let au = u.abs();
    let e = fastmath::exp(-2.0 * au);
    let t = ((1.0 - e) / (1.0 + e)).copysign(u);
    (t, 2.0 * (std::f32::consts::LN_2 - au - fastmath::ln_1p_unit(e)))
}

/// Per-row values the backward pass reuses: `σ_j` and `∂ℓ_j/∂h_j`.
#[derive(Debug)]
pub struct RowAux<'a> {
    /// `σ = exp ℓ`, length d.
    pub std: &'a mut [f32],
    /// `∂ℓ/∂h = ½(ℓ_max − ℓ_min)(1 − tanh² h)`, length d.
    pub dls_dh: &'a mut [f32],
    /// Scratch for the per-dimension log-prob terms, length d (keeps the main loop free of a
    /// reduction so that it vectorises).
    pub terms: &'a mut [f32],
}

/// The squashed log-std `ℓ(h)`.
pub fn squash_log_std(h: f32) -> f32 {
    LOG_STD_MIN + 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (fastmath::tanh(h) + 1.0)
}

/// The raw output `h` whose squashed log-std is `log_std` (the inverse of [`squash_log_std`]),
/// or `None` outside the open range `(LOG_STD_MIN, LOG_STD_MAX)`.
pub fn raw_log_std(log_std: f32) -> Option<f32> {
    let t = 2.0 * (log_std - LOG_STD_MIN) / (LOG_STD_MAX - LOG_STD_MIN) - 1.0;
    (t.abs() < 1.0).then(|| t.atanh())
}

/// Samples `a = tanh(μ + σε)` for one row and returns `log π(a|s)`.
/// `head` is the actor output row `[μ (d) ‖ h (d)]`; `eps`, `a` have length `d`.
pub fn sample_row(head: &[f32], eps: &[f32], a: &mut [f32]) -> f32 {
    let d = a.len();
    let (mu, h) = head.split_at(d);
    let mut logp = 0.0;
    for j in 0..d {
        let ls = squash_log_std(h[j]);
        let (t, log1m) = tanh_and_log1m_tanh_sq(mu[j] + fastmath::exp(ls) * eps[j]);
        a[j] = t;
        logp += -0.5 * eps[j] * eps[j] - ls - HALF_LOG_2PI - log1m;
    }
    logp
}

elementwise! {
/// [`sample_row`] that also stores `σ` and `∂ℓ/∂h` for [`backward_row_aux`].
pub fn sample_row_aux(head: &[f32], eps: &[f32], a: &mut [f32], aux: RowAux<'_>) -> f32 {
    let d = a.len();
    let (mu, h) = head.split_at(d);
    let half_range = 0.5 * (LOG_STD_MAX - LOG_STD_MIN);
    let (std, dls, terms) = (&mut aux.std[..d], &mut aux.dls_dh[..d], &mut aux.terms[..d]);
    let (h, eps) = (&h[..d], &eps[..d]);
    for j in 0..d {
        let th = fastmath::tanh(h[j]);
        let ls = LOG_STD_MIN + half_range * (th + 1.0);
        let s = fastmath::exp(ls);
        let (t, log1m) = tanh_and_log1m_tanh_sq(mu[j] + s * eps[j]);
        (a[j], std[j], dls[j]) = (t, s, half_range * (1.0 - th * th));
        terms[j] = -0.5 * eps[j] * eps[j] - ls - HALF_LOG_2PI - log1m;
    }
    terms.iter().sum()
}
}

elementwise! {
/// Backward of [`sample_row_aux`] without transcendental functions.
pub fn backward_row_aux(
    eps: &[f32],
    a: &[f32],
    std: &[f32],
    dls_dh: &[f32],
    g_a: &[f32],
    g_p: f32,
    d_head: &mut [f32],
) {
    let d = a.len();
    let (d_mu, d_h) = d_head.split_at_mut(d);
    for j in 0..d {
        let g_u = g_a[j] * (1.0 - a[j] * a[j]) + 2.0 * a[j] * g_p;
        d_mu[j] = g_u;
        d_h[j] = (g_u * std[j] * eps[j] - g_p) * dls_dh[j];
    }
}
}

/// Backward of [`sample_row`] (allocating; the learner uses [`backward_row_aux`]): writes `∂L/∂head` (`[∂μ ‖ ∂h]`) from `g_a` (length d) and `g_p`.
pub fn backward_row(head: &[f32], eps: &[f32], a: &[f32], g_a: &[f32], g_p: f32, d_head: &mut [f32]) {
    let d = a.len();
    let (mut std, mut dls_dh, mut a2, mut terms) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
    sample_row_aux(head, eps, &mut a2, RowAux { std: &mut std, dls_dh: &mut dls_dh, terms: &mut terms });
    backward_row_aux(eps, a, &std, &dls_dh, g_a, g_p, d_head);
}

/// Pull of the deterministic action `tanh μ` of `n` head rows `[μ ‖ h]` (`2A` wide) towards
/// `target` (`[n, A]`): returns `scale · Σ (tanh μ − a*)²` and adds its gradient
/// `2·scale·(tanh μ − a*)(1 − tanh² μ)` into `d_head`'s μ columns (the `h` columns untouched).
/// DAgger's imitation loss and SAC's behaviour-cloning term are this with their own `scale`.
pub fn mean_action_pull_grad(
    head: &[f32],
    target: &[f32],
    n: usize,
    a: usize,
    scale: f32,
    d_head: &mut [f32],
) -> f32 {
    let mut loss = 0.0;
    for i in 0..n {
        let (h, t) = (&head[i * 2 * a..i * 2 * a + a], &target[i * a..(i + 1) * a]);
        let d = &mut d_head[i * 2 * a..i * 2 * a + a];
        for j in 0..a {
            let y = h[j].tanh();
            let e = y - t[j];
            loss += e * e;
            d[j] += 2.0 * scale * e * (1.0 - y * y);
        }
    }
    loss * scale
}

/// Deterministic action `tanh μ` of one row (evaluation).
pub fn mean_action_row(head: &[f32], a: &mut [f32]) {
    let d = a.len();
    a.iter_mut().zip(&head[..d]).for_each(|(a, m)| *a = m.tanh());
}
