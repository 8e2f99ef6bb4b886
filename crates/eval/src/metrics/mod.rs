//! Per-episode metrics, each a small pure function of a [`Trace`](crate::Trace) (and the obstacle), and the
//! [`EpisodeMetrics`] record that gathers them.

mod course;
mod episode;
mod motion;
mod obstacle;
mod params;

pub use course::{course_metrics, ObstacleMetrics};
pub use episode::{episode_metrics, success, EpisodeMetrics, Task};
pub use motion::{
    distance_m, evasion_onset_m, falls, lateral_deviation_max_m, mean_speed_mps, pitch_std_rad, roll_std_rad,
    speed_error_mps, time_to_target_s, vertical_acc_std_mps2, vertical_std_mm,
};
pub use obstacle::{hill_climbed, passed_obstacle, pit_entries};
pub use params::MetricParams;
