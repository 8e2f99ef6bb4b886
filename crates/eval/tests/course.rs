//! Metrics of a course (the `mixed` task) on synthetic traces with known answers: per obstacle and combined.

mod common;

use common::{straight, trace_from};
use hexapod_eval::metrics::*;
use hexapod_eval::{episode_metrics, summarise, Obstacle, Task, Trace};

/// A hill the path swerves around, then a pit on the line it comes back to.
fn course() -> Obstacle {
    Obstacle::Course {
        obstacles: vec![
            Obstacle::Hill { centre: [1.0, 0.0], base_radius: 0.35, height: 0.25 },
            Obstacle::Pit { centre: [2.4, 0.0], rim_radius: 0.3, approach_width: 0.1 },
        ],
    }
}

/// At 0.4 m/s along x for `secs`, y = 0.6·exp(−((x − 1)/0.35)²): 0.6 m to the side at the hill, back on the
/// line at the pit.
fn swerve(secs: f64) -> Trace {
    let n = (secs / 0.02).round() as usize + 1;
    trace_from(0.02, n, 0.0, |t| {
        let x = 0.4 * t;
        [x, 0.6 * (-((x - 1.0) / 0.35).powi(2)).exp(), 0.12, 0.0, 0.0, 0.4, 0.0]
    })
}

#[test]
fn hill_passed_around_then_pit_entered() {
    // Ends at x = 2.5, inside the pit (rim 2.1–2.7): the hill is passed, the pit entered and not passed.
    let tr = swerve(6.25);
    let p = MetricParams::default();
    let m = episode_metrics(&tr, &course(), Task::Mixed, &p).expect("metrics");
    let rec = m.course.as_ref().expect("a course has per-obstacle records");
    assert_eq!(rec.len(), 2);
    let (hill, pit) = (&rec[0], &rec[1]);
    assert_eq!((hill.kind.as_str(), pit.kind.as_str()), ("hill", "pit"));
    // The disc the detour reference goes round: the base, the rim plus the approach ring.
    assert_eq!((hill.footprint_radius_m, pit.footprint_radius_m), (0.35, 0.3 + 0.1));
    assert!(hill.passed && !hill.hill_climbed && hill.pit_entries == 0, "{hill:?}");
    assert!(!pit.passed && pit.pit_entries == 1 && !pit.hill_climbed, "{pit:?}");
    // Hill leg: |y| > 0.05 where exp(−u²) > 1/12, u = (x − 1)/0.35 = −√ln 12: x = 1 − 0.35·1.5763 = 0.4483.
    // The path advances 8 mm per step, so the first row past it is within 8 mm.
    let x_hill = 1.0 - 0.35 * 12f64.ln().sqrt();
    let onset = hill.evasion_onset_m.expect("swerved at the hill");
    assert!(onset >= x_hill && onset < x_hill + 0.0081, "hill onset {onset} vs {x_hill}");
    let before = hill.onset_before_edge_m.expect("onset");
    assert!((before - (0.65 - onset)).abs() < 1e-12, "{before}");
    // Pit leg starts at the first row past x = 1.35, where y = 0.6·e^(−1) = 0.2207; the path strays 5 cm from
    // there, back towards the line, where exp(−u²) < (0.2207 − 0.05)/0.6.
    let y0 = 0.6 * (-1.0f64).exp();
    let x_pit = 1.0 + 0.35 * (-((y0 - 0.05) / 0.6).ln()).sqrt();
    let onset = pit.evasion_onset_m.expect("the return swing reads as an onset");
    assert!(onset >= x_pit - 0.0081 && onset < x_pit + 0.0081, "pit onset {onset} vs {x_pit}");
    // The episode's keys combine them.
    assert_eq!(m.pit_entries, 1);
    assert!(!m.hill_climbed);
    assert_eq!(m.passed_obstacle, Some(false), "not every obstacle passed");
    assert_eq!((m.obstacle_count, m.obstacles_passed), (Some(2), Some(1)));
    assert_eq!(m.evasion_onset_m, hill.evasion_onset_m, "the first leg is the episode's rule");
    assert!(!m.success);
}

