//! The gait prior on the robot's side: a [`Robot`] built from a bare [`Body`] (sensors and
//! servos) and the policy's own gait settings, so that a hardware driver does not write the
//! gait, the steering filter or terrain following itself.
//!
//! [`GaitRobot`] reads `extra.env.gait_prior` and `extra.env.control_hz` from the policy file
//! and runs them with [`GaitDriver`], the code the environment runs. Per control step it
//! 1. (`sense`) ticks the gait's clock for the period just ended, with the footholds the body
//!    reports (terrain following), reads the body's observation, writes the gait phase into
//!    its `gait_phase` columns and hands over the gait's centre;
//! 2. (`steer`) moves the steering filter by the action's entries and hands over the moved
//!    centre;
//! 3. (`actuate`) sends the targets.

use crate::load::{metadata, RuntimeError};
use crate::robot::{Robot, JOINTS};
use hexapod_gait::{Feet, GaitDriver, GaitPriorConfig, RobotSpec};
use hexapod_rl::ExportedPolicy;
use std::ops::Range;
use std::path::Path;

/// The robot's hardware under a [`GaitRobot`]: sensors and servos, no gait.
pub trait Body {
    /// A sensor or actuator failure.
    type Error: std::error::Error + 'static;

    /// Joint ranges `[lo, hi]` [rad], leg-major.
    fn joint_ranges(&self) -> [[f64; 2]; JOINTS];

    /// Reads the sensors into `obs` (the policy's layout, scaled as the env scales it; the
    /// `gait_phase` columns are overwritten by the gait) and returns where the feet and torso
    /// stand now in the leg odometry's frame, if the body estimates it. Without footholds a
    /// terrain-following gait keeps its last lift.
    fn read(&mut self, obs: &mut [f32]) -> Result<Option<Feet>, Self::Error>;

    /// Sends the servo targets [rad]; `action` is the policy output they came from.
    fn send(&mut self, targets: &[f64; JOINTS], action: &[f32]) -> Result<(), Self::Error>;
}

/// A [`Body`] driven with the gait prior its policy was trained on.
pub struct GaitRobot<B> {
    body: B,
    gait: GaitDriver,
    phase_cols: Range<usize>,
    /// Targets were sent since the last `sense`: a control period has passed.
    sent: bool,
}

/// The gait settings, control period and phase columns a policy file records.
fn gait_of(policy: &ExportedPolicy, path: &Path) -> Result<(GaitDriver, Range<usize>), RuntimeError> {
    let env = &policy.meta.extra["env"];
    let cfg: GaitPriorConfig = serde_json::from_value(env["gait_prior"].clone())
        .map_err(|e| metadata(path, format!("`extra.env.gait_prior`: {e}")))?;
    let hz = policy.meta.extra["control_hz"]
        .as_f64()
        .filter(|v| v.is_finite() && *v > 0.0)
        .ok_or_else(|| metadata(path, "no positive `extra.control_hz`".into()))?;
    let gait = GaitDriver::new(&RobotSpec::jethexa(), &cfg, 1.0 / hz)
        .map_err(|e| metadata(path, format!("`extra.env.gait_prior`: {e}")))?
        .ok_or_else(|| metadata(path, "`extra.env.gait_prior.enabled` is false: no gait to run".into()))?;
    let slices = policy.meta.extra["obs_layout"]["slices"].as_array().cloned().unwrap_or_default();
    let phase = slices.iter().find(|s| s["name"] == "gait_phase").map(|s| &s["range"]);
    let col = |k: &str| phase.and_then(|r| r[k].as_u64()).map(|v| v as usize);
    let cols = match (col("start"), col("end")) {
        (Some(a), Some(b)) if b == a + 2 && b <= policy.meta.obs_dim => a..b,
        _ => return Err(metadata(path, "`extra.obs_layout` has no 2-wide `gait_phase` slice".into())),
    };
    Ok((gait, cols))
}

impl<B: Body> GaitRobot<B> {
    /// The gait of the policy file `path` (already loaded as `policy`) over `body`, at the start
    /// of an episode with phase 0.
    pub fn new(body: B, policy: &ExportedPolicy, path: &Path) -> Result<Self, RuntimeError> {
        let (gait, phase_cols) = gait_of(policy, path)?;
        Ok(Self { body, gait, phase_cols, sent: false })
    }

    /// Episode start: the gait's cycle at phase `phase0` (0 or ½, both trained on with
    /// `gait_prior.random_start_phase`); reset the controller's memory with it.
    pub fn reset(&mut self, phase0: f64) {
        self.gait.reset(phase0);
        self.sent = false;
    }

    /// The pose to settle in before the first step (the gait at t = 0).
    pub fn start_pose(&self) -> Result<[f64; JOINTS], hexapod_gait::GaitError> {
        self.gait.start_pose()
    }

    /// The gait's state.
    pub fn gait(&self) -> &GaitDriver {
        &self.gait
    }

    /// The body.
    pub fn body(&self) -> &B {
        &self.body
    }

    /// The body, mutably.
    pub fn body_mut(&mut self) -> &mut B {
        &mut self.body
    }
}

/// A failure of a [`GaitRobot`]: the body's, or a gait target out of reach.
#[derive(Debug, thiserror::Error)]
pub enum GaitRobotError<E: std::error::Error + 'static> {
    /// The body failed.
    #[error(transparent)]
    Body(E),
    /// The gait asked for an unreachable target.
    #[error(transparent)]
    Gait(#[from] hexapod_gait::GaitError),
}

impl<B: Body> Robot for GaitRobot<B> {
    type Error = GaitRobotError<B::Error>;

    fn joint_ranges(&self) -> [[f64; 2]; JOINTS] {
        self.body.joint_ranges()
    }

    fn sense(&mut self, obs: &mut [f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        let feet = self.body.read(obs).map_err(GaitRobotError::Body)?;
        if std::mem::take(&mut self.sent) {
            self.gait.advance(feet.as_ref());
        }
        let phase = self.gait.phase();
        if let Some(cols) = obs.get_mut(self.phase_cols.clone()) {
            cols[0] = phase[0] as f32;
            cols[1] = phase[1] as f32;
        }
        *centre = self.gait.centre()?;
        Ok(())
    }

    fn steer(&mut self, steering: &[f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        self.gait.steer(steering);
        *centre = self.gait.centre()?;
        Ok(())
    }

    fn actuate(&mut self, targets: &[f64; JOINTS], action: &[f32]) -> Result<(), Self::Error> {
        self.body.send(targets, action).map_err(GaitRobotError::Body)?;
        self.sent = true;
        Ok(())
    }
}
