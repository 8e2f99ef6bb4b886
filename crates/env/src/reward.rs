//! Reward terms: one pure function per term, a typed weights struct, and the per-term record
//! that `info` carries and the logger writes as `reward/<name>`.
//!
//! Paper terms (v_tar = 0.4 m/s):
//! - speed, eq. 15: r_v = 1/(|v − v_tar| + 1) − 1/(v_tar + 1)
//! - heading, eq. 16: r_θ = √2·arccos(q_w), q the torso rotation relative to the start heading
//! - walk total, eq. 14: r_t = λ1·r_v − λ2·r_θ
//! - obstacle, eq. 17: r_e = (4·pitch)² + (3·roll)²
//! - avoid total, eq. 18: r'_t = r_t − r_e
//!
//! Extra shaping terms (action rate, mechanical power, vertical velocity, the rate of the torso's
//! height above the ground, lateral velocity, standing still, standing still before anything is
//! felt, a pit's rim, a veer before anything is felt, a one-off termination penalty) exist for
//! experiments; their weights default to zero, so the default reward is the paper's.

use serde::{Deserialize, Serialize};

/// Weights of the reward terms. A weight of 0 turns its term off.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RewardWeights {
    /// λ1 on the speed reward r_v (eq. 14). The paper gives no value; default 10, the
    /// paper's public code.
    pub speed: f64,
    /// λ2 on the heading penalty r_θ (eq. 14). Default 0.7, the paper's public code.
    pub heading: f64,
    /// Weight on the obstacle penalty r_e (eq. 18 uses 1). `None` → the task decides: 1 on
    /// the avoid tasks (eq. 18), 0 on walk (eq. 14).
    pub obstacle: Option<f64>,
    /// Weight on Σ(aₜ − aₜ₋₁)² [per step]. Default 0.
    pub action_rate: f64,
    /// Weight on mechanical power Σ|τ·q̇| [1/W]. Default 0.
    pub power: f64,
    /// Weight on the torso's vertical velocity squared [s²/m²]. Default 0.
    pub vertical_velocity: f64,
    /// Weight on the squared rate of change of the torso's height above the ground under it
    /// [s²/m²]. Default 0. The evaluator's vertical std is the spread of that height; v_z² alone
    /// also punishes following the terrain's slopes. The reward reads the true ground height
    /// (privileged, like every reward term); the policy does not observe it.
    pub height_rate: f64,
    /// Weight on the squared torso velocity across the start heading [s²/m²]. Default 0.
    /// Eq. 15 rewards only the forward component and eq. 16 only the yaw, so nothing in the
    /// paper's reward stops the robot from crabbing sideways (lateral drift is a walk target).
    pub lateral_velocity: f64,
    /// Penalty on the step that ends the episode as terminated (fall, pit entry, divergence)
    /// [per episode]. Default 0 (the paper). Without it a terminal state is worth 0, so a detour
    /// whose steps score below 0 (no forward speed, a heading penalty) is worse than falling in.
    pub termination: f64,
    /// Weight on standing still, max(0, 1 − |v_h|/v_tar) with v_h the torso's horizontal speed in
    /// any direction [per step]. Default 0. With a goal reward, stopping in front of a pit costs
    /// only the missing progress while a steep detour also pays the heading and lateral terms,
    /// so a stop is the safer optimum; this term charges the stop itself.
    pub stall: f64,
    /// Weight on the approach to a pit's rim [per step]: the deepest a sole stands in a pit's
    /// approach ring, 0 at its outer edge to 1 at the rim. Default 0. The one-off `termination`
    /// charges only the first foot over the rim; this term charges every step spent sliding
    /// towards it, from the first cue the body can feel (the ground falling away), so that
    /// turning out of the ring pays at once.
    pub rim: f64,
    /// Weight on the squared torso velocity across the direction eq. 15 pays (the start heading
    /// with `forward`, the goal's bearing with `goal` and `detour`) while no felt obstacle would
    /// deflect the detour reference [s²/m²] (0 with `horizontal`).
    /// Default 0. A blind actor cannot tell bare ground from the approach to an obstacle, so a
    /// veer before anything is felt clears some obstacles at little cost under the small
    /// `lateral_velocity` weight a detour needs; this term charges that veer and leaves the
    /// detour itself free.
    pub drift: f64,
    /// Weight on standing still, max(0, 1 − |v_h|/v_tar) as `stall`, while no felt obstacle
    /// would deflect the detour reference [per step] (0 with `velocity = "horizontal"`).
    /// Default 0. Added to `stall` before anything is felt and not after, so a slow walk on
    /// ground that has given no cue costs more than slowing down in front of a felt pit.
    pub cruise: f64,
}

