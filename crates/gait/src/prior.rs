//! Optional gait prior — not in the paper: the policy's action becomes a residual
//! around the scripted tripod gait instead of around the neutral pose (eq. 13 with a moving
//! centre), and the observation carries the gait's phase.
//!
//! Why: with eq. 13 around a fixed pose, SAC finds a gait that reaches the speed but rocks
//! twice as much as the paper's (roll std 0.07 rad against 0.033, docs/experiments/walk.md, EXP-walk-01),
//! while the open-loop tripod gait already walks with 0.025 rad. A trajectory generator plus a
//! learned residual (the "policies modulating trajectory generators" idea) starts from a
//! smooth gait and leaves the policy to correct speed, heading and obstacles. Off by default.

use serde::{Deserialize, Serialize};

use crate::robot::RobotSpec;
use crate::steer::SteerConfig;
use crate::tripod::{TripodGait, TripodParams};
use crate::GaitError;

/// Gait-prior options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GaitPriorConfig {
    /// Centre the action on the tripod gait's joint targets. Default false (the paper).
    pub enabled: bool,
    /// The gait. Default the `fast` preset (stride 0.12 m, period 0.5 s, step 0.025 m,
    /// body 0.09 m, ramp 0.5 s; nominal 0.48 m/s, 0.44 m/s measured on perlin).
    pub gait: TripodParams,
    /// Start each episode's gait at phase 0 or ½ (which tripod lifts first), drawn from the
    /// episode's seed. With it the start states are mirror-symmetric, as `replay.mirror`
    /// assumes (see `hexapod_env::mirror`). Default false: every episode starts at phase 0.
    pub random_start_phase: bool,
    /// Steer the gait with the blind pit reflex of `hexapod_env::reflex` (walk back, turn away, skirt
    /// when the torso tilts), and observe its state (a 6-wide `reflex` slice). Default false.
    pub reflex: bool,
    /// Raise or lower the body so that it rides on the ground estimated from remembered
    /// footholds rather than on its stance tripod's plane (`crate::terrain_follow`). Default false.
    pub terrain_follow: bool,
    /// Largest body lift (either way) terrain following may ask for [m]. Default 0.01.
    pub follow_max_lift: f64,
    /// Learned steering: three action entries that modulate the gait (`crate::steer`). Off by
    /// default.
    pub steer: SteerConfig,
}

impl Default for GaitPriorConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            gait: TripodParams::fast(),
            random_start_phase: false,
            reflex: false,
            terrain_follow: false,
            follow_max_lift: 0.01,
            steer: SteerConfig::default(),
        }
    }
}

/// The runtime prior: time → action centre and phase.
#[derive(Debug, Clone)]
pub struct GaitPrior {
    gait: TripodGait,
}

impl GaitPrior {
    /// The prior of `cfg`, or `None` when disabled. Checks the gait's parameters and that
    /// every target of one cycle is reachable, so a bad gait fails at construction.
    pub fn new(spec: &RobotSpec, cfg: &GaitPriorConfig) -> Result<Option<Self>, GaitError> {
        if !cfg.enabled {
            let keys = [
                (cfg.reflex, "reflex"),
                (cfg.terrain_follow, "terrain_follow"),
                (cfg.steer.enabled, "steer.enabled"),
            ];
            for (on, key) in keys {
                if on {
                    return Err(GaitError(format!(
                        "gait_prior.{key} = true needs gait_prior.enabled = true"
                    )));
                }
            }
            return Ok(None);
        }
        cfg.gait.validate().map_err(|e| GaitError(format!("gait_prior.gait: {e}")))?;
        if !(0.0..=0.03).contains(&cfg.follow_max_lift) {
            return Err(GaitError(format!(
                "gait_prior.follow_max_lift = {} outside [0, 0.03] m",
                cfg.follow_max_lift
            )));
        }
        if cfg.steer.enabled {
            cfg.steer.validate().map_err(GaitError)?;
            if cfg.reflex {
                return Err(GaitError(
                    "gait_prior.steer.enabled and gait_prior.reflex exclude each other: one steers".into(),
                ));
            }
        }
        let prior = Self { gait: TripodGait::new(spec.clone(), cfg.gait.clone()) };
        let t_end = cfg.gait.ramp_time + cfg.gait.period;
        let follow = if cfg.terrain_follow { cfg.follow_max_lift } else { 0.0 };
        let mut cases = vec![([1.0, 1.0], -follow), ([1.0, 1.0], follow)];
        if cfg.steer.enabled {
            cases = cfg.steer.extremes().into_iter().map(|(s, l)| (s, l + l.signum() * follow)).collect();
        }
        for (scale, lift) in cases {
            for phase0 in [0.0, 0.5] {
                for k in 0..=100 {
                    prior.centre_lifted(t_end * k as f64 / 100.0, phase0, scale, lift)?;
                }
            }
        }
        Ok(Some(prior))
    }

