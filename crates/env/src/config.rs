//! Environment configuration: typed, documented with units and defaults, never mutated after
//! loading. Derived runtime values (frame skip, neutral pose, ...) live in the env itself.

use hexapod_terrain::TerrainSpec;
use serde::{Deserialize, Serialize};

use crate::curriculum::Curriculum;
use crate::gait_prior::GaitPriorConfig;
use crate::randomize::RandomizeConfig;
use crate::reward::RewardWeights;
use crate::task::TaskKind;

/// Which velocity v enters the speed reward (eq. 15).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum VelocityMode {
    /// Torso velocity along the heading at the start of the episode (default): the robot
    /// must make progress in its commanded direction; going around an obstacle diagonally
    /// keeps the forward component, a detour costs speed.
    Forward,
    /// Horizontal speed |v_xy| in any direction (a hexapod can side-step around a pit).
    Horizontal,
    /// Velocity towards a goal `goal_distance` ahead of the spawn along the start heading, and
    /// the heading penalty (eq. 16) taken against the bearing to it: progress on the way round
    /// an obstacle still pays, so a detour is worth more than a fall (eq. 14 makes it worth less).
    Goal,
    /// As `Goal`, but once the body can have felt an obstacle that blocks the way to the goal,
    /// velocity and heading are taken along the way round it (`crate::detour`); the lateral
    /// penalty then runs across that direction too.
    Detour,
}

/// Observation options (layout in [`crate::obs`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ObsConfig {
    /// Append the previous action (18). Default false (eq. 12 has none).
    pub prev_action: bool,
    /// Append the commanded speed v_tar [m/s] (1). Default false.
    pub command: bool,
    /// Prepend the torso's absolute world position (3), as the paper's public code did. Breaks
    /// blindness to place: for comparison only. Default false.
    pub paper_position: bool,
    /// Scale on the gyro's angular velocity [1/(rad/s)]. Default 0.25.
    pub ang_vel_scale: f64,
    /// Scale on joint velocities [1/(rad/s)]. Default 0.1 (5.8 rad/s → 0.58).
    pub joint_vel_scale: f64,
    /// Gaussian sensor noise, standard deviation per group, in the group's own units before
    /// scaling. All 0 by default.
    pub noise: NoiseConfig,
    /// Append the privileged slices (`contacts`, `terrain_scan`, `obstacle`, group
    /// "privileged"; `crate::privileged`) for an asymmetric critic. Default false.
    pub privileged: bool,
    /// Limit the privileged slices to what the body is about to touch [m]: with a value r,
    /// `terrain_scan` points more than r ahead of the torso read 0, and `obstacle` reads zeros
    /// while the torso is more than r from the obstacle's footprint (a pit's approach ring
    /// included). For a teacher whose knowledge a blind student can infer (DAgger). Critics
    /// read the same slices. Default none: the simulator's full knowledge.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub privileged_reach_m: Option<f64>,
    /// Leg-odometry velocity estimate `lin_vel_est` (`crate::velocity_estimate`): what the robot
    /// can compute in place of the velocimeter. Off by default.
    pub velocity_estimate: crate::velocity_estimate::VelocityEstimateConfig,
    /// Append the servos' tracking error `joint_err` (18, group "legs"): the joint targets last
    /// sent minus the encoders' reading, times this scale [1/rad]. A position servo deflects in
    /// proportion to its load (τ = kp·error at rest), so the error says which feet carry the body
    /// — the blind stand-in for foot contacts, and an input of Lee et al. 2020's blind student.
    /// Default none: no slice.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint_error_scale: Option<f64>,
}

impl Default for ObsConfig {
    fn default() -> Self {
        Self {
            prev_action: false,
            command: false,
            paper_position: false,
            ang_vel_scale: 0.25,
            joint_vel_scale: 0.1,
            noise: NoiseConfig::default(),
            privileged: false,
            privileged_reach_m: None,
            velocity_estimate: Default::default(),
            joint_error_scale: None,
        }
    }
}