impl Default for RewardWeights {
    fn default() -> Self {
        Self {
            speed: 10.0,
            heading: 0.7,
            obstacle: None,
            action_rate: 0.0,
            power: 0.0,
            vertical_velocity: 0.0,
            height_rate: 0.0,
            lateral_velocity: 0.0,
            termination: 0.0,
            stall: 0.0,
            rim: 0.0,
            drift: 0.0,
            cruise: 0.0,
        }
    }
}

/// Speed reward r_v, eq. 15: 1 − 1/(v_tar+1) at v = v_tar, 0 at v = 0, negative beyond 2·v_tar.
pub fn speed_reward(v: f64, v_target: f64) -> f64 {
    1.0 / ((v - v_target).abs() + 1.0) - 1.0 / (v_target + 1.0)
}

/// Heading penalty r_θ, eq. 16: √2·arccos(q_w) of the rotation relative to the start
/// heading. q and −q are the same rotation, so |q_w| is used (range [0, √2·π/2]).
pub fn heading_penalty(q_w: f64) -> f64 {
    std::f64::consts::SQRT_2 * q_w.abs().min(1.0).acos()
}

/// Walk reward r_t, eq. 14: λ1·r_v − λ2·r_θ.
pub fn walk_reward(lambda1: f64, r_v: f64, lambda2: f64, r_theta: f64) -> f64 {
    lambda1 * r_v - lambda2 * r_theta
}

/// Obstacle penalty r_e, eq. 17: (4·pitch)² + (3·roll)² [rad²].
pub fn obstacle_penalty(roll: f64, pitch: f64) -> f64 {
    (4.0 * pitch).powi(2) + (3.0 * roll).powi(2)
}

/// Avoid reward r'_t, eq. 18: r_t − r_e.
pub fn avoid_reward(r_t: f64, r_e: f64) -> f64 {
    r_t - r_e
}

/// Action-rate penalty Σ(aₜ − aₜ₋₁)² over normalised actions.
pub fn action_rate_penalty(a: &[f32], prev: &[f32]) -> f64 {
    a.iter().zip(prev).map(|(x, y)| f64::from(x - y).powi(2)).sum()
}

/// Mechanical power Σ|τ·q̇| [W].
pub fn power_penalty(torque: &[f64], qvel: &[f64]) -> f64 {
    torque.iter().zip(qvel).map(|(t, v)| (t * v).abs()).sum()
}

/// Vertical-velocity penalty v_z² [m²/s²].
pub fn vertical_velocity_penalty(vz: f64) -> f64 {
    vz * vz
}

/// Height-rate penalty ḣ² [m²/s²], h the torso's height above the ground under it.
pub fn height_rate_penalty(h_rate: f64) -> f64 {
    h_rate * h_rate
}

/// Lateral-velocity penalty v_lat² [m²/s²], v_lat the velocity across the start heading.
pub fn lateral_velocity_penalty(v_lat: f64) -> f64 {
    v_lat * v_lat
}

/// Stall penalty max(0, 1 − v_h/v_tar): 1 at rest, 0 at or above the target speed in any direction.
pub fn stall_penalty(v_horizontal: f64, v_target: f64) -> f64 {
    (1.0 - v_horizontal.abs() / v_target).max(0.0)
}

