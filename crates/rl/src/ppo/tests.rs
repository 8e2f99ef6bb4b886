//! Finite-difference check of the PPO minibatch loss gradient (surrogate, entropy, value).

use super::agent::Ppo;
use super::config::PpoConfig;
use super::rollout::Rollout;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn minibatch_loss_gradient_matches_finite_differences() {
    let (o, a, n) = (4, 2, 16);
    let cfg = PpoConfig {
        num_steps: n,
        num_minibatches: 1,
        ent_coef: 0.05,
        critic_hidden: vec![5],
        ..PpoConfig::default()
    };
    let mut ppo = Ppo::new(PpoConfig { actor: crate::ActorArch::Mlp { hidden: vec![6] }, ..cfg }, o, a, 1)
        .expect("ppo");
    ppo.actor.scale_output_layer(100.0); // undo the small head init so that ratios move
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let mut ro = Rollout::new(1, n, o, a);
    ro.obs.iter_mut().chain(ro.act.iter_mut()).for_each(|v| *v = rng.gen_range(-1.0..1.0));
    ro.adv.iter_mut().chain(ro.ret.iter_mut()).for_each(|v| *v = rng.gen_range(-1.0..1.0));
    ro.logp.iter_mut().for_each(|v| *v = rng.gen_range(-2.5..-1.5));
    ppo.gather_all(&ro);
    let loss = |ppo: &mut Ppo| {
        let l = ppo.minibatch_grads(n);
        (l.pg_loss - ppo.cfg.ent_coef * l.entropy + ppo.cfg.vf_coef * l.v_loss) as f64
    };
    loss(&mut ppo);
    let grads = ppo.grads_snapshot();
    let h = 1e-3f32;
    for t in 0..3 {
        let mut errs = Vec::new();
        for i in 0..grads[t].len() {
            let p0 = ppo.param_mut(t, i, None);
            ppo.param_mut(t, i, Some(p0 + h));
            let lp = loss(&mut ppo);
            ppo.param_mut(t, i, Some(p0 - h));
            let lm = loss(&mut ppo);
            ppo.param_mut(t, i, Some(p0));
            let fd = (lp - lm) / (2.0 * h as f64);
            errs.push((fd - grads[t][i] as f64).abs() / (2e-2 + fd.abs()));
        }
        errs.sort_by(f64::total_cmp);
        // As for SAC: ReLU kinks and clip boundaries within h make single entries disagree.
        let worst = errs[errs.len() - 1 - errs.len() / 25];
        assert!(worst < 2e-2, "PPO loss gradient error {worst} in tensor {t}");
    }
}
