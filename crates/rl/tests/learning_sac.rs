//! SAC learns the pendulum swing-up within 20k steps; a zero learning rate does not.

mod common;
use common::*;
use hexapod_rl::{Sac, SacConfig};

fn config(lr: f32) -> SacConfig {
    SacConfig {
        replay: pendulum_replay(1000),
        lr,
        actor: small_actor(),
        critic_hidden: vec![64, 64],
        seed: 7,
        ..SacConfig::default()
    }
}

#[test]
fn sac_swings_up_pendulum() {
    let mut sac = Sac::new(config(1e-3), 3, 1, 1).expect("sac");
    let mean = train_and_eval(&mut sac, config(1e-3).replay, 12_000, 7);
    assert!(mean > -250.0, "SAC mean eval return {mean}");
}

#[test]
fn sac_with_zero_lr_fails_the_same_criterion() {
    let mut sac = Sac::new(config(0.0), 3, 1, 1).expect("sac");
    let mean = train_and_eval(&mut sac, config(0.0).replay, 12_000, 7);
    assert!(mean < -250.0, "broken SAC reached {mean}");
}
