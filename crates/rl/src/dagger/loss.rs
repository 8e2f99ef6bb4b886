//! The two equations of the DAgger loop, one pure function each.

/// Imitation loss of `n` head rows `[μ ‖ log σ]` (`2A` wide) against the teacher's actions
/// `target` (`[n, A]`, in `[−1, 1]`): `L = 1/(nA) Σ (tanh μ − a*)²`, the squared error of the
/// student's deterministic action. Writes `∂L/∂head` into `d_head`:
/// `2/(nA) (tanh μ − a*)(1 − tanh² μ)` on μ and 0 on log σ (the student acts by its mean).
pub fn imitation_loss_grad(head: &[f32], target: &[f32], n: usize, a: usize, d_head: &mut [f32]) -> f32 {
    d_head[..n * 2 * a].fill(0.0);
    hexapod_nn::tanh_gaussian::mean_action_pull_grad(head, target, n, a, 1.0 / (n * a) as f32, d_head)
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
