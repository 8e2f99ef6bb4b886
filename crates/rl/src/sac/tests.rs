//! Finite-difference checks of the SAC losses (critic eq. 4, actor eq. 9–10; temperature
//! eq. 11 is checked in `update.rs`).

use super::{Sac, SacConfig};
use crate::nets::{ActorArch, BranchConfig};
use crate::offpolicy::ReplayConfig;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const O: usize = 5;
const A: usize = 2;
const N: usize = 6;

fn small_sac() -> (Sac, Vec<f32>, Vec<f32>) {
    let cfg = SacConfig {
        replay: ReplayConfig { batch_size: N, ..ReplayConfig::default() },
        actor: ActorArch::Split {
            branches: vec![
                BranchConfig { cols: vec![0..2], widths: vec![4], conv: None },
                BranchConfig { cols: vec![2..5, 0..1], widths: vec![5], conv: None },
            ],
            hidden: vec![6],
        },
        critic_hidden: vec![7, 6],
        init_alpha: 0.3,
        ..SacConfig::default()
    };
    let sac = Sac::new(cfg, O, A, 1).expect("sac");
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let obs = (0..N * O).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let act = (0..N * A).map(|_| rng.gen_range(-0.9..0.9)).collect();
    (sac, obs, act)
}

/// Max relative error between `grad` and finite differences of the loss `params(i, h)`
/// (the loss with parameter `i` shifted by `h`).
/// Returns the worst error after dropping the `len / 25` worst entries: a ReLU pre-activation
/// within h of 0 (a kink) makes single entries disagree however small h is.
fn fd_error(params: &mut dyn FnMut(usize, f32) -> f32, len: usize, grad: &[f32]) -> f64 {
    let h = 1e-3f32;
    let mut errs = Vec::with_capacity(len);
    for i in 0..len {
        // Richardson extrapolation of central differences: cancels the O(h²) term, which is
        // large where tanh squashing and the log-std squash curve sharply.
        let d = |params: &mut dyn FnMut(usize, f32) -> f32, h: f32| {
            (params(i, h) as f64 - params(i, -h) as f64) / (2.0 * h as f64)
        };
        let fd = (4.0 * d(params, h / 2.0) - d(params, h)) / 3.0;
        let e = (fd - grad[i] as f64).abs() / (2e-2 + fd.abs());
        if e > 2e-2 {
            eprintln!("entry {i}: finite difference {fd}, analytic {}", grad[i]);
        }
        errs.push(e);
    }
    errs.sort_by(f64::total_cmp);
    errs[..len - len / 25].last().copied().unwrap_or(0.0)
}

#[test]
fn critic_loss_gradient_matches_finite_differences() {
    let (mut sac, obs, act) = small_sac();
    let y: Vec<f32> = (0..N).map(|i| i as f32 * 0.3 - 0.7).collect();
    sac.critics.set_inputs(&obs, &act, N);
    sac.critics.loss_grad(0, &y);
    let grad = sac.critics.q[0].grads().to_vec();
    let len = grad.len();
    let err = fd_error(
        &mut |i, h| {
            let p0 = sac.critics.q[0].net.params[i];
            sac.critics.q[0].net.params[i] = p0 + h;
            let l = sac.critics.loss_grad(0, &y);
            sac.critics.q[0].net.params[i] = p0;
            l
        },
        len,
        &grad,
    );
    assert!(err < 2e-2, "critic loss gradient error {err}");
}

#[test]
fn actor_loss_gradient_matches_finite_differences() {
    let (mut sac, obs, _) = small_sac();
    sac.actor_loss_grad(&obs, N, true);
    let grad = sac.actor_grads.clone();
    let err = fd_error(
        &mut |i, h| {
            let p0 = sac.actor.params[i];
            sac.actor.params[i] = p0 + h;
            let (l, _) = sac.actor_loss_grad(&obs, N, false);
            sac.actor.params[i] = p0;
            l
        },
        grad.len(),
        &grad,
    );
    assert!(err < 2e-2, "actor loss gradient error {err}");
}
