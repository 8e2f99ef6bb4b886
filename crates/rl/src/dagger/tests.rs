use std::ops::ControlFlow;

use super::aggregate::Aggregate;
use super::loss::{imitation_loss_grad, teacher_share, weighted_imitation_loss_grad};
use super::{Dagger, DaggerConfig, DaggerTrainer, Labeller};
use crate::env::VecEnv;
use crate::nets::ActorArch;
use crate::offpolicy::Policy;
use crate::pendulum::Pendulum;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A fixed nonlinear controller over the pendulum's `[cos θ, sin θ, θ̇]`.
struct Teacher;

impl Policy for Teacher {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        for i in 0..n {
            let (c, s, w) = (obs[3 * i], obs[3 * i + 1], obs[3 * i + 2]);
            out[i] = (-1.5 * s - 0.4 * w + 0.5 * c * w).tanh();
        }
    }
}

impl Labeller for Teacher {}

/// A teacher whose every row carries the same flags: left unlabelled, or labelled as near.
struct Marked<P> {
    policy: P,
    near: bool,
    unlabelled: bool,
}

impl<P: Policy> Policy for Marked<P> {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        self.policy.act_deterministic(obs, n, out);
    }
}

impl<P: Policy> Labeller for Marked<P> {
    fn labelled_near(&self, _i: usize) -> bool {
        self.near
    }

    fn unlabelled(&self, _i: usize) -> bool {
        self.unlabelled
    }
}

/// The same controller, declining to label any state.
fn silent() -> Marked<Teacher> {
    Marked { policy: Teacher, near: false, unlabelled: true }
}

#[test]
fn states_left_unlabelled_are_not_stored_and_give_no_update() {
    let mut env = Pendulum::new(2);
    let mut s = student(cfg());
    let mut tr = DaggerTrainer::new(cfg(), &mut env, 3, 7).expect("reset");
    let flow = tr.run(&mut s, &mut silent(), &mut env, 300, &mut |_| ControlFlow::Continue(())).expect("run");
    assert!(flow.is_continue());
    assert_eq!((tr.aggregate_len(), tr.updates, tr.env_steps), (0, 0, 600));
}

fn cfg() -> DaggerConfig {
    DaggerConfig {
        lr: 3e-3,
        batch_size: 64,
        buffer_size: 5_000,
        learning_starts: 200,
        teacher_decay_steps: 1_000,
        ..DaggerConfig::default()
    }
}

fn student(c: DaggerConfig) -> Dagger {
    Dagger::new(c, ActorArch::Mlp { hidden: vec![32, 32] }, None, 3, 1, 1).expect("student")
}

fn train(c: DaggerConfig, steps: u64) -> Dagger {
    let mut env = Pendulum::new(2);
    let mut s = student(c.clone());
    let mut tr = DaggerTrainer::new(c, &mut env, 3, 7).expect("reset");
    let flow =
        tr.run(&mut s, &mut Teacher, &mut env, steps, &mut |_| ControlFlow::Continue(())).expect("run");
    assert!(flow.is_continue());
    assert_eq!(tr.env_steps, 2 * steps);
    s
}

/// Mean squared gap between student and teacher on the states the student visits.
fn gap(s: &mut Dagger) -> f32 {
    let mut env = Pendulum::new(4);
    let mut obs = vec![0.0; 12];
    env.reset(99, &mut obs).expect("reset");
    let (mut a_s, mut a_t, mut step) = (vec![0.0; 4], vec![0.0; 4], crate::env::StepBatch::new(4, 3));
    let mut sum = 0.0;
    for _ in 0..200 {
        s.act_deterministic(&obs, 4, &mut a_s);
        Teacher.act_deterministic(&obs, 4, &mut a_t);
        sum += a_s.iter().zip(&a_t).map(|(x, y)| (x - y) * (x - y)).sum::<f32>();
        env.step(&a_s, &mut step).expect("step");
        obs.copy_from_slice(&step.obs);
    }
    sum / 800.0
}

