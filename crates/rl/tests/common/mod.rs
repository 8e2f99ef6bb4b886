//! Shared pieces of the learning tests.
#![allow(dead_code)]

use hexapod_rl::{evaluate, ActorArch, OffPolicyAgent, OffPolicyTrainer, Pendulum, Policy, ReplayConfig};
use std::ops::ControlFlow;

/// Small-network replay settings for the pendulum.
pub fn pendulum_replay(learning_starts: u64) -> ReplayConfig {
    ReplayConfig { buffer_size: 20_000, batch_size: 128, learning_starts, ..ReplayConfig::default() }
}

/// `[64, 64]` actor.
pub fn small_actor() -> ActorArch {
    ActorArch::Mlp { hidden: vec![64, 64] }
}

/// Trains `agent` for `steps` env transitions on one pendulum, then evaluates 10 episodes.
pub fn train_and_eval<A: OffPolicyAgent + Policy>(
    agent: &mut A,
    replay: ReplayConfig,
    steps: u64,
    seed: u64,
) -> f32 {
    let mut env = Pendulum::new(1);
    let mut trainer = OffPolicyTrainer::new(replay, &mut env, seed).expect("reset");
    let mut last = Vec::new();
    let flow = trainer
        .run(agent, &mut env, steps, &mut |ev| {
            if let hexapod_rl::TrainEvent::EpisodeEnd { ret, .. } = ev {
                last.push(ret);
            }
            ControlFlow::Continue(())
        })
        .expect("pendulum never fails");
    assert!(flow.is_continue());
    let mut eval_env = Pendulum::new(5);
    let r = evaluate(agent, &mut eval_env, 10, seed + 1000).expect("eval");
    eprintln!("last train returns {:?}; eval {:?}", &last[last.len().saturating_sub(5)..], r.returns);
    r.mean_return
}