#[test]
fn every_obstacle_passed_cleanly_is_a_success_and_an_entry_is_not() {
    let p = MetricParams::default();
    // Long enough to pass the pit too (x = 3.2 > 2.7), but through it.
    let through = episode_metrics(&swerve(8.0), &course(), Task::Mixed, &p).expect("metrics");
    assert_eq!(through.passed_obstacle, Some(true));
    assert_eq!(through.obstacles_passed, Some(2));
    assert!(through.pit_entries == 1 && !through.success);
    // 0.8 m to the side of both, on flat ground: nothing entered or climbed, both passed.
    let clear = episode_metrics(&straight(0.4, 0.0, 0.0, 0.8, 8.0), &course(), Task::Mixed, &p).expect("m");
    assert!(clear.success && clear.pit_entries == 0 && !clear.hill_climbed, "{clear:?}");
    let rec = clear.course.as_ref().expect("records");
    assert!(rec.iter().all(|o| o.passed && o.evasion_onset_m.is_none()));
    // Over the hill: its z rises by the hill's height, so it counts as climbed on the course too.
    let over = trace_from(0.02, 401, 0.0, |t| {
        let x = 0.4 * t;
        let g = (0.25 * (1.0 - (x - 1.0).abs() / 0.35)).max(0.0);
        [x, -0.8 * f64::from(u8::from(x > 1.5)), 0.12 + g, 0.0, 0.0, 0.4, g]
    });
    let m = episode_metrics(&over, &course(), Task::Mixed, &p).expect("metrics");
    assert!(m.hill_climbed && m.course.as_ref().is_some_and(|r| r[0].hill_climbed && !r[1].hill_climbed));
    assert!(!m.success);
}

#[test]
fn one_obstacle_keeps_its_single_obstacle_values() {
    let pit = Obstacle::Pit { centre: [1.5, 0.45], rim_radius: 0.4, approach_width: 0.0 };
    let wrapped = Obstacle::Course { obstacles: vec![pit.clone()] };
    for tr in [straight(0.4, 0.0, 0.0, 0.0, 8.0), straight(0.4, 0.0, 0.0, 0.0, 3.0), swerve(8.0)] {
        assert_eq!(pit_entries(&tr, &pit), pit_entries(&tr, &wrapped));
        assert_eq!(passed_obstacle(&tr, &pit), passed_obstacle(&tr, &wrapped));
        let single = episode_metrics(&tr, &pit, Task::AvoidPit, &MetricParams::default()).expect("m");
        assert!(single.course.is_none() && single.obstacles_passed.is_none(), "no course keys on avoid-pit");
        let json = serde_json::to_value(&single).expect("json");
        assert!(json.get("course").is_none() && json.get("obstacle_count").is_none(), "{json}");
        // One onset figure: the single obstacle's equals its course record's.
        let course = episode_metrics(&tr, &wrapped, Task::Mixed, &MetricParams::default()).expect("m");
        let record = &course.course.as_ref().expect("records")[0];
        assert_eq!(single.onset_before_edge_m, record.onset_before_edge_m);
        assert_eq!(course.onset_before_edge_m, None, "a course has it per record");
    }
}

#[test]
fn a_single_hills_onset_is_measured_back_from_its_base() {
    let hill = Obstacle::Hill { centre: [1.0, 0.0], base_radius: 0.35, height: 0.25 };
    let p = MetricParams::default();
    let m = episode_metrics(&swerve(8.0), &hill, Task::AvoidSlope, &p).expect("metrics");
    // The swerve strays 5 cm at x = 1 − 0.35·√ln 12 = 0.4483 (within one 8-mm step); the base's near edge
    // is at x = 0.65.
    let onset = m.evasion_onset_m.expect("swerved");
    assert!((onset - (1.0 - 0.35 * 12f64.ln().sqrt())).abs() < 0.0081, "{onset}");
    assert!((m.onset_before_edge_m.expect("onset") - (0.65 - onset)).abs() < 1e-12);
    let walk = episode_metrics(&swerve(8.0), &Obstacle::None, Task::Walk, &p).expect("metrics");
    assert_eq!(walk.onset_before_edge_m, None, "no obstacle, no edge");
}

#[test]
fn mixed_needs_a_course_and_its_summary_sums_the_counts() {
    let p = MetricParams::default();
    let pit = Obstacle::Pit { centre: [1.5, 0.0], rim_radius: 0.3, approach_width: 0.0 };
    assert!(episode_metrics(&swerve(8.0), &pit, Task::Mixed, &p).is_err());
    let empty = Obstacle::Course { obstacles: vec![] };
    assert!(episode_metrics(&swerve(8.0), &empty, Task::Mixed, &p).is_err());
    let eps = vec![
        episode_metrics(&swerve(6.25), &course(), Task::Mixed, &p).expect("m"),
        episode_metrics(&straight(0.4, 0.0, 0.0, 0.8, 8.0), &course(), Task::Mixed, &p).expect("m"),
    ];
    let s = summarise(&eps).expect("summary");
    assert_eq!(s["obstacle_count"].sum, Some(4.0));
    assert_eq!(s["obstacles_passed"].sum, Some(3.0));
    assert_eq!(s["success"].sum, Some(1.0));
    assert_eq!(s["pit_entries"].sum, Some(1.0));
    assert!(!s.contains_key("course"), "lists are not summarised");
    let text = serde_json::to_string(&course()).expect("json");
    let back: Obstacle = serde_json::from_str(&text).expect("reads back");
    assert_eq!(back, course());
}