/// Rim proximity of one point at distance `d` [m] from a pit's centre: 0 at or beyond the outer
/// edge of the approach ring (`outer_radius` [m]), rising linearly to 1 at the rim (`rim_radius`
/// [m]) and staying 1 inside it.
pub fn rim_proximity(d: f64, rim_radius: f64, outer_radius: f64) -> f64 {
    let width = outer_radius - rim_radius;
    if width <= 0.0 {
        return f64::from(u8::from(d < rim_radius));
    }
    ((outer_radius - d) / width).clamp(0.0, 1.0)
}

/// Drift penalty v_d² [m²/s²], v_d the velocity across the goal's bearing while nothing felt
/// deflects the detour reference (0 once something does).
pub fn drift_penalty(v_drift: f64) -> f64 {
    v_drift * v_drift
}

/// Cruise penalty: [`stall_penalty`] while `cruising` (no felt obstacle deflects the detour
/// reference), else 0.
pub fn cruise_penalty(v_horizontal: f64, v_target: f64, cruising: bool) -> f64 {
    if cruising {
        stall_penalty(v_horizontal, v_target)
    } else {
        0.0
    }
}

/// Termination penalty: 1 on the step that ends the episode as terminated, else 0.
pub fn termination_penalty(terminated: bool) -> f64 {
    f64::from(u8::from(terminated))
}

/// The measurements the reward is computed from (one control step).
#[derive(Debug, Clone, Copy, Default)]
pub struct RewardInputs<'a> {
    /// Velocity v of eq. 15 [m/s] (see `VelocityMode`).
    pub v: f64,
    /// Target speed v_tar [m/s].
    pub v_target: f64,
    /// q_w of the torso rotation relative to the start heading.
    pub q_w: f64,
    /// Torso roll [rad].
    pub roll: f64,
    /// Torso pitch [rad].
    pub pitch: f64,
    /// Torso vertical velocity [m/s].
    pub vz: f64,
    /// Rate of the torso's height above the ground under it over the last control period [m/s].
    pub h_rate: f64,
    /// Torso horizontal velocity across the start heading [m/s].
    pub v_lat: f64,
    /// Torso horizontal speed in any direction [m/s].
    pub v_horizontal: f64,
    /// The largest [`rim_proximity`] of any sole to any pit (0 without pits).
    pub rim: f64,
    /// Torso velocity across the direction eq. 15 pays while no felt obstacle deflects the
    /// detour reference, else 0 [m/s] (0 with `velocity = "horizontal"`).
    pub v_drift: f64,
    /// No felt obstacle deflects the detour reference (false with `velocity = "horizontal"`).
    pub cruising: bool,
    /// This step's normalised action.
    pub action: &'a [f32],
    /// Previous step's normalised action.
    pub prev_action: &'a [f32],
    /// Actuator torques [N·m].
    pub torque: &'a [f64],
    /// Joint velocities [rad/s].
    pub qvel: &'a [f64],
    /// This step ends the episode as terminated.
    pub terminated: bool,
}

/// Every term, raw and weighted, and the total (= sum of the weighted terms).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct RewardTerms {
    /// r_v (eq. 15).
    pub speed_raw: f64,
    /// r_θ (eq. 16).
    pub heading_raw: f64,
    /// r_e (eq. 17).
    pub obstacle_raw: f64,
    /// Σ(Δa)².
    pub action_rate_raw: f64,
    /// Σ|τ·q̇| [W].
    pub power_raw: f64,
    /// v_z² [m²/s²].
    pub vertical_velocity_raw: f64,
    /// ḣ² [m²/s²].
    pub height_rate_raw: f64,
    /// v_lat² [m²/s²].
    pub lateral_velocity_raw: f64,
    /// 1 on the terminating step.
    pub termination_raw: f64,
    /// max(0, 1 − v_h/v_tar).
    pub stall_raw: f64,
    /// Largest rim proximity of a sole, 0–1.
    pub rim_raw: f64,
    /// v_d² [m²/s²].
    pub drift_raw: f64,
    /// max(0, 1 − v_h/v_tar) while cruising, else 0.
    pub cruise_raw: f64,
    /// +λ1·r_v.
    pub speed: f64,
    /// −λ2·r_θ.
    pub heading: f64,
    /// −w_e·r_e.
    pub obstacle: f64,
    /// −w·Σ(Δa)².
    pub action_rate: f64,
    /// −w·power.
    pub power: f64,
    /// −w·v_z².
    pub vertical_velocity: f64,
    /// −w·ḣ².
    pub height_rate: f64,
    /// −w·v_lat².
    pub lateral_velocity: f64,
    /// −w·[terminated].
    pub termination: f64,
    /// −w·max(0, 1 − v_h/v_tar).
    pub stall: f64,
    /// −w·rim proximity.
    pub rim: f64,
    /// −w·v_d².
    pub drift: f64,
    /// −w·cruise_raw.
    pub cruise: f64,
    /// Sum of the weighted terms.
    pub total: f64,
}

