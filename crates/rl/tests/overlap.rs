//! The overlapped training loop (`ReplayConfig::overlap_env_step`): the env stepped on its own
//! thread during the step's updates. Same transitions as the serial loop before learning starts,
//! the same number of updates after, deterministic for a seed.

use std::ops::ControlFlow;

use hexapod_rl::offpolicy::Policy;
use hexapod_rl::{ActorArch, OffPolicyTrainer, Pendulum, ReplayConfig, Sac, SacConfig, TrainEvent};

/// An 8-unit SAC agent on one pendulum, trained `steps` env steps; returns the trainer, the
/// number of update events seen and the deterministic action on a fixed observation.
fn trained(overlap: bool, learning_starts: u64, steps: u64) -> (OffPolicyTrainer, u64, Vec<f32>) {
    let replay = ReplayConfig {
        buffer_size: 500,
        batch_size: 8,
        learning_starts,
        overlap_env_step: overlap,
        ..ReplayConfig::default()
    };
    let cfg = SacConfig {
        replay: replay.clone(),
        actor: ActorArch::Mlp { hidden: vec![8] },
        critic_hidden: vec![8],
        ..SacConfig::default()
    };
    let mut sac = Sac::new(cfg, 3, 1, 5).expect("sac");
    let mut env = Pendulum::new(1);
    let mut trainer = OffPolicyTrainer::new(replay, &mut env, 3).expect("reset");
    let mut updates = 0;
    let flow = trainer
        .run(&mut sac, &mut env, steps, &mut |ev| {
            if let TrainEvent::Update { env_steps, .. } = ev {
                assert!(env_steps >= learning_starts);
                updates += 1;
            }
            ControlFlow::Continue(())
        })
        .expect("run");
    assert!(flow.is_continue());
    let mut act = vec![0.0; 1];
    sac.act_deterministic(&[0.3, -0.2, 0.5], 1, &mut act);
    (trainer, updates, act)
}

#[test]
fn before_learning_starts_the_overlapped_loop_stores_the_serial_transitions() {
    let (serial, u_serial, _) = trained(false, 1_000, 60);
    let (overlapped, u_overlapped, _) = trained(true, 1_000, 60);
    assert_eq!((u_serial, u_overlapped), (0, 0));
    let (a, b) = (&serial.replay, &overlapped.replay);
    assert_eq!(a.len, 60);
    assert_eq!((&a.obs, &a.act, &a.rew, &a.next_obs), (&b.obs, &b.act, &b.rew, &b.next_obs));
}

#[test]
fn overlapped_loop_makes_as_many_updates_and_repeats_itself() {
    let (serial, u_serial, act_serial) = trained(false, 20, 80);
    let (first, u_first, act_first) = trained(true, 20, 80);
    let (second, u_second, act_second) = trained(true, 20, 80);
    // Updates after the steps that reach 20, 21, …, 80 transitions: 61 in both loops.
    assert_eq!((u_serial, u_first, serial.updates, first.updates), (61, 61, 61, 61));
    assert_eq!((u_second, second.env_steps), (61, 80));
    assert_eq!(first.replay.obs, second.replay.obs);
    // Stepped on the other thread, each transition still continues the one before.
    let rb = &first.replay;
    for k in 0..79 {
        assert_eq!(rb.next_obs[3 * k..3 * k + 3], rb.obs[3 * k + 3..3 * k + 6], "transition {k}");
    }
    assert_eq!(act_first, act_second, "same seed, same policy");
    // The minibatches differ (the newest transition is not yet eligible), so the policies do.
    assert_ne!(act_serial, act_first);
}
