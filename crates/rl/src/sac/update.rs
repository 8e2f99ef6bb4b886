//! The SAC equations, one small function each (paper eq. 5, 9, 11; eq. 4 is
//! [`crate::critic::critic_loss`], eq. 6 and 10 are `hexapod_nn::tanh_gaussian`).

use crate::critic::td_target;

/// Clipped double-Q soft target (eq. 3 and 5 with the minimum of the two target critics):
/// `ŷ = r + γ(1 − d)(min_i Q'_i(s', a') − α log π(a'|s'))`, `a' ~ π(·|s')`.
/// `d` is 1 only for true termination: a time-limit truncation still bootstraps.
pub fn soft_q_target(
    r: f32,
    terminated: f32,
    min_q_next: f32,
    logp_next: f32,
    gamma: f32,
    alpha: f32,
) -> f32 {
    td_target(r, terminated, min_q_next - alpha * logp_next, gamma)
}

/// Per-sample actor objective (eq. 9 up to the constant `log Z`, scaled by α):
/// `α log π(a|s) − min_i Q_i(s, a)`, with `a = f_φ(ε; s)` reparameterised.
pub fn actor_objective(alpha: f32, logp: f32, min_q: f32) -> f32 {
    alpha * logp - min_q
}

/// Temperature loss (eq. 11) on `log α`: `J(α) = −α·(mean log π + H₀)`, and its gradient
/// `∂J/∂log α = −α·(mean log π + H₀)` (CleanRL parameterisation, α = exp(log α)).
pub fn alpha_loss(log_alpha: f32, mean_logp: f32, target_entropy: f32) -> (f32, f32) {
    let alpha = log_alpha.exp();
    let j = -alpha * (mean_logp + target_entropy);
    (j, j)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hand-computed batch: r = [1, −0.5, 2], d = [0, 1, 0], min Q' = [10, 4, −3],
    /// log π' = [−1.5, 0.2, 0.7], γ = 0.9, α = 0.2.
    /// ŷ₀ = 1 + 0.9·(10 + 0.3) = 10.27; ŷ₁ = −0.5 (terminal); ŷ₂ = 2 + 0.9·(−3 − 0.14) = −0.826.
    #[test]
    fn soft_q_target_hand_computed_batch() {
        let r = [1.0, -0.5, 2.0];
        let d = [0.0, 1.0, 0.0];
        let q = [10.0, 4.0, -3.0];
        let lp = [-1.5, 0.2, 0.7];
        let want = [10.27, -0.5, -0.826];
        for i in 0..3 {
            let y = soft_q_target(r[i], d[i], q[i], lp[i], 0.9, 0.2);
            assert!((y - want[i]).abs() < 1e-5, "{i}: {y} vs {}", want[i]);
        }
    }

    #[test]
    fn alpha_loss_gradient_matches_finite_difference() {
        let (la, lp, h) = (0.3f32, -2.5f32, -6.0f32);
        let (_, g) = alpha_loss(la, lp, h);
        let fd = (alpha_loss(la + 1e-3, lp, h).0 - alpha_loss(la - 1e-3, lp, h).0) / 2e-3;
        assert!((fd - g).abs() < 1e-3 * (1.0 + g.abs()), "{fd} vs {g}");
    }
}
