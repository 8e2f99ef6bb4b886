//! Config parsing (defaults, unknown fields rejected), pendulum contract checks, and the
//! off-policy loop's handling of truncation.
#![allow(clippy::single_range_in_vec_init)]

use hexapod_rl::{ActorArch, Pendulum, PpoConfig, SacConfig, StepBatch, Td3Config, VecEnv};

#[test]
fn configs_fill_defaults_and_reject_unknown_fields() {
    let sac: SacConfig =
        serde_json::from_str(r#"{"lr": 0.001, "replay": {"batch_size": 64}}"#).expect("parse");
    assert_eq!((sac.lr, sac.replay.batch_size, sac.replay.buffer_size), (0.001, 64, 1_000_000));
    assert_eq!((sac.gamma, sac.tau, sac.replay.learning_starts), (0.99, 0.005, 10_000));
    assert_eq!(sac.critic_hidden, vec![64, 256, 256]);
    let typo = serde_json::from_str::<SacConfig>(r#"{"learning_rate": 0.001}"#);
    assert!(typo.expect_err("typo").to_string().contains("learning_rate"));
    assert!(serde_json::from_str::<Td3Config>(r#"{"replay": {"batch": 3}}"#).is_err());
    assert!(serde_json::from_str::<PpoConfig>(r#"{"clip": 0.1}"#).is_err());
}

#[test]
fn out_of_range_values_are_rejected_by_name() {
    use hexapod_rl::{Ppo, Sac, Td3};
    let err = Sac::new(SacConfig { gamma: 1.5, ..SacConfig::default() }, 3, 1, 1).expect_err("gamma");
    assert!(err.to_string().contains("gamma"), "{err}");
    assert!(Td3::new(Td3Config { policy_delay: 0, ..Td3Config::default() }, 3, 1, 1).is_err());
    assert!(Ppo::new(PpoConfig { num_minibatches: 0, ..PpoConfig::default() }, 3, 1, 1).is_err());
}

#[test]
fn paper_actor_parses_from_column_ranges() {
    let json = r#"{"kind": "split", "hidden": [256], "branches": [
        {"cols": [{"start": 0, "end": 12}, {"start": 48, "end": 66}], "widths": [128]},
        {"cols": [{"start": 12, "end": 48}], "widths": [128]}]}"#;
    let arch: ActorArch = serde_json::from_str(json).expect("parse");
    let mut rng = rand::thread_rng();
    let net = arch.build(66, 36, hexapod_nn::Activation::Identity, &mut rng).expect("build");
    assert_eq!((net.in_dim(), net.out_dim()), (66, 36));
    let bad = ActorArch::paper(vec![0..12], vec![12..70]);
    assert!(bad.build(66, 36, hexapod_nn::Activation::Identity, &mut rng).is_err());
}

fn rollout(seed: u64) -> Vec<f32> {
    let mut env = Pendulum::new(3);
    let mut obs = vec![0.0; 9];
    env.reset(seed, &mut obs).expect("reset");
    let mut out = StepBatch::new(3, 3);
    let mut trace = obs.clone();
    for t in 0..250 {
        let a = [((t as f32) * 0.1).sin(), -0.5, 1.0];
        env.step(&a, &mut out).expect("step");
        trace.extend_from_slice(&out.obs);
        trace.extend_from_slice(&out.reward);
    }
    trace
}

#[test]
fn pendulum_is_deterministic_and_truncates_at_200_steps() {
    assert_eq!(rollout(4), rollout(4));
    assert_ne!(rollout(4), rollout(5));
    let mut env = Pendulum::new(1);
    let mut obs = [0.0; 3];
    env.reset(1, &mut obs).expect("reset");
    let mut out = StepBatch::new(1, 3);
    for t in 1..=200 {
        env.step(&[0.0], &mut out).expect("step");
        assert_eq!(out.truncated[0], t == 200);
        assert!(!out.terminated[0]);
        assert!(out.reward[0] <= 0.0 && out.reward[0] >= -16.3);
    }
    assert_ne!(out.final_obs, out.obs, "auto-reset keeps the final observation apart");
}

/// A SAC agent with 8-unit networks, a one-pendulum env and a trainer over `replay`.
fn tiny_sac_on_pendulum(
    replay: hexapod_rl::ReplayConfig,
) -> (hexapod_rl::Sac, Pendulum, hexapod_rl::OffPolicyTrainer) {
    let cfg = SacConfig {
        replay: replay.clone(),
        actor: ActorArch::Mlp { hidden: vec![8] },
        critic_hidden: vec![8],
        ..SacConfig::default()
    };
    let sac = hexapod_rl::Sac::new(cfg, 3, 1, 1).expect("sac");
    let mut env = Pendulum::new(1);
    let trainer = hexapod_rl::OffPolicyTrainer::new(replay, &mut env, 3).expect("reset");
    (sac, env, trainer)
}

#[test]
fn truncated_transition_stores_final_obs_and_is_not_terminal() {
    use hexapod_rl::ReplayConfig;
    let replay =
        ReplayConfig { buffer_size: 500, batch_size: 8, learning_starts: 10_000, ..ReplayConfig::default() };
    let (mut sac, mut env, mut trainer) = tiny_sac_on_pendulum(replay);
    let mut ends = 0;
    let flow = trainer
        .run(&mut sac, &mut env, 201, &mut |ev| {
            if let hexapod_rl::TrainEvent::EpisodeEnd { len, .. } = ev {
                assert_eq!(len, 200);
                ends += 1;
            }
            std::ops::ControlFlow::Continue(())
        })
        .expect("run");
    assert!(flow.is_continue());
    assert_eq!(ends, 1);
    let rb = &trainer.replay;
    assert_eq!((rb.truncated[199], rb.terminated[199]), (1.0, 0.0));
    // s' of the last step is the pre-reset state, continuous with s; s of step 200 is a reset.
    let (s, s_next, s_reset) =
        (&rb.obs[199 * 3..200 * 3], &rb.next_obs[199 * 3..200 * 3], &rb.obs[200 * 3..201 * 3]);
    let dist = |a: &[f32], b: &[f32]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max);
    assert!(dist(s, s_next) < 1.0, "final observation continues the episode");
    assert_ne!(s_next, s_reset);
    assert_eq!(&rb.next_obs[198 * 3..199 * 3], s);
}

#[test]
fn mirror_stores_each_transition_and_its_reflection() {
    use hexapod_rl::ReplayConfig;
    let replay = ReplayConfig {
        buffer_size: 500,
        batch_size: 8,
        learning_starts: 10_000,
        mirror: true,
        ..Default::default()
    };
    let (mut sac, mut env, mut trainer) = tiny_sac_on_pendulum(replay);
    let flow =
        trainer.run(&mut sac, &mut env, 10, &mut |_| std::ops::ControlFlow::Continue(())).expect("run");
    assert!(flow.is_continue());
    let rb = &trainer.replay;
    assert_eq!((trainer.env_steps, rb.len), (10, 20), "env steps count env transitions only");
    for k in [0, 9] {
        let (a, b) = (2 * k, 2 * k + 1);
        let flip = |v: &[f32]| [v[0], -v[1], -v[2]];
        assert_eq!(flip(&rb.obs[3 * a..3 * a + 3]), rb.obs[3 * b..3 * b + 3]);
        assert_eq!(flip(&rb.next_obs[3 * a..3 * a + 3]), rb.next_obs[3 * b..3 * b + 3]);
        assert_eq!(-rb.act[a], rb.act[b]);
        assert_eq!(rb.rew[a], rb.rew[b]);
    }
}

/// The pendulum without its reflection.
struct Asymmetric(Pendulum);

impl VecEnv for Asymmetric {
    type Error = <Pendulum as VecEnv>::Error;
    fn num_envs(&self) -> usize {
        self.0.num_envs()
    }
    fn obs_dim(&self) -> usize {
        self.0.obs_dim()
    }
    fn act_dim(&self) -> usize {
        self.0.act_dim()
    }
    fn reset(&mut self, seed: u64, obs_out: &mut [f32]) -> Result<(), Self::Error> {
        self.0.reset(seed, obs_out)
    }
    fn step(&mut self, actions: &[f32], out: &mut hexapod_rl::StepBatch) -> Result<(), Self::Error> {
        self.0.step(actions, out)
    }
}

#[test]
fn mirror_without_an_env_reflection_is_a_config_error() {
    use hexapod_rl::{OffPolicyTrainer, ReplayConfig};
    let replay = ReplayConfig { mirror: true, ..Default::default() };
    let e = OffPolicyTrainer::new(replay, &mut Asymmetric(Pendulum::new(1)), 1).expect_err("no mirror");
    assert!(e.to_string().contains("replay.mirror"), "{e}");
    use hexapod_rl::dagger::{DaggerConfig, DaggerTrainer};
    let dagger = DaggerConfig { mirror: true, ..Default::default() };
    let e = DaggerTrainer::new(dagger, &mut Asymmetric(Pendulum::new(1)), 3, 1).expect_err("no mirror");
    assert!(e.to_string().contains("dagger.mirror"), "{e}");
}

#[test]
fn a_policy_warmup_acts_with_the_agents_exploration() {
    use hexapod_rl::{ReplayConfig, Warmup};
    let base =
        ReplayConfig { buffer_size: 500, batch_size: 8, learning_starts: 10_000, ..ReplayConfig::default() };
    let actions = |replay: ReplayConfig| {
        let (mut sac, mut env, mut trainer) = tiny_sac_on_pendulum(replay);
        let flow = trainer.run(&mut sac, &mut env, 30, &mut |_| std::ops::ControlFlow::Continue(()));
        assert!(flow.expect("run").is_continue());
        trainer.replay.act[..30].to_vec()
    };
    let warm = actions(ReplayConfig { warmup: Warmup::Policy, ..base.clone() });
    // The agent acting from step 0 with no update: the same draws from the same seed.
    let acting = actions(ReplayConfig { learning_starts: 0, updates_per_step: 0, ..base.clone() });
    assert_eq!(warm, acting, "the warm-up is the agent's own exploration");
    assert_ne!(warm, actions(base), "uniform warm-up actions are not the agent's");
}
