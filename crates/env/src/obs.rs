//! The observation, eq. 12 — proprioception only. Default layout (46 values):
//!
//! | slice | width | content | units / scale |
//! |---|---|---|---|
//! | `orientation` | 4 | torso quaternion (w, x, y, z) relative to the start heading (IMU, yaw zeroed at reset) | – |
//! | `lin_vel` | 3 | torso linear velocity in the torso frame (velocimeter, stand-in for an IMU estimate) | m/s |
//! | `ang_vel` | 3 | torso angular velocity in the torso frame (gyro) | rad/s × `ang_vel_scale` |
//! | `joint_pos` | 18 | joint angles minus the neutral pose (encoders) | rad |
//! | `joint_vel` | 18 | joint angular velocities | rad/s × `joint_vel_scale` |
//! | `prev_action` | 18 | previous action (optional) | [−1, 1] |
//! | `command` | 1 | target speed v_tar (optional) | m/s |
//! | `lin_vel_est` | 3 | leg-odometry velocity estimate, torso frame (optional, `crate::velocity_estimate`) | m/s |
//! | `joint_err` | 18 | joint targets last sent minus the encoders (optional, `joint_error_scale`) | rad × scale |
//! | `gait_phase` | 2 | (sin 2πφ, cos 2πφ) of the gait prior's phase (only with the prior) | – |
//! | `reflex` | 6 | the pit reflex's mode (one-hot: walk, back, turn, skirt), side (±1, 0), heading error (only with `gait_prior.reflex`) | –, rad |
//! | `contacts`, `terrain_scan`, `obstacle` | 6, 15, 4 | privileged state for the critic (only with `privileged`; `crate::privileged`) | –, m, – |
//!
//! With `paper_position` a `position` slice (3, world x/y/z in metres) comes first, as in the
//! paper's public code. Without it nothing in the observation depends on where the robot is.
//! The first three slices (and `command`) feed the actor's micro-network A (torso), the rest
//! micro-network B (legs).

use std::ops::Range;

use rand_distr::{Distribution, StandardNormal};

use crate::config::{NoiseConfig, ObsConfig};

/// One named slice of the observation.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Slice {
    /// Slice name.
    pub name: &'static str,
    /// Index range in the observation.
    pub range: Range<usize>,
    /// Which actor micro-network reads it: "torso" (A) or "legs" (B).
    pub group: &'static str,
}

/// The observation layout of a config.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ObsLayout {
    /// Slices in order.
    pub slices: Vec<Slice>,
    /// Total width.
    pub dim: usize,
}

impl ObsLayout {
    /// Layout for `cfg`; `gait_phase` adds the gait prior's phase, `reflex` the reflex's state;
    /// `act_dim` is the width of `prev_action`.
    pub fn new(cfg: &ObsConfig, gait_phase: bool, reflex: bool, act_dim: usize) -> Self {
        let mut parts: Vec<(&'static str, usize, &'static str)> = Vec::new();
        if cfg.paper_position {
            parts.push(("position", 3, "torso"));
        }
        parts.extend([("orientation", 4, "torso"), ("lin_vel", 3, "torso"), ("ang_vel", 3, "torso")]);
        parts.extend([("joint_pos", 18, "legs"), ("joint_vel", 18, "legs")]);
        if cfg.prev_action {
            parts.push(("prev_action", act_dim, "legs"));
        }
        if cfg.command {
            parts.push(("command", 1, "torso"));
        }
        if cfg.velocity_estimate.enabled {
            parts.push(("lin_vel_est", 3, "torso"));
        }
        if cfg.joint_error_scale.is_some() {
            parts.push(("joint_err", 18, "legs"));
        }
        if gait_phase {
            parts.push(("gait_phase", 2, "legs"));
        }
        if reflex {
            parts.push(("reflex", crate::reflex::REFLEX_OBS, "torso"));
        }
        if cfg.privileged {
            use crate::privileged::{CONTACTS, OBSTACLE, SCAN};
            parts.extend([
                ("contacts", CONTACTS, "privileged"),
                ("terrain_scan", SCAN, "privileged"),
                ("obstacle", OBSTACLE, "privileged"),
            ]);
        }
        let mut slices = Vec::new();
        let mut at = 0;
        for (name, w, group) in parts {
            slices.push(Slice { name, range: at..at + w, group });
            at += w;
        }
        Self { slices, dim: at }
    }

    /// The slice called `name`, if present.
    pub fn get(&self, name: &str) -> Option<&Slice> {
        self.slices.iter().find(|s| s.name == name)
    }

    /// Index ranges of one actor group ("torso" or "legs").
    pub fn group(&self, group: &str) -> Vec<Range<usize>> {
        self.slices.iter().filter(|s| s.group == group).map(|s| s.range.clone()).collect()
    }
}

