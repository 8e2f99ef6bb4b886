//! Seed sweep of the SAC and TD3 pendulum tests (slow; `cargo test --release -- --ignored`).

mod common;
use common::*;
use hexapod_rl::{Sac, SacConfig, Td3, Td3Config};

#[test]
#[ignore]
fn sac_and_td3_pass_on_other_seeds() {
    for seed in [1u64, 2, 3] {
        let cfg = SacConfig {
            replay: pendulum_replay(1000),
            lr: 1e-3,
            actor: small_actor(),
            critic_hidden: vec![64, 64],
            seed,
            ..SacConfig::default()
        };
        let sac = train_and_eval(&mut Sac::new(cfg.clone(), 3, 1, 1).expect("sac"), cfg.replay, 12_000, seed);
        let cfg = Td3Config {
            replay: pendulum_replay(1000),
            lr: 1e-3,
            actor: small_actor(),
            critic_hidden: vec![64, 64],
            seed,
            ..Td3Config::default()
        };
        let td3 = train_and_eval(&mut Td3::new(cfg.clone(), 3, 1, 1).expect("td3"), cfg.replay, 12_000, seed);
        eprintln!("seed {seed}: SAC {sac:.0}, TD3 {td3:.0}");
        assert!(sac > -250.0 && td3 > -250.0, "seed {seed}: SAC {sac}, TD3 {td3}");
    }
}