/// Sensor noise standard deviations (0 = off).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NoiseConfig {
    /// On each quaternion component (renormalised after) [-].
    pub orientation: f64,
    /// On the body-frame linear velocity [m/s].
    pub lin_vel: f64,
    /// On the gyro [rad/s].
    pub ang_vel: f64,
    /// On the joint angles [rad].
    pub joint_pos: f64,
    /// On the joint velocities [rad/s].
    pub joint_vel: f64,
}

/// Action mapping (eq. 13): target = neutral + a·scale, clipped to the joint range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ActionConfig {
    /// Half-range of the coxa target around neutral [rad]. Default 0.6 (as the paper's code).
    pub coxa_scale: f64,
    /// Half-range of the femur target around neutral [rad]. Default 0.7.
    pub femur_scale: f64,
    /// Half-range of the tibia target around neutral [rad]. Default 0.7.
    pub tibia_scale: f64,
}

impl Default for ActionConfig {
    fn default() -> Self {
        Self { coxa_scale: 0.6, femur_scale: 0.7, tibia_scale: 0.7 }
    }
}

/// When an episode ends as `terminated`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TerminationConfig {
    /// Fall when the torso origin is less than this above the ground below it [m]. Default 0.05.
    pub min_height: f64,
    /// Fall when |roll| or |pitch| exceeds this [rad]. Default 0.8 (46°).
    pub max_tilt: f64,
    /// Fall when the torso touches the ground. Default true.
    pub torso_contact: bool,
    /// Also end the episode (terminated) when the torso or any foot enters a pit's rim, the
    /// evaluator's "pit entry". The reward may use ground truth the policy never observes; this
    /// turns the late signal of a fall into one at the first foot over the rim. Default false.
    pub pit_entry: bool,
}

impl Default for TerminationConfig {
    fn default() -> Self {
        Self { min_height: 0.05, max_tilt: 0.8, torso_contact: true, pit_entry: false }
    }
}

/// Everything that defines the MDP.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EnvConfig {
    /// The task. Default walk.
    pub task: TaskKind,
    /// Terrain generator; `None` → the task's default (walk: perlin, avoid-pit: pit on perlin,
    /// avoid-slope: hill on perlin).
    pub terrain: Option<TerrainSpec>,
    /// Target speed v_tar [m/s]. Default 0.4 (paper).
    pub v_target: f64,
    /// Velocity entering eq. 15. Default forward.
    pub velocity: VelocityMode,
    /// Distance of the goal ahead of the spawn along the start heading, with `velocity = "goal"`
    /// [m]. Default 6 (beyond the 4 m a 10-s episode covers at 0.4 m/s, so it is never reached).
    pub goal_distance: f64,
    /// The way round felt obstacles, with `velocity = "detour"`.
    pub detour: crate::detour::DetourConfig,
    /// Per-episode draw of the task (terrain kind) from weights; all zero (default) → `task`.
    pub curriculum: Curriculum,
    /// Control rate [Hz]. Default 50 (the stock robot's loop).
    pub control_hz: f64,
    /// Episode length [s]; `truncated` after it. `None` → the task's default: 10 (500 control
    /// steps), 15 on `mixed` ([`TaskKind::default_episode_seconds`]).
    pub episode_seconds: Option<f64>,
    /// Neutral-pose settling before the first observation [control steps]. Default 10.
    pub settle_steps: usize,
    /// Probability that an episode of an avoid task has its obstacle [-]; otherwise the episode
    /// runs on the walk task's perlin ground. Default 1. Below 1 a detour the body did not ask
    /// for costs reward, so a fixed manoeuvre no longer pays (training only: evaluation uses 1).
    pub obstacle_prob: f64,
    /// Random spawn yaw, uniform in ±this [rad]. Default 0 (heading +x, towards the obstacle).
    pub spawn_yaw: f64,
    /// Spawn position (x, y) [m]. Default (0, 0), where the terrain generators keep the
    /// ground level and put obstacles ahead.
    pub spawn_xy: [f64; 2],
    /// Reward weights.
    pub reward: RewardWeights,
    /// Observation options.
    pub obs: ObsConfig,
    /// Action mapping.
    pub action: ActionConfig,
    /// Termination.
    pub termination: TerminationConfig,
    /// Optional tripod-gait prior for the action (not in the paper; off by default; `crates/gait/src/prior.rs`).
    pub gait_prior: GaitPriorConfig,
    /// Domain randomisation (`randomize.rs`), all off by default; left out of the written
    /// config while off, so configs and policies from before it read and write unchanged.
    #[serde(skip_serializing_if = "RandomizeConfig::is_off")]
    pub randomize: RandomizeConfig,
}

