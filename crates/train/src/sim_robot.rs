//! The simulator as a [`Robot`]: the runtime's control loop driving a [`HexapodEnv`], so that a
//! simulated episode tests the loop the hardware runs.
//!
//! `sense` hands over the environment's observation and its action centre; `steer` (a policy
//! with steering entries) hands over the centre those entries move the gait to, the one the
//! environment's step maps the residuals about; `actuate` checks that the runtime's servo
//! targets are exactly the environment's own mapping of the same action, then steps the
//! environment with that action.

use crate::evaluate::trace_row;
use hexapod_env::{EnvError, HexapodEnv};
use hexapod_eval::TraceRow;
use hexapod_runtime::{Body, Feet, Robot, JOINTS};
use hexapod_sim::robot::RobotSpec;

/// A simulator failure seen by the runtime.
#[derive(Debug, thiserror::Error)]
pub enum SimRobotError {
    /// The environment refused the step.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// The runtime's target differs from the environment's mapping of the same action.
    #[error("joint {joint}: runtime target {runtime} rad, environment target {env} rad")]
    TargetMismatch {
        /// Joint index.
        joint: usize,
        /// Runtime's target.
        runtime: f64,
        /// Environment's target.
        env: f64,
    },
    /// The episode already ended.
    #[error("the episode ended; reset first")]
    Ended,
}

/// A reset environment driven through the [`Robot`] trait; records the trace of its steps.
pub struct SimRobot<'a> {
    env: &'a mut HexapodEnv,
    obs: Vec<f32>,
    ranges: [[f64; 2]; JOINTS],
    /// One row per step, as `hexapod eval` records them.
    pub rows: Vec<TraceRow>,
    /// Whether the episode ended (terminated, truncated).
    pub done: Option<(bool, bool)>,
}

impl<'a> SimRobot<'a> {
    /// Resets `env` with `seed`.
    pub fn new(env: &'a mut HexapodEnv, seed: u64) -> Result<Self, EnvError> {
        let obs = env.reset(seed)?;
        let spec = RobotSpec::jethexa();
        let ranges = std::array::from_fn(|j| [spec.ranges[j % 3].lo, spec.ranges[j % 3].hi]);
        Ok(Self { env, obs, ranges, rows: Vec::new(), done: None })
    }
}

impl Robot for SimRobot<'_> {
    type Error = SimRobotError;

    fn joint_ranges(&self) -> [[f64; 2]; JOINTS] {
        self.ranges
    }

    fn sense(&mut self, obs: &mut [f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        obs.copy_from_slice(&self.obs);
        *centre = self.env.action_centre()?;
        Ok(())
    }

    fn steer(&mut self, steering: &[f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        *centre = self.env.action_centre_for(steering)?;
        Ok(())
    }

    fn actuate(&mut self, targets: &[f64; JOINTS], action: &[f32]) -> Result<(), Self::Error> {
        if self.done.is_some() {
            return Err(SimRobotError::Ended);
        }
        let (residuals, steering) = action.split_at(JOINTS.min(action.len()));
        let centre = self.env.action_centre_for(steering)?;
        let want = self.env.action_map().targets_about(&centre, residuals)?;
        if let Some(joint) = (0..JOINTS).find(|&j| want[j].to_bits() != targets[j].to_bits()) {
            return Err(SimRobotError::TargetMismatch { joint, runtime: targets[joint], env: want[joint] });
        }
        let s = self.env.step_into(action, &mut self.obs)?;
        self.rows.push(trace_row(&s.info));
        if s.terminated || s.truncated {
            self.done = Some((s.terminated, s.truncated));
        }
        Ok(())
    }
}

/// A reset environment as a bare [`Body`]: sensors and servos only, the gait left to a
/// [`hexapod_runtime::GaitRobot`] over it. `read` hands over the environment's observation
/// (its `gait_phase` columns included, which the gait overwrites) and the feet the simulator
/// knows; `send` checks the targets against the environment's own mapping of the same action,
/// as [`SimRobot::actuate`] does, then steps.
pub struct SimBody<'a> {
    robot: SimRobot<'a>,
    /// The observation each `read` handed over, before the gait wrote its phase.
    pub read_obs: Vec<Vec<f32>>,
}

impl<'a> SimBody<'a> {
    /// Resets `env` with `seed`; returns the body and the episode's gait start phase (0 or ½).
    pub fn new(env: &'a mut HexapodEnv, seed: u64) -> Result<(Self, f64), EnvError> {
        let robot = SimRobot::new(env, seed)?;
        let phase0 = robot.env.gait_clock().map_or(0.0, |c| c.1);
        Ok((Self { robot, read_obs: Vec::new() }, phase0))
    }

    /// The steps recorded so far and whether the episode ended (terminated, truncated).
    pub fn trace(&self) -> (&[TraceRow], Option<(bool, bool)>) {
        (&self.robot.rows, self.robot.done)
    }
}

impl Body for SimBody<'_> {
    type Error = SimRobotError;

    fn joint_ranges(&self) -> [[f64; 2]; JOINTS] {
        self.robot.ranges
    }

    fn read(&mut self, obs: &mut [f32]) -> Result<Option<Feet>, Self::Error> {
        obs.copy_from_slice(&self.robot.obs);
        self.read_obs.push(self.robot.obs.clone());
        Ok(Some(self.robot.env.feet()))
    }

    fn send(&mut self, targets: &[f64; JOINTS], action: &[f32]) -> Result<(), Self::Error> {
        self.robot.actuate(targets, action)
    }
}
