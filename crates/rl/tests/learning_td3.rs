//! TD3 learns the pendulum swing-up within 20k steps; a zero learning rate does not.

mod common;
use common::*;
use hexapod_rl::{Td3, Td3Config};

fn config(lr: f32) -> Td3Config {
    Td3Config {
        replay: pendulum_replay(1000),
        lr,
        actor: small_actor(),
        critic_hidden: vec![64, 64],
        seed: 3,
        ..Td3Config::default()
    }
}

#[test]
fn td3_swings_up_pendulum() {
    let mut td3 = Td3::new(config(1e-3), 3, 1, 1).expect("td3");
    let mean = train_and_eval(&mut td3, config(1e-3).replay, 12_000, 3);
    assert!(mean > -250.0, "TD3 mean eval return {mean}");
}

#[test]
fn td3_with_zero_lr_fails_the_same_criterion() {
    let mut td3 = Td3::new(config(0.0), 3, 1, 1).expect("td3");
    let mean = train_and_eval(&mut td3, config(0.0).replay, 12_000, 3);
    assert!(mean < -250.0, "broken TD3 reached {mean}");
}
