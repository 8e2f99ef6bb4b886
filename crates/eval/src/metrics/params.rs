//! The thresholds the metrics use, each with its unit and the reason for its default.

use serde::{Deserialize, Serialize};

/// Thresholds of the metrics and of the success rules. Written into the eval JSON so every number can be traced
/// back to the rule that produced it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MetricParams {
    /// Half width of the "at target speed" band [m/s]; default 0.05 (issue 6: v_tar ± 0.05).
    pub speed_band_mps: f64,
    /// How long the speed must stay in the band to count as reached [s]; default 1.0 (issue 6).
    pub hold_s: f64,
    /// Width of the centred moving average applied to the speed before the band test [s]; default 0.25: one
    /// half-stride of a 0.5 s tripod gait, so the ripple at the stepping frequency averages out instead of
    /// leaving the band on every step. 0 tests the raw per-step speed.
    pub speed_smoothing_s: f64,
    /// Largest speed error for a successful walk [m/s]; default 0.05 (same band as the time to target).
    pub walk_speed_error_max_mps: f64,
    /// Largest lateral deviation for a successful walk [m]; default 0.25 (the paper's ±25 cm, Fig. 13).
    pub walk_lateral_max_m: f64,
    /// The hill counts as climbed when the torso, within the base radius, rises above its start height by more
    /// than this fraction of the hill's height; default 0.5 (half way up is no longer "going around").
    pub hill_climb_fraction: f64,
    /// Lateral offset from the start line that marks the start of an evasion [m]; default 0.05: above the
    /// ≈ 1–2 cm sway of a straight tripod walk, well below a detour around a 0.3 m obstacle.
    pub evasion_lateral_m: f64,
}

impl Default for MetricParams {
    fn default() -> Self {
        Self {
            speed_band_mps: 0.05,
            hold_s: 1.0,
            speed_smoothing_s: 0.25,
            walk_speed_error_max_mps: 0.05,
            walk_lateral_max_m: 0.25,
            hill_climb_fraction: 0.5,
            evasion_lateral_m: 0.05,
        }
    }
}
