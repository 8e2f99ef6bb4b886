//! The control loop's one step, over a loaded policy.

use crate::actor::{Actor, FlatActor};
use crate::load::{load_policy, RuntimeError};
use crate::robot::{Robot, JOINTS};
use crate::servo::ServoMap;
use std::path::Path;

/// A failure inside one control step (a value, so that a 50 Hz loop can decide what to do).
#[derive(Debug, thiserror::Error)]
pub enum StepError<E: std::error::Error + 'static> {
    /// Reading the sensors failed.
    #[error("sensors: {0}")]
    Sense(#[source] E),
    /// Moving the gait by the steering entries failed (nothing was sent).
    #[error("steering: {0}")]
    Steer(#[source] E),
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
/// (allocation-free); a test runs the learner's own forward pass
/// ([`hexapod_rl::ExportedPolicy`]) to compare with `hexapod eval` bit for bit.
pub struct Controller<A: Actor = FlatActor> {
    actor: A,
    servo: ServoMap,
    obs: Vec<f32>,
    action: Vec<f32>,
    centre: [f64; JOINTS],
    targets: [f64; JOINTS],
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
    /// size before the loop starts, then resets its memory so that the first step starts an
    /// episode.
    ///
    /// # Panics
    /// If the actor has fewer actions than [`JOINTS`]: [`load_policy`] refuses such files, so
    /// this is a wrong actor passed by the caller, not a bad file.
    pub fn with_actor(mut actor: A, servo: ServoMap) -> Self {
        assert!(actor.act_dim() >= JOINTS, "an actor of {} actions for {JOINTS} servos", actor.act_dim());
        let (obs, mut action) = (vec![0.0; actor.obs_dim()], vec![0.0; actor.act_dim()]);
        actor.act(&obs, &mut action);
        actor.reset();
        Self { actor, servo, obs, action, centre: [0.0; JOINTS], targets: [0.0; JOINTS] }
    }

    /// Observation width per step.
    pub fn obs_dim(&self) -> usize {
        self.obs.len()
    }

    /// Action width: the servos' residuals, then any steering entries.
    pub fn act_dim(&self) -> usize {
        self.action.len()
    }

    /// Episode start: the actor forgets its memory (a history policy's window of past frames
    /// reads zeros again). The last observation, action and targets stay readable.
    pub fn reset(&mut self) {
        self.actor.reset();
    }

    /// The last observation, action (all `act_dim` entries) and targets (for logging outside
    /// the step).
    pub fn last(&self) -> (&[f32], &[f32], &[f64; JOINTS]) {
        (&self.obs, &self.action, &self.targets)
    }

    /// One control step: sense, act, steer (a policy with steering entries), map, actuate.
    /// Allocates nothing (with [`FlatActor`]).
    pub fn step<R: Robot>(&mut self, robot: &mut R) -> Result<&[f64; JOINTS], StepError<R::Error>> {
        robot.sense(&mut self.obs, &mut self.centre).map_err(StepError::Sense)?;
        if let Some(index) = self.obs.iter().position(|v| !v.is_finite()) {
            return Err(StepError::NonFiniteObservation { index });
        }
        self.actor.act(&self.obs, &mut self.action);
        if let Some(index) = self.action.iter().position(|v| !v.is_finite()) {
            return Err(StepError::NonFiniteAction { index });
        }
        let (residuals, steering) = self.action.split_at(JOINTS);
        if !steering.is_empty() {
            robot.steer(steering, &mut self.centre).map_err(StepError::Steer)?;
        }
        self.servo
            .targets(&self.centre, residuals, &mut self.targets)
            .map_err(|index| StepError::NonFiniteAction { index })?;
        robot.actuate(&self.targets, &self.action).map_err(StepError::Actuate)?;
        Ok(&self.targets)
    }
}