    /// Joint targets of the gait at time `t` [s] since the episode started, its cycle started
    /// at phase `phase0`.
    pub fn centre(&self, t: f64, phase0: f64) -> Result<[f64; 18], GaitError> {
        self.centre_steered(t, phase0, [1.0, 1.0])
    }

    /// [`Self::centre`] with the left and right strides scaled by `stride_scale` (the reflex's
    /// steering; [`TripodGait::targets_steered`]).
    pub fn centre_steered(
        &self,
        t: f64,
        phase0: f64,
        stride_scale: [f64; 2],
    ) -> Result<[f64; 18], GaitError> {
        self.centre_lifted(t, phase0, stride_scale, 0.0)
    }

    /// [`Self::centre_steered`] with the body raised by `lift` [m] (terrain following).
    pub fn centre_lifted(
        &self,
        t: f64,
        phase0: f64,
        stride_scale: [f64; 2],
        lift: f64,
    ) -> Result<[f64; 18], GaitError> {
        self.gait
            .targets_lifted(t, phase0, stride_scale, lift)
            .map_err(|e| GaitError(format!("gait_prior: target at t = {t:.3} s unreachable: {e}")))
    }

    /// Which legs stand at `t` (see [`TripodGait::stance`]).
    pub fn stance(&self, t: f64, phase0: f64) -> [bool; 6] {
        self.gait.stance(t, phase0)
    }

    /// Gait phase at `t` as (sin 2πφ, cos 2πφ), φ = t / period + `phase0` mod 1.
    pub fn phase(&self, t: f64, phase0: f64) -> [f64; 2] {
        let phi = (t / self.gait.params().period + phase0).rem_euclid(1.0);
        let (s, c) = (std::f64::consts::TAU * phi).sin_cos();
        [s, c]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn disabled_prior_is_none_and_enabled_one_follows_the_gait() {
        let spec = RobotSpec::jethexa();
        assert!(GaitPrior::new(&spec, &GaitPriorConfig::default()).expect("ok").is_none());
        let cfg = GaitPriorConfig { enabled: true, ..Default::default() };
        let prior = GaitPrior::new(&spec, &cfg).expect("ok").expect("enabled");
        let gait = TripodGait::new(spec, TripodParams::fast());
        assert_eq!(prior.centre(0.73, 0.0).expect("ok"), gait.targets(0.73).expect("ok"));
    }

    #[test]
    fn phase_is_periodic_unit_circle() {
        let cfg = GaitPriorConfig { enabled: true, ..Default::default() };
        let prior = GaitPrior::new(&RobotSpec::jethexa(), &cfg).expect("ok").expect("enabled");
        let [s, c] = prior.phase(0.125, 0.0);
        assert!((s - 1.0).abs() < 1e-12 && c.abs() < 1e-12, "quarter period of 0.5 s");
        let (a, b) = (prior.phase(0.3, 0.0), prior.phase(0.8, 0.0));
        assert!((a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12);
    }

    #[test]
    fn unreachable_gait_is_an_error_naming_the_section() {
        let mut cfg = GaitPriorConfig { enabled: true, ..Default::default() };
        cfg.gait.period = 0.0;
        let e = GaitPrior::new(&RobotSpec::jethexa(), &cfg).expect_err("bad period");
        assert!(e.to_string().contains("gait_prior.gait"), "{e}");
    }
}
