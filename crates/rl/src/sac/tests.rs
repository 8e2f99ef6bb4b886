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
    small_sac_with(|c| c)
}

fn small_sac_with(edit: impl FnOnce(SacConfig) -> SacConfig) -> (Sac, Vec<f32>, Vec<f32>) {
    let cfg = edit(SacConfig {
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
    });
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
    actor_gradient_check(0.0);
}

#[test]
fn actor_loss_gradient_with_the_bc_pull_matches_finite_differences() {
    actor_gradient_check(0.4);
}

fn actor_gradient_check(bc: f32) {
    let (mut sac, obs, act) = small_sac_with(|c| SacConfig { bc, ..c });
    // The pull's weight reads the last targets' mean |ŷ|.
    sac.s.y[..N].copy_from_slice(&[1.0, -2.0, 3.0, 0.5, -1.5, 2.0]);
    let (_, _, pull) = sac.actor_loss_grad(&obs, &act, N, true);
    assert_eq!(pull > 0.0, bc > 0.0, "pull {pull}");
    let grad = sac.actor_grads.clone();
    let err = fd_error(
        &mut |i, h| {
            let p0 = sac.actor.params[i];
            sac.actor.params[i] = p0 + h;
            let (l, ..) = sac.actor_loss_grad(&obs, &act, N, false);
            sac.actor.params[i] = p0;
            l
        },
        grad.len(),
        &grad,
    );
    assert!(err < 2e-2, "actor loss gradient error {err}");
}

#[test]
fn the_actor_waits_out_actor_delay_then_steps_at_actor_lr() {
    let (mut sac, obs, act) = small_sac_with(|c| SacConfig { actor_delay: 2, actor_lr: Some(1e-5), ..c });
    let mut b = crate::replay::Batch::new(N, O, A);
    (b.obs, b.next_obs, b.act) = (obs.clone(), obs.iter().map(|v| -v).collect(), act);
    b.rew = (0..N).map(|i| i as f32 - 2.0).collect();
    let max_step = |a: &[f32], b: &[f32]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
    let (actor0, critic0, alpha0) =
        (sac.actor.params.clone(), sac.critics.q[0].net.params.clone(), sac.alpha());
    for _ in 0..2 {
        sac.update(&b);
    }
    assert_eq!(sac.actor.params, actor0, "the actor stepped during actor_delay");
    assert_eq!(sac.alpha(), alpha0, "α stepped during actor_delay");
    // Adam's steps are at most ≈ its learning rate per parameter: the critics' 3e-4, the actor's 1e-5.
    assert!(max_step(&sac.critics.q[0].net.params, &critic0) > 1e-4, "the critics did not learn");
    let actor1 = sac.actor.params.clone();
    sac.update(&b);
    let step = max_step(&sac.actor.params, &actor1);
    assert!(step > 0.0 && step <= 1.01e-5, "actor step {step} after the delay");
    assert_ne!(sac.alpha(), alpha0, "α did not step after the delay");
}
