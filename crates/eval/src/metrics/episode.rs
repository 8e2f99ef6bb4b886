//! The record of one evaluated episode and the task-specific success rule.

use serde::{Deserialize, Serialize};

use super::course::{before_edge, course_metrics, ObstacleMetrics};
use super::motion::*;
use super::obstacle::{hill_climbed, passed_obstacle, pit_entries};
use super::params::MetricParams;
use crate::error::{EvalError, Result};
use crate::obstacle::Obstacle;
use crate::trace::Trace;

/// The three tasks of the paper and a course of several obstacles. Serialised (and parsed) as `walk`,
/// `avoid-pit`, `avoid-slope`, `mixed`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Task {
    /// Walk straight at the target speed over perlin terrain.
    Walk,
    /// Walk past a pit without entering it.
    AvoidPit,
    /// Walk past an impassable hill without climbing it.
    AvoidSlope,
    /// Walk past every pit and hill of a course without entering or climbing any.
    Mixed,
}

impl Task {
    /// Every task, in the paper's order.
    pub const ALL: [Task; 4] = [Task::Walk, Task::AvoidPit, Task::AvoidSlope, Task::Mixed];

    /// The CLI / JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Task::Walk => "walk",
            Task::AvoidPit => "avoid-pit",
            Task::AvoidSlope => "avoid-slope",
            Task::Mixed => "mixed",
        }
    }
}

impl std::str::FromStr for Task {
    type Err = EvalError;
    fn from_str(s: &str) -> Result<Self> {
        Task::ALL.into_iter().find(|t| t.name() == s).ok_or_else(|| {
            EvalError::Input(format!("unknown task `{s}` (walk, avoid-pit, avoid-slope, mixed)"))
        })
    }
}

/// The metrics of one episode; the keys are those of the eval JSON's `episodes` objects.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeMetrics {
    /// Number of control steps.
    pub steps: usize,
    /// Episode length, last t − first t [s].
    pub duration_s: f64,
    /// Mean forward speed [m/s].
    pub mean_speed_mps: f64,
    /// |mean speed − v_target| [m/s].
    pub speed_error_mps: f64,
    /// First time the speed enters the band and stays [s]; null if never.
    pub time_to_target_s: Option<f64>,
    /// Largest |lateral offset| from the start line [m].
    pub lateral_deviation_max_m: f64,
    /// Net progress along the start heading [m].
    pub distance_m: f64,
    /// Along-heading distance where the path first leaves the start line by the evasion threshold [m]; null if
    /// never.
    pub evasion_onset_m: Option<f64>,
    /// How far before the obstacle's near edge (centre − rim or base radius, along the start heading) that
    /// onset lies [m], on a single pit or hill: the same rule as a course record's (so one figure measures the
    /// blind-policy issue's "onset within 0.4 m of the edge" on every task); negative once past the edge;
    /// null without an onset or a single obstacle (on a course, see each record).
    #[serde(default)]
    pub onset_before_edge_m: Option<f64>,
    /// Roll standard deviation [rad].
    pub roll_std_rad: f64,
    /// Pitch standard deviation [rad].
    pub pitch_std_rad: f64,
    /// Detrended height-above-ground standard deviation [mm].
    pub vertical_std_mm: f64,
    /// Vertical acceleration standard deviation [m/s²].
    pub vertical_acc_std_mps2: f64,
    /// 1 if the episode ended in a fall.
    pub falls: u32,
    /// Pit entry events (0 without a pit; on a course, summed over its pits).
    pub pit_entries: u32,
    /// Whether the torso climbed the hill (false without a hill; on a course, any of its hills).
    pub hill_climbed: bool,
    /// Whether the torso got beyond the obstacle (on a course, beyond every one); null without one.
    pub passed_obstacle: Option<bool>,
    /// On a course: its number of obstacles; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obstacle_count: Option<u32>,
    /// On a course: how many of its obstacles the torso got beyond; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obstacles_passed: Option<u32>,
    /// On a course: one record per obstacle, in order along the heading; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub course: Option<Vec<ObstacleMetrics>>,
    /// The task's success rule, see [`success`].
    pub success: bool,
}

