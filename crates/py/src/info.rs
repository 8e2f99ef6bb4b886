//! The measurements of a step as one flat row of numbers, with stable names: what Python's
//! `info` dict (and the vector env's per-key arrays) is built from.
//!
//! | keys | content | units |
//! |---|---|---|
//! | `reward/<term>` | each weighted reward term (their sum is `reward/total`) | – |
//! | `reward/<term>_raw` | each term before weighting (eq. 15–17, shaping terms) | the term's own |
//! | `t` | episode time at the end of the step | s |
//! | `forward_speed` | torso velocity along the start heading | m/s |
//! | `x`, `y`, `z` | torso world position | m |
//! | `roll`, `pitch`, `yaw` | torso attitude | rad |
//! | `ground_z` | terrain height under the torso | m |
//! | `vert_acc` | torso vertical acceleration, gravity removed | m/s² |
//! | `fell`, `in_pit`, `diverged` | flags, 1 or 0 | – |

use hexapod_env::reward::RewardTerms;
use hexapod_env::StepInfo;

/// Names of the raw terms, in the order [`row`] writes them.
const RAW: [&str; 13] = [
    "speed_raw",
    "heading_raw",
    "obstacle_raw",
    "action_rate_raw",
    "power_raw",
    "vertical_velocity_raw",
    "height_rate_raw",
    "lateral_velocity_raw",
    "termination_raw",
    "stall_raw",
    "rim_raw",
    "drift_raw",
    "cruise_raw",
];

/// Measurements after the reward terms.
const MEASURED: [&str; 14] = [
    "t",
    "forward_speed",
    "x",
    "y",
    "z",
    "roll",
    "pitch",
    "yaw",
    "ground_z",
    "vert_acc",
    "fell",
    "in_pit",
    "diverged",
    "reward/total",
];

/// Names of the flag entries (0 or 1 in the row; Python turns them into `bool`).
pub const FLAGS: [&str; 3] = ["fell", "in_pit", "diverged"];

fn raw_values(t: &RewardTerms) -> [f64; 13] {
    [
        t.speed_raw,
        t.heading_raw,
        t.obstacle_raw,
        t.action_rate_raw,
        t.power_raw,
        t.vertical_velocity_raw,
        t.height_rate_raw,
        t.lateral_velocity_raw,
        t.termination_raw,
        t.stall_raw,
        t.rim_raw,
        t.drift_raw,
        t.cruise_raw,
    ]
}

/// Every key, in row order.
pub fn keys() -> Vec<String> {
    let weighted = RewardTerms::default().named().map(|(name, _)| format!("reward/{name}"));
    let raw = RAW.map(|name| format!("reward/{name}"));
    weighted.into_iter().chain(raw).chain(MEASURED.iter().map(|k| k.to_string())).collect()
}

/// Width of a row.
pub fn width() -> usize {
    RewardTerms::N + RAW.len() + MEASURED.len()
}

/// Write the row of `info` into `out` (`width()` values).
pub fn row(info: &StepInfo, out: &mut [f64]) {
    let t = &info.terms;
    let flag = |b: bool| f64::from(u8::from(b));
    let measured = [
        info.t,
        info.forward_speed,
        info.pos[0],
        info.pos[1],
        info.pos[2],
        info.rpy[0],
        info.rpy[1],
        info.rpy[2],
        info.ground_z,
        info.vert_acc,
        flag(info.fell),
        flag(info.in_pit),
        flag(info.diverged),
        t.total,
    ];
    let values = t.named().map(|(_, v)| v).into_iter().chain(raw_values(t)).chain(measured);
    out.iter_mut().zip(values).for_each(|(o, v)| *o = v);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_reward_term_has_a_key() {
        // Every field RewardTerms serialises, so that a term added later cannot go missing.
        let fields = serde_json::to_value(RewardTerms::default()).expect("serialises");
        let keys = keys();
        for name in fields.as_object().expect("a struct").keys() {
            assert!(keys.contains(&format!("reward/{name}")), "no info key for `{name}`");
        }
        assert_eq!(keys.len(), width());
        let unique: std::collections::BTreeSet<_> = keys.iter().collect();
        assert_eq!(unique.len(), keys.len(), "duplicate keys");
    }

    #[test]
    fn the_row_puts_each_value_under_its_key() {
        let mut info = StepInfo::default();
        info.terms.speed = 1.5;
        info.terms.heading_raw = 0.25;
        info.pos = [1.0, 2.0, 3.0];
        info.in_pit = true;
        info.terms.total = -4.0;
        let mut out = vec![f64::NAN; width()];
        row(&info, &mut out);
        let at = |k: &str| out[keys().iter().position(|x| x == k).expect("key")];
        assert_eq!(at("reward/speed"), 1.5);
        assert_eq!(at("reward/heading_raw"), 0.25);
        assert_eq!(at("y"), 2.0);
        assert_eq!(at("in_pit"), 1.0);
        assert_eq!(at("fell"), 0.0);
        assert_eq!(at("reward/total"), -4.0);
        assert!(out.iter().all(|v| v.is_finite()));
    }
}