/// Raw proprioceptive readings of one step (before scaling and noise).
#[derive(Debug, Clone, Copy, Default)]
pub struct Proprio {
    /// Torso world position [m] (only observed with `paper_position`).
    pub position: [f64; 3],
    /// Torso quaternion relative to the start heading.
    pub orientation: [f64; 4],
    /// Torso-frame linear velocity [m/s].
    pub lin_vel: [f64; 3],
    /// Torso-frame angular velocity [rad/s].
    pub ang_vel: [f64; 3],
    /// Joint angles minus neutral [rad].
    pub joint_pos: [f64; 18],
    /// Joint velocities [rad/s].
    pub joint_vel: [f64; 18],
    /// Leg-odometry velocity estimate, torso frame [m/s] (observed with `velocity_estimate`).
    pub lin_vel_est: [f64; 3],
    /// Joint targets last sent minus the encoders' angles [rad] (observed with
    /// `joint_error_scale`): the servos' tracking error.
    pub joint_err: [f64; 18],
}

/// Write the observation of `p` into `out` (length `layout.dim`); `prior` is what the gait
/// prior observes (its phase, then the reflex's state), empty without it.
pub fn write_obs(
    cfg: &ObsConfig,
    layout: &ObsLayout,
    p: &Proprio,
    prev_action: &[f32],
    v_target: f64,
    prior: &[f64],
    out: &mut [f32],
) {
    let mut at = 0;
    let mut put = |vals: &mut dyn Iterator<Item = f64>| {
        for v in vals {
            out[at] = v as f32;
            at += 1;
        }
    };
    if cfg.paper_position {
        put(&mut p.position.iter().copied());
    }
    put(&mut p.orientation.iter().copied());
    put(&mut p.lin_vel.iter().copied());
    put(&mut p.ang_vel.iter().map(|w| w * cfg.ang_vel_scale));
    put(&mut p.joint_pos.iter().copied());
    put(&mut p.joint_vel.iter().map(|w| w * cfg.joint_vel_scale));
    if cfg.prev_action {
        put(&mut prev_action.iter().map(|a| f64::from(*a)));
    }
    if cfg.command {
        put(&mut std::iter::once(v_target));
    }
    if cfg.velocity_estimate.enabled {
        put(&mut p.lin_vel_est.iter().copied());
    }
    if let Some(scale) = cfg.joint_error_scale {
        put(&mut p.joint_err.iter().map(|e| e * scale));
    }
    put(&mut prior.iter().copied());
    debug_assert_eq!(at, layout.dim);
}

/// Add the configured Gaussian sensor noise to `p` (the orientation is renormalised).
pub fn add_noise(n: &NoiseConfig, p: &mut Proprio, rng: &mut rand_chacha::ChaCha8Rng) {
    let mut jitter = |vals: &mut [f64], std: f64| {
        if std > 0.0 {
            for v in vals.iter_mut() {
                let z: f64 = StandardNormal.sample(rng);
                *v += std * z;
            }
        }
    };
    jitter(&mut p.orientation, n.orientation);
    jitter(&mut p.lin_vel, n.lin_vel);
    jitter(&mut p.ang_vel, n.ang_vel);
    jitter(&mut p.joint_pos, n.joint_pos);
    jitter(&mut p.joint_vel, n.joint_vel);
    if n.orientation > 0.0 {
        let norm = p.orientation.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-12);
        p.orientation.iter_mut().for_each(|v| *v /= norm);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_layout_is_46_wide_without_position() {
        let l = ObsLayout::new(&ObsConfig::default(), false, false, 18);
        assert_eq!(l.dim, 46);
        assert!(l.get("position").is_none());
        assert_eq!(l.group("torso"), vec![0..4, 4..7, 7..10]);
        assert_eq!(l.group("legs"), vec![10..28, 28..46]);
    }

    #[test]
    fn optional_slices_extend_the_layout() {
        let cfg = ObsConfig { prev_action: true, command: true, paper_position: true, ..Default::default() };
        let l = ObsLayout::new(&cfg, true, false, 18);
        assert_eq!(l.dim, 3 + 46 + 18 + 1 + 2);
        assert_eq!(l.get("position").map(|s| s.range.clone()), Some(0..3));
        assert_eq!(l.get("gait_phase").map(|s| s.group), Some("legs"));
        let mut cfg = cfg;
        cfg.velocity_estimate.enabled = true;
        let e = ObsLayout::new(&cfg, true, false, 18);
        assert_eq!(e.dim, l.dim + 3);
        assert_eq!(e.get("lin_vel_est").map(|s| (s.range.clone(), s.group)), Some((68..71, "torso")));
        cfg.joint_error_scale = Some(10.0);
        let j = ObsLayout::new(&cfg, true, false, 18);
        assert_eq!(j.get("joint_err").map(|s| (s.range.clone(), s.group)), Some((71..89, "legs")));
        assert_eq!(j.get("gait_phase").map(|s| s.range.start), Some(89), "the gait's phase after it");
    }
}