impl Default for EnvConfig {
    fn default() -> Self {
        Self {
            task: TaskKind::Walk,
            terrain: None,
            v_target: 0.4,
            velocity: VelocityMode::Forward,
            goal_distance: 6.0,
            detour: Default::default(),
            curriculum: Curriculum::default(),
            control_hz: 50.0,
            episode_seconds: None,
            settle_steps: 10,
            obstacle_prob: 1.0,
            spawn_yaw: 0.0,
            spawn_xy: [0.0, 0.0],
            reward: RewardWeights::default(),
            obs: ObsConfig::default(),
            action: ActionConfig::default(),
            termination: TerminationConfig::default(),
            gait_prior: GaitPriorConfig::default(),
            randomize: RandomizeConfig::default(),
        }
    }
}

impl EnvConfig {
    /// Episode length [s]: `episode_seconds`, or the task's default when unset.
    pub fn episode_seconds(&self) -> f64 {
        self.episode_seconds.unwrap_or_else(|| self.task.default_episode_seconds())
    }

    /// Check every numeric field's range; the error names the field.
    pub fn validate(&self) -> Result<(), crate::EnvError> {
        let n = &self.obs.noise;
        let checks = [
            ("v_target", self.v_target, 0.0, 2.0),
            ("goal_distance", self.goal_distance, 0.5, 100.0),
            ("control_hz", self.control_hz, 1.0, 500.0),
            ("episode_seconds", self.episode_seconds(), 0.02, 3600.0),
            ("spawn_yaw", self.spawn_yaw, 0.0, std::f64::consts::PI),
            ("obstacle_prob", self.obstacle_prob, 0.0, 1.0),
            ("obs.ang_vel_scale", self.obs.ang_vel_scale, 0.0, 100.0),
            ("obs.joint_vel_scale", self.obs.joint_vel_scale, 0.0, 100.0),
            ("obs.noise.orientation", n.orientation, 0.0, 1.0),
            ("obs.noise.lin_vel", n.lin_vel, 0.0, 10.0),
            ("obs.noise.ang_vel", n.ang_vel, 0.0, 10.0),
            ("obs.noise.joint_pos", n.joint_pos, 0.0, 1.0),
            ("obs.noise.joint_vel", n.joint_vel, 0.0, 10.0),
            ("detour.notice_m", self.detour.notice_m, 0.0, 2.0),
            ("obs.joint_error_scale", self.obs.joint_error_scale.unwrap_or(1.0), 1e-3, 1000.0),
            ("obs.privileged_reach_m", self.obs.privileged_reach_m.unwrap_or(0.0), 0.0, 5.0),
            ("detour.clearance_m", self.detour.clearance_m, 0.0, 1.0),
            ("obs.velocity_estimate.tau_s", self.obs.velocity_estimate.tau_s, 0.001, 10.0),
            ("action.coxa_scale", self.action.coxa_scale, 0.0, 2.0),
            ("action.femur_scale", self.action.femur_scale, 0.0, 2.0),
            ("action.tibia_scale", self.action.tibia_scale, 0.0, 2.0),
            ("termination.min_height", self.termination.min_height, 0.0, 0.2),
            ("termination.max_tilt", self.termination.max_tilt, 0.05, 3.2),
        ];
        for (field, v, lo, hi) in checks {
            if !(lo..=hi).contains(&v) {
                return Err(crate::EnvError::Config { field, value: v, lo, hi });
            }
        }
        self.curriculum.validate()?;
        self.randomize.validate().map_err(crate::EnvError::Randomize)
    }
}
