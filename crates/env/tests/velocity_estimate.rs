//! The leg-odometry estimate tracks the true torso velocity along whole episodes of the tripod
//! prior, nominal and under the `deploy` randomisation, and is deterministic.

use hexapod_env::randomize::RandomizeConfig;
use hexapod_env::velocity_check::velocity_error;
use hexapod_env::EnvConfig;

mod common;

/// The blind recipe's env (brisk tripod prior with steering), on bare perlin ground.
fn env_config() -> EnvConfig {
    common::blind_walk_config()
}

#[test]
fn the_estimate_tracks_the_true_velocity() {
    // Measured with `hexapod bench velocity --episodes 5`: forward RMSE 0.084 m/s, 1-s means
    // 0.047 m/s, bias −0.046 m/s against an RMS speed of 0.437 m/s. With the gait schedule's
    // stance set instead of the lower tripod the RMSE was 0.33 m/s: these bounds catch that.
    let mut cfg = env_config();
    for randomize in [RandomizeConfig::default(), RandomizeConfig::deploy()] {
        cfg.randomize = randomize;
        let e = velocity_error(&cfg, 2, 7).expect("episodes");
        assert!(e.steps > 500, "{e:?}");
        assert!(e.rms_truth[0] > 0.3, "the gait walks: {e:?}");
        assert!(e.rmse[0] < 0.3 * e.rms_truth[0], "forward RMSE: {e:?}");
        assert!(e.rmse_1s_mean[0] < 0.2 * e.rms_truth[0], "1-s means: {e:?}");
        assert!(e.bias[0].abs() < 0.1 && e.bias[1].abs() < 0.05, "bias: {e:?}");
    }
}

#[test]
fn the_estimate_is_deterministic_and_off_by_default() {
    let cfg = env_config();
    assert!(!cfg.obs.velocity_estimate.enabled, "opt-in: policies without the slice keep their layout");
    let a = velocity_error(&cfg, 1, 3).expect("episode");
    let b = velocity_error(&cfg, 1, 3).expect("episode");
    assert_eq!(a, b);
}
