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

/// The behaviour-cloning weight after `k` actor steps: `bc·max(0, 1 − k/decay)` (constant for
/// `decay` 0) times the batch's mean |ŷ|, so that the pull keeps its size against a `Q` of any
/// scale (TD3+BC, Fujimoto & Gu 2021, eq. 3, normalise by the mean |Q|; their λ 2.5 is
/// `bc` 0.4). `bc` 0: off.
pub fn bc_weight(bc: f32, decay: u64, k: u64, mean_abs_target: f32) -> f32 {
    let left = if decay == 0 { 1.0 } else { (1.0 - k as f32 / decay as f32).max(0.0) };
    bc * left * mean_abs_target
}

/// Behaviour-cloning pull of the actor's mean action towards the batch's stored actions:
/// `L = w/n Σ_i Σ_j (tanh μ_ij − a_ij)²` over `n` head rows `[μ ‖ h]` (`2A` wide). Adds
/// `∂L/∂μ = 2w/n (tanh μ − a)(1 − tanh² μ)` into `d_head`'s μ columns; returns `L`.
pub fn bc_penalty_grad(head: &[f32], act: &[f32], n: usize, a: usize, w: f32, d_head: &mut [f32]) -> f32 {
    hexapod_nn::tanh_gaussian::mean_action_pull_grad(head, act, n, a, w / n as f32, d_head)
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

    /// Python: w = 0.4 * (1 - 10/40) * 5.0 = 1.5; mu = [0.5, -1.0], a = [0.2, -0.9];
    /// L = w * sum((tanh(mu) - a)**2) = 1.5 * (0.262117**2 + 0.138406**2) = 0.131792
    #[test]
    fn bc_weight_and_penalty_hand_computed() {
        let w = bc_weight(0.4, 40, 10, 5.0);
        assert!((w - 1.5).abs() < 1e-6, "{w}");
        assert_eq!(bc_weight(0.4, 40, 50, 5.0), 0.0, "the pull has decayed");
        assert_eq!(bc_weight(0.4, 0, 1_000_000, 5.0), 2.0, "decay 0: constant");
        let (head, act) = ([0.5f32, -1.0, 7.0, 7.0], [0.2f32, -0.9]);
        let mut d = [0.0f32, 0.0, 1.0, 1.0];
        let l = bc_penalty_grad(&head, &act, 1, 2, w, &mut d);
        assert!((l - 0.131_792).abs() < 1e-5, "{l}");
        let fd = |j: usize| {
            let mut hp = head;
            hp[j] += 1e-3;
            let mut hm = head;
            hm[j] -= 1e-3;
            let mut scratch = [0.0f32; 4];
            (bc_penalty_grad(&hp, &act, 1, 2, w, &mut scratch)
                - bc_penalty_grad(&hm, &act, 1, 2, w, &mut scratch))
                / 2e-3
        };
        for j in 0..2 {
            assert!((d[j] - fd(j)).abs() < 1e-3, "μ_{j}: {} vs {}", d[j], fd(j));
        }
        assert_eq!(d[2..], [1.0, 1.0], "the log-std columns are left as they were");
    }

    #[test]
    fn alpha_loss_gradient_matches_finite_difference() {
        let (la, lp, h) = (0.3f32, -2.5f32, -6.0f32);
        let (_, g) = alpha_loss(la, lp, h);
        let fd = (alpha_loss(la + 1e-3, lp, h).0 - alpha_loss(la - 1e-3, lp, h).0) / 2e-3;
        assert!((fd - g).abs() < 1e-3 * (1.0 + g.abs()), "{fd} vs {g}");
    }
}