/// Every metric of one episode. Errors if the trace is unusable or the obstacle does not fit the task
/// (`avoid-pit` needs a pit, `avoid-slope` a hill, `mixed` a course of at least one).
pub fn episode_metrics(
    trace: &Trace,
    obstacle: &Obstacle,
    task: Task,
    p: &MetricParams,
) -> Result<EpisodeMetrics> {
    trace.validate()?;
    let fits = match task {
        Task::Walk => true,
        Task::AvoidPit => matches!(obstacle, Obstacle::Pit { .. }),
        Task::AvoidSlope => matches!(obstacle, Obstacle::Hill { .. }),
        Task::Mixed => matches!(obstacle, Obstacle::Course { .. }) && !obstacle.parts().is_empty(),
    };
    if !fits {
        return Err(EvalError::Input(format!(
            "task `{}` cannot be scored against {obstacle:?}",
            task.name()
        )));
    }
    let (first, last) = (&trace.rows[0], &trace.rows[trace.rows.len() - 1]);
    let onset = evasion_onset_m(trace, p.evasion_lateral_m);
    let mut m = EpisodeMetrics {
        steps: trace.rows.len(),
        duration_s: last.t - first.t,
        mean_speed_mps: mean_speed_mps(trace),
        speed_error_mps: speed_error_mps(trace),
        time_to_target_s: time_to_target_s(trace, p.speed_band_mps, p.hold_s, p.speed_smoothing_s),
        lateral_deviation_max_m: lateral_deviation_max_m(trace),
        distance_m: distance_m(trace),
        evasion_onset_m: onset,
        onset_before_edge_m: onset_before_edge_m(trace, obstacle, onset),
        roll_std_rad: roll_std_rad(trace),
        pitch_std_rad: pitch_std_rad(trace),
        vertical_std_mm: vertical_std_mm(trace),
        vertical_acc_std_mps2: vertical_acc_std_mps2(trace),
        falls: falls(trace),
        pit_entries: pit_entries(trace, obstacle),
        hill_climbed: hill_climbed(trace, obstacle, p.hill_climb_fraction),
        passed_obstacle: passed_obstacle(trace, obstacle),
        obstacle_count: None,
        obstacles_passed: None,
        course: course_metrics(trace, obstacle, p.evasion_lateral_m, p.hill_climb_fraction),
        success: false,
    };
    if let Some(course) = &m.course {
        m.obstacle_count = Some(course.len() as u32);
        m.obstacles_passed = Some(course.iter().filter(|o| o.passed).count() as u32);
    }
    m.success = success(task, &m, p);
    Ok(m)
}

/// The episode's evasion `onset` measured back from a single pit's or hill's near edge along the start
/// heading [m]; `None` without an onset, on a course (its records carry one per obstacle) or on bare ground.
fn onset_before_edge_m(trace: &Trace, obstacle: &Obstacle, onset: Option<f64>) -> Option<f64> {
    let (centre, radius) = obstacle.footprint()?;
    before_edge(&trace.start_frame()?, centre, radius, onset)
}

/// The task's success rule:
/// - `walk`: no fall, speed error ≤ `walk_speed_error_max_mps`, lateral deviation ≤ `walk_lateral_max_m`;
/// - `avoid-pit`: no fall, no pit entry, got past the pit;
/// - `avoid-slope`: no fall, did not climb the hill, got past it;
/// - `mixed`: no fall, no pit entry, no hill climbed, got past every obstacle.
pub fn success(task: Task, m: &EpisodeMetrics, p: &MetricParams) -> bool {
    let upright = m.falls == 0;
    let passed = m.passed_obstacle == Some(true);
    match task {
        Task::Walk => {
            upright
                && m.speed_error_mps <= p.walk_speed_error_max_mps
                && m.lateral_deviation_max_m <= p.walk_lateral_max_m
        }
        Task::AvoidPit => upright && m.pit_entries == 0 && passed,
        Task::AvoidSlope => upright && !m.hill_climbed && passed,
        Task::Mixed => upright && m.pit_entries == 0 && !m.hill_climbed && passed,
    }
}