#[test]
fn imitation_gradient_matches_finite_difference() {
    let (n, a) = (3, 2);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let head: Vec<f32> = (0..n * 2 * a).map(|_| rng.gen_range(-1.5..1.5)).collect();
    let target: Vec<f32> = (0..n * a).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let mut g = vec![0.0; head.len()];
    imitation_loss_grad(&head, &target, n, a, &mut g);
    let mut scratch = vec![0.0; head.len()];
    for k in 0..head.len() {
        let (mut hp, mut hm) = (head.clone(), head.clone());
        hp[k] += 1e-3;
        hm[k] -= 1e-3;
        let lp = imitation_loss_grad(&hp, &target, n, a, &mut scratch);
        let lm = imitation_loss_grad(&hm, &target, n, a, &mut scratch);
        let fd = (lp - lm) / 2e-3;
        assert!((fd - g[k]).abs() < 1e-3, "entry {k}: {fd} vs {}", g[k]);
    }
    // The log σ half of every row carries no gradient.
    assert!((0..n).all(|i| g[i * 2 * a + a..(i + 1) * 2 * a].iter().all(|&v| v == 0.0)));
}

/// By hand: tanh 0 = 0 against 0.5 and tanh(atanh 0.2) = 0.2 against −0.2 → (0.25 + 0.16)/2.
#[test]
fn imitation_loss_hand_computed() {
    let head = [0.0, 0.0, 0.2f32.atanh(), 0.0];
    let mut g = [0.0; 4];
    let l = imitation_loss_grad(&head, &[0.5, -0.2], 2, 1, &mut g);
    assert!((l - 0.205).abs() < 1e-6, "{l}");
    assert!((g[0] + 0.5).abs() < 1e-6 && (g[2] - 0.4 * 0.96).abs() < 1e-5, "{g:?}");
}

/// Unit weights give the unweighted loss and gradient; the hand example with weights 1 and 3
/// gives (0.25 + 3 · 0.16) / 4, and each row's own error whatever its weight.
#[test]
fn weighted_imitation_loss_against_the_unweighted_and_by_hand() {
    let (n, a) = (3, 2);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let head: Vec<f32> = (0..n * 2 * a).map(|_| rng.gen_range(-1.5..1.5)).collect();
    let target: Vec<f32> = (0..n * a).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let (mut g, mut gw, mut err) = (vec![0.0; head.len()], vec![0.0; head.len()], vec![0.0; n]);
    let l = imitation_loss_grad(&head, &target, n, a, &mut g);
    let lw = weighted_imitation_loss_grad(&head, &target, &[1.0; 3], a, &mut gw, &mut err);
    assert!((l - lw).abs() < 1e-6, "{l} vs {lw}");
    assert!(g.iter().zip(&gw).all(|(x, y)| (x - y).abs() < 1e-6), "{g:?} vs {gw:?}");
    assert!((err.iter().sum::<f32>() / n as f32 - l).abs() < 1e-6);
    let head = [0.0, 0.0, 0.2f32.atanh(), 0.0];
    let (mut g, mut err) = ([0.0; 4], [0.0; 2]);
    let l = weighted_imitation_loss_grad(&head, &[0.5, -0.2], &[1.0, 3.0], 1, &mut g, &mut err);
    assert!((l - 0.1825).abs() < 1e-6, "{l}");
    assert!((err[0] - 0.25).abs() < 1e-6 && (err[1] - 0.16).abs() < 1e-6, "{err:?}");
    // ∂/∂μ₀ = 2 · (1/4) · (0 − 0.5) · 1; ∂/∂μ₁ = 2 · (3/4) · 0.4 · 0.96.
    assert!((g[0] + 0.25).abs() < 1e-6 && (g[2] - 0.576).abs() < 1e-5, "{g:?}");
    let l0 = weighted_imitation_loss_grad(&head, &[0.5, -0.2], &[0.0, 0.0], 1, &mut g, &mut err);
    assert!(l0 == 0.0 && g.iter().all(|&v| v == 0.0) && (err[0] - 0.25).abs() < 1e-6);
}

