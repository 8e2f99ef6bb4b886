//! The two equations of the DAgger loop, one pure function each.

/// Imitation loss of `n` head rows `[μ ‖ log σ]` (`2A` wide) against the teacher's actions
/// `target` (`[n, A]`, in `[−1, 1]`): `L = 1/(nA) Σ (tanh μ − a*)²`, the squared error of the
/// student's deterministic action. Writes `∂L/∂head` into `d_head`:
/// `2/(nA) (tanh μ − a*)(1 − tanh² μ)` on μ and 0 on log σ (the student acts by its mean).
pub fn imitation_loss_grad(head: &[f32], target: &[f32], n: usize, a: usize, d_head: &mut [f32]) -> f32 {
    d_head[..n * 2 * a].fill(0.0);
    hexapod_nn::tanh_gaussian::mean_action_pull_grad(head, target, n, a, 1.0 / (n * a) as f32, d_head)
}

/// The imitation loss with a weight `w_i ≥ 0` per row (`weights`, `n` long):
/// `L = Σ_i w_i Σ_j (tanh μ_ij − a*_ij)² / (A Σ_i w_i)`, [`imitation_loss_grad`] when every
/// `w_i` is 1 (and 0 when every `w_i` is 0). Writes `∂L/∂head` into `d_head` and each row's
/// unweighted error `Σ_j (tanh μ_ij − a*_ij)² / A` into `row_err`, so that the loss of any
/// subset of rows can be logged apart.
pub fn weighted_imitation_loss_grad(
    head: &[f32],
    target: &[f32],
    weights: &[f32],
    a: usize,
    d_head: &mut [f32],
    row_err: &mut [f32],
) -> f32 {
    let n = weights.len();
    d_head[..n * 2 * a].fill(0.0);
    let total: f32 = weights.iter().sum();
    let mut loss = 0.0;
    for (i, &w) in weights.iter().enumerate() {
        let (h, t) = (&head[i * 2 * a..(i + 1) * 2 * a], &target[i * a..(i + 1) * a]);
        row_err[i] = h[..a].iter().zip(t).map(|(m, t)| (m.tanh() - t).powi(2)).sum::<f32>() / a as f32;
        if total > 0.0 {
            let d = &mut d_head[i * 2 * a..(i + 1) * 2 * a];
            hexapod_nn::tanh_gaussian::mean_action_pull_grad(h, t, 1, a, w / (total * a as f32), d);
            loss += w * row_err[i];
        }
    }
    if total > 0.0 {
        loss / total
    } else {
        0.0
    }
}

/// The teacher's share β of the executed actions after `env_steps` transitions (DAgger's
/// mixture `π_i = β_i π* + (1 − β_i) π̂_i`, Ross et al. 2011, §3): 1 until `learning_starts`,
/// then falling linearly to 0 over `decay_steps`, 0 after.
pub fn teacher_share(env_steps: u64, learning_starts: u64, decay_steps: u64) -> f64 {
    if env_steps < learning_starts {
        return 1.0;
    }
    if decay_steps == 0 {
        return 0.0;
    }
    (1.0 - (env_steps - learning_starts) as f64 / decay_steps as f64).max(0.0)
}
