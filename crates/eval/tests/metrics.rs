//! The evaluator's metrics on synthetic traces with known answers (issue 6, Tests).

mod common;

use common::{straight, trace_from};
use hexapod_eval::metrics::*;
use hexapod_eval::{episode_metrics, Obstacle, Task};

const EPS: f64 = 1e-9;

#[test]
fn constant_speed_straight_line() {
    // 0.4 m/s for 8 s along a 0.7 rad heading from (1, -2).
    let tr = straight(0.4, 0.7, 1.0, -2.0, 8.0);
    let m = episode_metrics(&tr, &Obstacle::None, Task::Walk, &MetricParams::default()).expect("metrics");
    assert!((m.mean_speed_mps - 0.4).abs() < EPS);
    assert!(m.speed_error_mps < EPS);
    assert_eq!(m.time_to_target_s, Some(0.0));
    assert!(m.lateral_deviation_max_m < 1e-12);
    assert!((m.distance_m - 3.2).abs() < 1e-9);
    assert!(m.roll_std_rad < EPS && m.pitch_std_rad < EPS && m.vertical_std_mm < 1e-6);
    assert_eq!((m.falls, m.pit_entries, m.hill_climbed, m.passed_obstacle), (0, 0, false, None));
    assert_eq!(m.evasion_onset_m, None);
    assert!(m.success);
}

#[test]
fn drifting_walk_fails_on_lateral_deviation() {
    // Heading 0 but the torso moves at 0.1 rad off it: lateral = 0.4·8·sin(0.1) ≈ 0.319 m > 0.25 m.
    let mut tr = straight(0.4, 0.1, 0.0, 0.0, 8.0);
    tr.start_yaw = 0.0;
    let expected = 3.2 * 0.1_f64.sin();
    assert!((lateral_deviation_max_m(&tr) - expected).abs() < 1e-9);
    // first sample beyond 5 cm lateral: along = lateral / tan(0.1), within one step (0.008 m) of 0.05/tan(0.1)
    let onset = evasion_onset_m(&tr, 0.05).expect("strays");
    assert!((onset - 0.05 / 0.1_f64.tan()).abs() < 0.4 * 0.02 + 1e-9, "onset {onset}");
    let m = episode_metrics(&tr, &Obstacle::None, Task::Walk, &MetricParams::default()).expect("metrics");
    assert!(!m.success);
}

#[test]
fn speed_ramp_has_known_time_to_target() {
    // v = 0.3 t until 0.4 m/s (t = 4/3 s), then constant, 5 s. Band 0.35 is entered at t = 7/6 s: the first
    // sample at or after it, on a 0.02 s grid, is 1.18 s. A centred average is exact on the ramp.
    let tr = trace_from(0.02, 251, 0.0, |t| {
        let v = (0.3 * t).min(0.4);
        [0.0, 0.0, 0.12, 0.0, 0.0, v, 0.0]
    });
    let t_raw = time_to_target_s(&tr, 0.05, 1.0, 0.0).expect("reached");
    assert!((t_raw - 1.18).abs() < 1e-9, "{t_raw}");
    let t_smooth = time_to_target_s(&tr, 0.05, 1.0, 0.25).expect("reached");
    assert!((t_smooth - 1.18).abs() < 0.021, "{t_smooth}");
    // never holds for 1 s: leaves the band again after 0.5 s
    let dip =
        trace_from(0.02, 251, 0.0, |t| [0.0, 0.0, 0.12, 0.0, 0.0, if t < 0.5 { 0.4 } else { 0.2 }, 0.0]);
    assert_eq!(time_to_target_s(&dip, 0.05, 1.0, 0.0), None);
}

#[test]
fn sinusoidal_roll_has_known_std() {
    // roll = 0.05 sin(2π·2t) over 4 s (8 whole periods, 25 samples each): std = 0.05/√2; pitch 0.02 cos → 0.02/√2.
    let w = 2.0 * std::f64::consts::PI * 2.0;
    let tr = trace_from(0.02, 200, 0.0, |t| {
        [0.4 * t, 0.0, 0.12, 0.05 * (w * t).sin(), 0.02 * (w * t).cos(), 0.4, 0.0]
    });
    assert!((roll_std_rad(&tr) - 0.05 / 2f64.sqrt()).abs() < 1e-12);
    assert!((pitch_std_rad(&tr) - 0.02 / 2f64.sqrt()).abs() < 1e-12);
}

#[test]
fn vertical_std_ignores_sloping_ground_and_trend() {
    // Ground rises 0.1 m per m along x; the torso follows it at 0.12 m + 3 mm bob, and sinks 1 cm over the run.
    let w = 2.0 * std::f64::consts::PI * 2.0;
    let tr = trace_from(0.02, 200, 0.0, |t| {
        let x = 0.4 * t;
        let g = 0.1 * x;
        [x, 0.0, g + 0.12 - 0.0025 * t + 0.003 * (w * t).sin(), 0.0, 0.0, 0.4, g]
    });
    let expected = 3.0 / 2f64.sqrt();
    assert!((vertical_std_mm(&tr) - expected).abs() < 0.01, "{}", vertical_std_mm(&tr));
}