#[test]
fn the_loss_splits_into_near_and_far_rows() {
    let p = super::trainer::parts(&[0.1, 0.4, 0.2, 0.3], &[true, false, false, true], 0.5);
    assert!((p.near_part - 0.1).abs() < 1e-6 && (p.far_part - 0.15).abs() < 1e-6, "{p:?}");
    assert!((p.imitation_loss - 0.25).abs() < 1e-6 && p.near_share == 0.5 && p.teacher_share == 0.5);
}

#[test]
fn teacher_share_falls_linearly_after_learning_starts() {
    assert_eq!(teacher_share(0, 10, 100), 1.0);
    assert_eq!(teacher_share(10, 10, 100), 1.0);
    assert!((teacher_share(60, 10, 100) - 0.5).abs() < 1e-12);
    assert_eq!(teacher_share(110, 10, 100), 0.0);
    assert_eq!(teacher_share(5_000, 10, 100), 0.0);
    assert_eq!(teacher_share(10, 10, 0), 0.0);
}

#[test]
fn student_gradient_matches_finite_difference() {
    let mut s = student(cfg());
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let rows: Vec<f32> = (0..4 * 3).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let target: Vec<f32> = (0..4).map(|_| rng.gen_range(-0.9..0.9)).collect();
    // Unequal weights, one of them 0: the gradient is the weighted loss's.
    let w = [1.0, 3.0, 0.0, 0.5];
    s.loss_grad(&rows, &target, &w);
    let g = s.grads.clone();
    for k in (0..s.actor.params.len()).step_by(97) {
        let p = s.actor.params[k];
        s.actor.params[k] = p + 1e-2;
        let lp = s.loss_grad(&rows, &target, &w);
        s.actor.params[k] = p - 1e-2;
        let lm = s.loss_grad(&rows, &target, &w);
        s.actor.params[k] = p;
        let fd = (lp - lm) / 2e-2;
        assert!((fd - g[k]).abs() < 2e-3 * (1.0 + g[k].abs()), "param {k}: {fd} vs {}", g[k]);
    }
}

#[test]
fn the_student_learns_the_teacher_on_its_own_states() {
    let mut untrained = student(cfg());
    let mut trained = train(cfg(), 2_500);
    let (before, after) = (gap(&mut untrained), gap(&mut trained));
    assert!(after < 0.01 && after < before / 5.0, "gap {before} → {after}");
}

/// A teacher that always pushes one way: its mirrored label pushes the other.
struct Biased;

impl Policy for Biased {
    fn act_deterministic(&mut self, _obs: &[f32], n: usize, out: &mut [f32]) {
        out[..n].fill(0.6);
    }
}

impl Labeller for Biased {}

/// 600 env steps of DAgger under `c` from `teacher`: the aggregate's size and the student's
/// mean action on a fixed state.
fn learn_for_600(c: DaggerConfig, teacher: &mut dyn Labeller) -> (usize, f32) {
    let (mut env, mut s) = (Pendulum::new(2), student(c.clone()));
    let mut tr = DaggerTrainer::new(c, &mut env, 3, 7).expect("reset");
    let flow = tr.run(&mut s, teacher, &mut env, 600, &mut |_| ControlFlow::Continue(()));
    assert!(flow.expect("run").is_continue());
    let mut obs = vec![0.0; 6];
    Pendulum::new(2).reset(5, &mut obs).expect("reset");
    let mut out = [0.0; 2];
    s.act_deterministic(&obs, 2, &mut out);
    (tr.aggregate_len(), (out[0] + out[1]) / 2.0)
}

