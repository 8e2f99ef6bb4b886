//! What a step returns: the Gymnasium-style result and the measurements behind it.

use serde::Serialize;

use crate::reward::RewardTerms;

/// What one step measured (for logging and evaluation; never observed by the policy).
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct StepInfo {
    /// Every reward term, raw and weighted.
    pub terms: RewardTerms,
    /// Time since the episode started [s].
    pub t: f64,
    /// Torso velocity along the start heading [m/s].
    pub forward_speed: f64,
    /// Torso world position [m].
    pub pos: [f64; 3],
    /// Torso roll, pitch, yaw [rad].
    pub rpy: [f64; 3],
    /// Terrain height under the torso [m].
    pub ground_z: f64,
    /// Torso vertical acceleration in the world [m/s²] (accelerometer, gravity removed).
    pub vert_acc: f64,
    /// Foot world (x, y) [m], leg order.
    pub feet_xy: [[f64; 2]; 6],
    /// Joint angles [rad].
    pub joints: [f64; 18],
    /// The robot fell (height, tilt or torso contact).
    pub fell: bool,
    /// The torso or a foot is inside a pit's rim (ground truth; false without a pit).
    pub in_pit: bool,
    /// The physics diverged (MuJoCo warning or non-finite state).
    pub diverged: bool,
}

/// Result of a step whose observation went into a caller's buffer.
#[derive(Debug, Clone, Copy)]
pub struct StepResult {
    /// Reward (the sum of `info.terms`' weighted terms).
    pub reward: f64,
    /// Terminal state: fall or divergence (no bootstrap).
    pub terminated: bool,
    /// Time limit reached (bootstrap).
    pub truncated: bool,
    /// Measurements.
    pub info: StepInfo,
}

/// Gymnasium-style step result with an owned observation.
#[derive(Debug, Clone)]
pub struct Step {
    /// Observation after the step.
    pub obs: Vec<f32>,
    /// Reward.
    pub reward: f64,
    /// Terminal state.
    pub terminated: bool,
    /// Time limit reached.
    pub truncated: bool,
    /// Measurements.
    pub info: StepInfo,
}
