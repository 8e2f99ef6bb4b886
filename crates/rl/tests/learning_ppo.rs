//! PPO reaches a mean return better than −400 on the pendulum within 60 iterations of
//! 8 envs × 256 steps (123k transitions); a zero learning rate does not.

use hexapod_rl::{evaluate, Pendulum, Ppo, PpoConfig, PpoTrainer, TrainEvent};
use std::ops::ControlFlow;

const ENVS: usize = 8;

fn config(lr: f32) -> PpoConfig {
    // Pendulum settings after rl-baselines3-zoo (γ 0.9, lr 1e-3, 10 epochs), without gSDE.
    PpoConfig {
        num_steps: 256,
        lr,
        gamma: 0.9,
        num_minibatches: 8,
        reward_scale: 0.1,
        seed: 11,
        ..PpoConfig::default()
    }
}

fn train(lr: f32, iterations: u64) -> f32 {
    let mut env = Pendulum::new(ENVS);
    let mut ppo = Ppo::new(config(lr), 3, 1, ENVS).expect("ppo");
    let mut trainer = PpoTrainer::new(&ppo, &mut env, 11).expect("reset");
    let mut rets = Vec::new();
    let flow = trainer
        .run(&mut ppo, &mut env, iterations, &mut |ev| {
            match ev {
                TrainEvent::EpisodeEnd { ret, .. } => rets.push(ret),
                TrainEvent::Update { updates, losses, .. } if updates % 10 == 0 => {
                    let recent = &rets[rets.len().saturating_sub(16)..];
                    eprintln!(
                        "iter {updates}: train return {:.0} {losses:?}",
                        recent.iter().sum::<f32>() / recent.len().max(1) as f32
                    );
                }
                _ => {}
            }
            ControlFlow::Continue(())
        })
        .expect("pendulum never fails");
    assert!(flow.is_continue());
    let mut eval_env = Pendulum::new(5);
    let r = evaluate(&mut ppo, &mut eval_env, 10, 77).expect("eval");
    eprintln!("eval {:?}", r.returns);
    r.mean_return
}

#[test]
fn ppo_swings_up_pendulum() {
    let mean = train(1e-3, 60);
    assert!(mean > -400.0, "PPO mean eval return {mean}");
}

#[test]
fn ppo_with_zero_lr_fails_the_same_criterion() {
    let mean = train(0.0, 60);
    assert!(mean < -400.0, "broken PPO reached {mean}");
}