/// With `mirror` every state is stored twice, the second time reflected with the reflected
/// label: a one-sided teacher's labels then cancel (the student's mean action near 0, not 0.6).
#[test]
fn mirrored_states_join_the_aggregate_with_mirrored_labels() {
    let mean_action = |mirror: bool| learn_for_600(DaggerConfig { mirror, ..cfg() }, &mut Biased);
    let ((plain_len, plain), (mirrored_len, mirrored)) = (mean_action(false), mean_action(true));
    assert_eq!((plain_len, mirrored_len), (1_200, 2_400));
    assert!((plain - 0.6).abs() < 0.1, "the plain student follows the teacher: {plain}");
    assert!(mirrored.abs() < 0.25, "mirrored labels cancel: {mirrored}");
}

/// The same one-sided teacher, every row labelled as near: with `mirror_near` false no
/// reflection is stored and the student keeps the teacher's side.
#[test]
fn mirror_near_false_leaves_the_near_labels_unreflected() {
    let run = |mirror_near: bool| {
        let mut near = Marked { policy: Biased, near: true, unlabelled: false };
        learn_for_600(DaggerConfig { mirror: true, mirror_near, ..cfg() }, &mut near)
    };
    let ((kept_len, kept), (all_len, all)) = (run(false), run(true));
    assert_eq!((kept_len, all_len), (1_200, 2_400));
    assert!((kept - 0.6).abs() < 0.1, "near labels unreflected: {kept}");
    assert!(all.abs() < 0.25, "near labels reflected cancel: {all}");
    let bad = DaggerConfig { mirror_near: false, ..cfg() };
    assert!(bad.validate().is_err_and(|e| e.to_string().contains("dagger.mirror_near")));
}

/// Weight decay shrinks the student's weights (AdamW: by lr·λ per step on top of the fit), and
/// leaves it able to learn the teacher.
#[test]
fn weight_decay_shrinks_the_weights_and_still_learns() {
    let norm = |s: &Dagger| s.actor.params.iter().map(|p| p * p).sum::<f32>().sqrt();
    let (plain, decayed) = (train(cfg(), 1_500), train(DaggerConfig { weight_decay: 0.5, ..cfg() }, 1_500));
    assert!(norm(&decayed) < 0.95 * norm(&plain), "|θ| {} vs {}", norm(&decayed), norm(&plain));
    let mut decayed = decayed;
    let (mut untrained, after) = (student(cfg()), gap(&mut decayed));
    assert!(after < gap(&mut untrained) / 5.0, "gap {after}");
    let e = Dagger::new(DaggerConfig { weight_decay: -1.0, ..cfg() }, ActorArch::default(), None, 3, 1, 1);
    assert!(e.expect_err("refused").to_string().contains("dagger.weight_decay"));
}

#[test]
fn same_seed_same_student() {
    let (a, b) = (train(cfg(), 400), train(cfg(), 400));
    assert_eq!(a.actor.params, b.actor.params);
    let c = train(DaggerConfig { seed: 2, ..cfg() }, 400);
    assert_ne!(a.actor.params, c.actor.params);
}

#[test]
fn the_aggregate_overwrites_its_oldest_state() {
    let mut g = Aggregate::new(2, 1, 1);
    for v in [1.0, 2.0, 3.0] {
        g.push(&[v], &[-v], v == 3.0);
    }
    assert_eq!(g.len, 2);
    let mut b = super::aggregate::Batch::default();
    g.sample(64, &mut ChaCha8Rng::seed_from_u64(0), &mut b);
    assert!(b.rows.contains(&3.0) && b.rows.contains(&2.0) && !b.rows.contains(&1.0));
    assert!(b.rows.iter().zip(&b.labels).all(|(r, l)| *r == -*l));
    assert!(
        b.rows.iter().zip(&b.near).all(|(r, near)| *near == (*r == 3.0)),
        "the flag travels with its row"
    );
}

#[test]
fn a_zero_batch_is_a_config_error() {
    let e = Dagger::new(DaggerConfig { batch_size: 0, ..cfg() }, ActorArch::default(), None, 3, 1, 1);
    assert!(e.expect_err("refused").to_string().contains("dagger.batch_size"));
}