#[test]
fn path_clipping_the_pit_rim_with_a_foot_counts_one_entry() {
    // Torso walks y = 0 past a pit centred 0.45 m to the side, rim 0.4 m: the torso stays 5 cm outside the rim,
    // but the left feet (0.15–0.19 m to the side) cut into it. One continuous entry.
    let tr = straight(0.4, 0.0, 0.0, 0.0, 8.0);
    let pit = Obstacle::Pit { centre: [1.5, 0.45], rim_radius: 0.4, approach_width: 0.0 };
    assert_eq!(pit_entries(&tr, &pit), 1);
    assert_eq!(passed_obstacle(&tr, &pit), Some(true));
    let m = episode_metrics(&tr, &pit, Task::AvoidPit, &MetricParams::default()).expect("metrics");
    assert!(!m.success);
    // 0.7 m to the side the feet stay out: success.
    let clear = Obstacle::Pit { centre: [1.5, 0.7], rim_radius: 0.4, approach_width: 0.0 };
    let m = episode_metrics(&tr, &clear, Task::AvoidPit, &MetricParams::default()).expect("metrics");
    assert_eq!(m.pit_entries, 0);
    assert!(m.success);
}

#[test]
fn wobbling_over_the_rim_counts_each_entry() {
    // Torso weaves y = 0.15 sin(2π t) at 0.4 m/s, so its crests are at x = 0.1 + 0.4 k. A pit centred at
    // (1.9, 0.7) with rim 0.45 m comes down to y ≈ 0.30 at the crests x = 1.7 and 2.1, where the left feet reach
    // y = 0.15 + 0.19 = 0.34; in the trough between them every foot is out. Two entry events.
    let w = 2.0 * std::f64::consts::PI;
    let tr = trace_from(0.02, 401, 0.0, |t| [0.4 * t, 0.15 * (w * t).sin(), 0.12, 0.0, 0.0, 0.4, 0.0]);
    let pit = Obstacle::Pit { centre: [1.9, 0.7], rim_radius: 0.45, approach_width: 0.0 };
    assert_eq!(pit_entries(&tr, &pit), 2);
}

#[test]
fn stopping_before_the_obstacle_has_not_passed_it() {
    let tr = straight(0.4, 0.0, 0.0, 0.0, 2.0); // reaches x = 0.8
    let pit = Obstacle::Pit { centre: [1.5, 0.0], rim_radius: 0.3, approach_width: 0.0 };
    assert_eq!(passed_obstacle(&tr, &pit), Some(false));
    assert_eq!(pit_entries(&tr, &pit), 0);
    let m = episode_metrics(&tr, &pit, Task::AvoidPit, &MetricParams::default()).expect("metrics");
    assert!(!m.success);
}

#[test]
fn climbing_the_hill_is_detected_and_going_around_is_not() {
    let hill = Obstacle::Hill { centre: [1.5, 0.0], base_radius: 0.5, height: 0.3 };
    // Straight over: z follows a cone of height 0.3 m.
    let over = trace_from(0.02, 301, 0.0, |t| {
        let x = 0.4 * t;
        let g = (0.3 * (1.0 - (x - 1.5).abs() / 0.5)).max(0.0);
        [x, 0.0, 0.12 + g, 0.0, 0.0, 0.4, g]
    });
    assert!(hill_climbed(&over, &hill, 0.5));
    // Around it, 0.7 m to the side on flat ground.
    let around = straight(0.4, 0.0, 0.0, 0.7, 6.0);
    assert!(!hill_climbed(&around, &hill, 0.5));
    let m = episode_metrics(&around, &hill, Task::AvoidSlope, &MetricParams::default()).expect("metrics");
    assert!(m.success && m.passed_obstacle == Some(true));
}

#[test]
fn a_fall_fails_every_task() {
    let mut tr = straight(0.4, 0.0, 0.0, 0.0, 8.0);
    tr.fell = true;
    let m = episode_metrics(&tr, &Obstacle::None, Task::Walk, &MetricParams::default()).expect("metrics");
    assert_eq!(m.falls, 1);
    assert!(!m.success);
}

#[test]
fn task_and_obstacle_must_match() {
    let tr = straight(0.4, 0.0, 0.0, 0.0, 1.0);
    assert!(episode_metrics(&tr, &Obstacle::None, Task::AvoidPit, &MetricParams::default()).is_err());
    let empty = hexapod_eval::Trace { rows: vec![], ..tr };
    assert!(episode_metrics(&empty, &Obstacle::None, Task::Walk, &MetricParams::default()).is_err());
}
