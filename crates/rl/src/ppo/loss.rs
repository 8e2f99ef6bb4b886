//! PPO equations (Schulman et al. 2017), one function each.

use std::f32::consts::PI;

/// Diagonal Gaussian `log N(a; μ, σ²) = Σ_j −½((a_j − μ_j)/σ_j)² − log σ_j − ½ log 2π`.
pub fn gaussian_log_prob(a: &[f32], mu: &[f32], log_std: &[f32]) -> f32 {
    a.iter()
        .zip(mu)
        .zip(log_std)
        .map(|((a, m), ls)| {
            let z = (a - m) / ls.exp();
            -0.5 * z * z - ls - 0.5 * (2.0 * PI).ln()
        })
        .sum()
}

/// Entropy of the diagonal Gaussian `Σ_j ½ + ½ log 2π + log σ_j`.
pub fn gaussian_entropy(log_std: &[f32]) -> f32 {
    log_std.iter().map(|ls| 0.5 + 0.5 * (2.0 * PI).ln() + ls).sum()
}

/// `(∂log N/∂μ_j, ∂log N/∂log σ_j) = ((a − μ)/σ², ((a − μ)/σ)² − 1)`.
pub fn gaussian_log_prob_grad(a: f32, mu: f32, log_std: f32) -> (f32, f32) {
    let s = log_std.exp();
    let z = (a - mu) / s;
    (z / s, z * z - 1.0)
}

/// Clipped surrogate (PPO eq. 7, as a loss): `max(−Â·ρ, −Â·clip(ρ, 1−ε, 1+ε))` with
/// `ρ = exp(log π − log π_old)`; returns the loss and `∂loss/∂log π`.
pub fn clipped_surrogate(logp: f32, logp_old: f32, adv: f32, clip: f32) -> (f32, f32) {
    let ratio = (logp - logp_old).exp();
    let unclipped = -adv * ratio;
    let clipped = -adv * ratio.clamp(1.0 - clip, 1.0 + clip);
    if unclipped >= clipped {
        (unclipped, -adv * ratio)
    } else {
        (clipped, 0.0)
    }
}

/// Generalised advantage estimation (Schulman et al. 2016) over one env's trajectory slice:
/// `δ_t = r_t + γ(1 − d_t)V_{t+1} − V_t`, `Â_t = δ_t + γλ(1 − d_t)Â_{t+1}`, returns
/// `R_t = Â_t + V_t`. `d_t` = 1 where the episode ended at step t (a truncation's bootstrap
/// value is folded into `r_t` by the caller); `v_last` is `V(s_T)` after the slice.
#[allow(clippy::too_many_arguments)] // the formula's inputs, each a named slice or scalar
pub fn gae(
    rew: &[f32],
    val: &[f32],
    done: &[bool],
    v_last: f32,
    gamma: f32,
    lambda: f32,
    adv: &mut [f32],
    ret: &mut [f32],
) {
    let mut next_adv = 0.0;
    let mut next_v = v_last;
    for t in (0..rew.len()).rev() {
        let nd = if done[t] { 0.0 } else { 1.0 };
        let delta = rew[t] + gamma * nd * next_v - val[t];
        next_adv = delta + gamma * lambda * nd * next_adv;
        adv[t] = next_adv;
        ret[t] = next_adv + val[t];
        next_v = val[t];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gae_hand_computed() {
        // γ = 0.5, λ = 0.5, V(s_3) = 4; the episode ends after step 1.
        let (rew, val, done) = ([1.0, 2.0, 1.0], [0.0, 1.0, 3.0], [false, true, false]);
        let (mut adv, mut ret) = ([0.0; 3], [0.0; 3]);
        gae(&rew, &val, &done, 4.0, 0.5, 0.5, &mut adv, &mut ret);
        // δ2 = 1 + 2 − 3 = 0 → Â2 = 0; δ1 = 2 − 1 = 1 → Â1 = 1; δ0 = 1 + 0.5 − 0 = 1.5 → Â0 = 1.5 + 0.25 = 1.75.
        assert_eq!(adv, [1.75, 1.0, 0.0]);
        assert_eq!(ret, [1.75, 2.0, 3.0]);
    }

    #[test]
    fn surrogate_gradient_is_zero_outside_the_clip() {
        let (_, g) = clipped_surrogate(0.5, 0.0, 1.0, 0.2);
        assert_eq!(g, 0.0);
        let (l, g) = clipped_surrogate(0.05, 0.0, 1.0, 0.2);
        assert!((l + 0.05f32.exp()).abs() < 1e-6 && (g + 0.05f32.exp()).abs() < 1e-6);
    }

    #[test]
    fn gaussian_gradient_matches_finite_differences() {
        let (a, m, ls) = (0.3f32, -0.2f32, -0.4f32);
        let (gm, gs) = gaussian_log_prob_grad(a, m, ls);
        let f = |m: f32, ls: f32| gaussian_log_prob(&[a], &[m], &[ls]);
        let fm = (f(m + 1e-3, ls) - f(m - 1e-3, ls)) / 2e-3;
        let fs = (f(m, ls + 1e-3) - f(m, ls - 1e-3)) / 2e-3;
        assert!((fm - gm).abs() < 1e-2 && (fs - gs).abs() < 1e-2, "{fm} {gm} {fs} {gs}");
    }
}
