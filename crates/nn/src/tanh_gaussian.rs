//! Reparameterised tanh-squashed diagonal Gaussian (SAC's policy head; paper eq. 6, 9–10).
//!
//! The actor outputs `μ` and a raw log-std `h` per action dimension. The log-std is squashed
//! smoothly into `[LOG_STD_MIN, LOG_STD_MAX]` (CleanRL's `sac_continuous_action.py`):
//! `ℓ = ℓ_min + ½(ℓ_max − ℓ_min)(tanh h + 1)`, `σ = exp ℓ`.
//! Reparameterisation (eq. 6): `u = μ + σ·ε`, `ε ~ N(0, I)`, action `a = tanh u`.
//! Log-probability with the change-of-variables correction (Haarnoja et al. 2018, app. C):
//! `log π(a|s) = Σ_j [−½ε_j² − ℓ_j − ½log 2π − log(1 − tanh² u_j)]`, using the stable form
//! `log(1 − tanh² u) = 2(log 2 − u − softplus(−2u))`.
//!
//! Backward, for upstream `g_a = ∂L/∂a` and `g_p = ∂L/∂log π` (ε fixed):
//! `g_u = g_a(1 − a²) + 2a·g_p`, `∂L/∂μ = g_u`, `∂L/∂ℓ = g_u σ ε − g_p`,
//! `∂L/∂h = ∂L/∂ℓ · ½(ℓ_max − ℓ_min)(1 − tanh² h)`.

/// Lower bound of the log-std.
pub const LOG_STD_MIN: f32 = -5.0;
/// Upper bound of the log-std.
pub const LOG_STD_MAX: f32 = 2.0;
const HALF_LOG_2PI: f32 = 0.918_938_5;

/// `log(1 − tanh² u)` without cancellation.
pub fn log1m_tanh_sq(u: f32) -> f32 {
    let softplus = |x: f32| if x > 20.0 { x } else { x.exp().ln_1p() };
    2.0 * (std::f32::consts::LN_2 - u - softplus(-2.0 * u))
}

/// The squashed log-std `ℓ(h)`.
pub fn squash_log_std(h: f32) -> f32 {
    LOG_STD_MIN + 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (h.tanh() + 1.0)
}

/// Samples `a = tanh(μ + σε)` for one row and returns `log π(a|s)`.
/// `head` is the actor output row `[μ (d) ‖ h (d)]`; `eps`, `a` have length `d`.
pub fn sample_row(head: &[f32], eps: &[f32], a: &mut [f32]) -> f32 {
    let d = a.len();
    let (mu, h) = head.split_at(d);
    let mut logp = 0.0;
    for j in 0..d {
        let ls = squash_log_std(h[j]);
        let u = mu[j] + ls.exp() * eps[j];
        a[j] = u.tanh();
        logp += -0.5 * eps[j] * eps[j] - ls - HALF_LOG_2PI - log1m_tanh_sq(u);
    }
    logp
}

/// Backward of [`sample_row`]: writes `∂L/∂head` (`[∂μ ‖ ∂h]`) from `g_a` (length d) and `g_p`.
pub fn backward_row(head: &[f32], eps: &[f32], a: &[f32], g_a: &[f32], g_p: f32, d_head: &mut [f32]) {
    let d = a.len();
    let h = &head[d..];
    let (d_mu, d_h) = d_head.split_at_mut(d);
    for j in 0..d {
        let g_u = g_a[j] * (1.0 - a[j] * a[j]) + 2.0 * a[j] * g_p;
        let ls = squash_log_std(h[j]);
        let d_ls = g_u * ls.exp() * eps[j] - g_p;
        let th = h[j].tanh();
        d_mu[j] = g_u;
        d_h[j] = d_ls * 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (1.0 - th * th);
    }
}

/// Deterministic action `tanh μ` of one row (evaluation).
pub fn mean_action_row(head: &[f32], a: &mut [f32]) {
    let d = a.len();
    a.iter_mut().zip(&head[..d]).for_each(|(a, m)| *a = m.tanh());
}
