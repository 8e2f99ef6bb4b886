//! The control loop's one step, over a loaded policy.

use crate::actor::{Actor, FlatActor};
use crate::robot::{Robot, JOINTS};
use crate::servo::ServoMap;
use hexapod_rl::checkpoint::CheckpointError;
use hexapod_rl::ExportedPolicy;
use std::path::Path;

/// Loading failure.
#[derive(Debug, thiserror::Error)]
pub enum RuntimeError {
    /// The policy file did not load (a missing or wrong checksum included).
    #[error(transparent)]
    Policy(#[from] CheckpointError),
    /// The policy's metadata lacks what the runtime needs.
    #[error("{path}: policy metadata: {reason}")]
    Metadata {
        /// File.
        path: String,
        /// What is missing.
        reason: String,
    },
}

/// A failure inside one control step (a value, so that a 50 Hz loop can decide what to do).
#[derive(Debug, thiserror::Error)]
pub enum StepError<E: std::error::Error + 'static> {
    /// Reading the sensors failed.
    #[error("sensors: {0}")]
    Sense(#[source] E),
    /// Sending the targets failed.
    #[error("servos: {0}")]
    Actuate(#[source] E),
    /// The observation holds a non-finite value.
    #[error("observation value {index} is not finite")]
    NonFiniteObservation {
        /// Index in the observation.
        index: usize,
    },
    /// The policy produced a non-finite action (nothing was sent).
    #[error("action value {index} is not finite; no targets sent")]
    NonFiniteAction {
        /// Index in the action.
        index: usize,
    },
}

/// A policy with its buffers, ready to run steps. The robot's actor is [`FlatActor`]
/// (allocation-free); a test runs the learner's own forward pass ([`ExportedPolicy`]) to
/// compare with `hexapod eval` bit for bit.
pub struct Controller<A: Actor = FlatActor> {
    actor: A,
    servo: ServoMap,
    obs: Vec<f32>,
    action: Vec<f32>,
    centre: [f64; JOINTS],
    targets: [f64; JOINTS],
}

fn kind_scales(policy: &ExportedPolicy, path: &Path) -> Result<[f64; 3], RuntimeError> {
    let a = &policy.meta.extra["env"]["action"];
    let mut s = [0.0; 3];
    for (k, key) in ["coxa_scale", "femur_scale", "tibia_scale"].iter().enumerate() {
        s[k] =
            a[key].as_f64().filter(|v| v.is_finite() && *v >= 0.0).ok_or_else(|| RuntimeError::Metadata {
                path: path.display().to_string(),
                reason: format!("no finite `extra.env.action.{key}`"),
            })?;
    }
    Ok(s)
}

/// Loads a policy file (checksum verified) and its servo mapping for a robot with `ranges` [rad].
pub fn load_policy(
    path: &Path,
    ranges: [[f64; 2]; JOINTS],
) -> Result<(ExportedPolicy, ServoMap), RuntimeError> {
    let policy = ExportedPolicy::load(path)?;
    if policy.meta.act_dim != JOINTS {
        return Err(RuntimeError::Metadata {
            path: path.display().to_string(),
            reason: format!("act_dim {} (the robot has {JOINTS} servos)", policy.meta.act_dim),
        });
    }
    let servo = ServoMap::new(kind_scales(&policy, path)?, ranges);
    Ok((policy, servo))
}

impl Controller<FlatActor> {
    /// Loads a policy file (checksum verified) for a robot with `ranges` [rad].
    pub fn load(path: &Path, ranges: [[f64; 2]; JOINTS]) -> Result<Self, RuntimeError> {
        let (policy, servo) = load_policy(path, ranges)?;
        Ok(Self::with_actor(FlatActor::new(&policy), servo))
    }
}

impl<A: Actor> Controller<A> {
    /// Wraps an actor; runs it once on a zero observation so that every buffer has its final
    /// size before the loop starts.
    pub fn with_actor(mut actor: A, servo: ServoMap) -> Self {
        let (obs, mut action) = (vec![0.0; actor.obs_dim()], vec![0.0; JOINTS]);
        actor.act(&obs, &mut action);
        Self { actor, servo, obs, action, centre: [0.0; JOINTS], targets: [0.0; JOINTS] }
    }

    /// Observation width.
    pub fn obs_dim(&self) -> usize {
        self.obs.len()
    }

    /// The last observation, action and targets (for logging outside the step).
    pub fn last(&self) -> (&[f32], &[f32], &[f64; JOINTS]) {
        (&self.obs, &self.action, &self.targets)
    }

    /// One control step: sense, act, map, actuate. Allocates nothing.
    pub fn step<R: Robot>(&mut self, robot: &mut R) -> Result<&[f64; JOINTS], StepError<R::Error>> {
        robot.sense(&mut self.obs, &mut self.centre).map_err(StepError::Sense)?;
        if let Some(index) = self.obs.iter().position(|v| !v.is_finite()) {
            return Err(StepError::NonFiniteObservation { index });
        }
        self.actor.act(&self.obs, &mut self.action);
        self.servo
            .targets(&self.centre, &self.action, &mut self.targets)
            .map_err(|index| StepError::NonFiniteAction { index })?;
        robot.actuate(&self.targets, &self.action).map_err(StepError::Actuate)?;
        Ok(&self.targets)
    }
}