impl RewardTerms {
    /// Number of weighted terms.
    pub const N: usize = 13;

    /// Named weighted terms, for logging as `reward/<name>`.
    pub fn named(&self) -> [(&'static str, f64); Self::N] {
        [
            ("speed", self.speed),
            ("heading", self.heading),
            ("obstacle", self.obstacle),
            ("action_rate", self.action_rate),
            ("power", self.power),
            ("vertical_velocity", self.vertical_velocity),
            ("height_rate", self.height_rate),
            ("lateral_velocity", self.lateral_velocity),
            ("termination", self.termination),
            ("stall", self.stall),
            ("rim", self.rim),
            ("drift", self.drift),
            ("cruise", self.cruise),
        ]
    }
}

/// Evaluate every term with weights `w` and obstacle weight `w_obstacle` (resolved by the task).
/// With only λ1, λ2 (and w_obstacle = 1) non-zero this is exactly eq. 14 (eq. 18).
pub fn compute(w: &RewardWeights, w_obstacle: f64, x: &RewardInputs<'_>) -> RewardTerms {
    let mut t = RewardTerms {
        speed_raw: speed_reward(x.v, x.v_target),
        heading_raw: heading_penalty(x.q_w),
        obstacle_raw: obstacle_penalty(x.roll, x.pitch),
        action_rate_raw: action_rate_penalty(x.action, x.prev_action),
        power_raw: power_penalty(x.torque, x.qvel),
        vertical_velocity_raw: vertical_velocity_penalty(x.vz),
        height_rate_raw: height_rate_penalty(x.h_rate),
        lateral_velocity_raw: lateral_velocity_penalty(x.v_lat),
        termination_raw: termination_penalty(x.terminated),
        stall_raw: stall_penalty(x.v_horizontal, x.v_target),
        rim_raw: x.rim,
        drift_raw: drift_penalty(x.v_drift),
        cruise_raw: cruise_penalty(x.v_horizontal, x.v_target, x.cruising),
        ..RewardTerms::default()
    };
    let r_t = walk_reward(w.speed, t.speed_raw, w.heading, t.heading_raw);
    t.speed = w.speed * t.speed_raw;
    t.heading = -w.heading * t.heading_raw;
    t.obstacle = -w_obstacle * t.obstacle_raw;
    t.action_rate = -w.action_rate * t.action_rate_raw;
    t.power = -w.power * t.power_raw;
    t.vertical_velocity = -w.vertical_velocity * t.vertical_velocity_raw;
    t.height_rate = -w.height_rate * t.height_rate_raw;
    t.lateral_velocity = -w.lateral_velocity * t.lateral_velocity_raw;
    t.termination = -w.termination * t.termination_raw;
    t.stall = -w.stall * t.stall_raw;
    t.rim = -w.rim * t.rim_raw;
    t.drift = -w.drift * t.drift_raw;
    t.cruise = -w.cruise * t.cruise_raw;
    let paper = avoid_reward(r_t, -t.obstacle);
    t.total = paper
        + t.action_rate
        + t.power
        + t.vertical_velocity
        + t.height_rate
        + t.lateral_velocity
        + t.termination
        + t.stall
        + t.rim
        + t.drift
        + t.cruise;
    t
}

#[cfg(test)]
mod tests;
