//! Learned steering of the gait prior: three extra action entries after the 18 joint residuals
//! modulate the tripod gait the residuals ride on, so that the decision to turn, slow down,
//! back off or crouch is the policy's (PMTG, Iscen et al. 2018; Lee et al. 2020 modulate a foot
//! trajectory generator the same way). No scripted reflex is in the loop.
//!
//! | action | range | command |
//! |---|---|---|
//! | `a[18]` turn | [−1, 1] | differential stride ±`max_turn` (left stride − turn, right + turn; positive turns left) |
//! | `a[19]` stride | [−1, 1] | stride scale: 1 at 0, `min_stride` at −1 (negative: walk backwards), `max_stride` at +1 |
//! | `a[20]` lift | [−1, 1] | body raised by `lift · max_lift` [m] |
//!
//! The commands pass a first-order low-pass filter (time constant `tau`) before they reach the
//! gait, so a jump in the action moves the feet smoothly; each side's stride scale is clipped to
//! [`min_stride`, `max_stride`], a range whose every target of a whole cycle is checked reachable
//! when the env is built.

use serde::{Deserialize, Serialize};

/// Number of steering entries appended to the action.
pub const STEER_DIMS: usize = 3;

/// Steering options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SteerConfig {
    /// Append the three steering entries to the action (needs `gait_prior.enabled`, excludes
    /// `gait_prior.reflex`). Default false.
    pub enabled: bool,
    /// Largest differential stride scale the turn entry commands [-]. Default 0.8: with the
    /// stride at 1 the sides step 0.2 and 1.8 strides (a turn of ≈ 0.3 m radius).
    pub max_turn: f64,
    /// Stride scale at stride entry −1 and the lowest per side [-]. Default −0.6: backing off
    /// at 60 % of the forward stride, the escape the scripted pit reflex showed to work.
    pub min_stride: f64,
    /// Stride scale at stride entry +1 and the highest per side [-]. Default 1.6.
    pub max_stride: f64,
    /// Body lift at lift entry ±1 [m]. Default 0.015 (1.5 cm either way, 17 % of the body height).
    pub max_lift: f64,
    /// Time constant of the commands' low-pass filter [s]. Default 0.1 (5 control steps).
    pub tau: f64,
}

impl Default for SteerConfig {
    fn default() -> Self {
        Self { enabled: false, max_turn: 0.8, min_stride: -0.6, max_stride: 1.6, max_lift: 0.015, tau: 0.1 }
    }
}

/// Filtered steering command: turn, stride scale and lift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteerCommand {
    /// Differential stride scale (positive: left).
    pub turn: f64,
    /// Common stride scale.
    pub stride: f64,
    /// Body lift [m].
    pub lift: f64,
}

impl Default for SteerCommand {
    /// Straight ahead at the gait's own stride and height: what a zero action commands.
    fn default() -> Self {
        Self { turn: 0.0, stride: 1.0, lift: 0.0 }
    }
}

impl SteerConfig {
    /// Check ranges; the error names the field.
    pub fn validate(&self) -> Result<(), String> {
        let checks = [
            ("max_turn", self.max_turn, 0.0, 2.0),
            ("min_stride", self.min_stride, -1.0, 1.0),
            ("max_stride", self.max_stride, 1.0, 2.5),
            ("max_lift", self.max_lift, 0.0, 0.03),
            ("tau", self.tau, 0.0, 2.0),
        ];
        for (field, v, lo, hi) in checks {
            if !(lo..=hi).contains(&v) {
                return Err(format!("gait_prior.steer.{field} = {v} outside [{lo}, {hi}]"));
            }
        }
        Ok(())
    }

    /// The unfiltered command of the three steering entries `a` (clamped to [−1, 1]).
    pub fn command(&self, a: [f32; STEER_DIMS]) -> SteerCommand {
        let [turn, stride, lift] = a.map(|v| f64::from(v).clamp(-1.0, 1.0));
        let stride = if stride >= 0.0 {
            1.0 + stride * (self.max_stride - 1.0)
        } else {
            1.0 + stride * (1.0 - self.min_stride)
        };
        SteerCommand { turn: turn * self.max_turn, stride, lift: lift * self.max_lift }
    }

    /// Per-side stride scales `[left, right]` of `c`, each clipped to the checked range.
    pub fn stride_scales(&self, c: &SteerCommand) -> [f64; 2] {
        let clip = |s: f64| s.clamp(self.min_stride, self.max_stride);
        [clip(c.stride - c.turn), clip(c.stride + c.turn)]
    }

    /// One step of the low-pass filter from `prev` towards `target` over `dt` [s].
    pub fn filter(&self, prev: &SteerCommand, target: &SteerCommand, dt: f64) -> SteerCommand {
        let k = if self.tau > 0.0 { 1.0 - (-dt / self.tau).exp() } else { 1.0 };
        let mix = |p: f64, t: f64| p + k * (t - p);
        SteerCommand {
            turn: mix(prev.turn, target.turn),
            stride: mix(prev.stride, target.stride),
            lift: mix(prev.lift, target.lift),
        }
    }

    /// The extreme (left, right) stride scales and lifts the filter can reach: what the env
    /// checks reachable over a whole cycle.
    pub fn extremes(&self) -> Vec<([f64; 2], f64)> {
        let (lo, hi) = (self.min_stride, self.max_stride);
        let mut v = Vec::new();
        for l in [lo, 1.0, hi] {
            for r in [lo, 1.0, hi] {
                for lift in [-self.max_lift, self.max_lift] {
                    v.push(([l, r], lift));
                }
            }
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_action_walks_straight_at_the_gaits_stride() {
        let c = SteerConfig::default();
        let cmd = c.command([0.0; 3]);
        assert_eq!(cmd, SteerCommand::default());
        assert_eq!(c.stride_scales(&cmd), [1.0, 1.0]);
    }

    #[test]
    fn stride_map_hits_both_ends_and_turn_is_differential() {
        let c = SteerConfig::default();
        assert!((c.command([0.0, -1.0, 0.0]).stride - c.min_stride).abs() < 1e-12);
        assert!((c.command([0.0, 1.0, 0.0]).stride - c.max_stride).abs() < 1e-12);
        let left = c.command([1.0, 0.0, 0.0]);
        let [l, r] = c.stride_scales(&left);
        assert!(l < 1.0 && r > 1.0, "a positive turn shortens the left stride: {l} {r}");
        assert!((c.command([0.0, 0.0, -1.0]).lift + c.max_lift).abs() < 1e-12);
        let [l, r] = c.stride_scales(&c.command([1.0, -1.0, 0.0]));
        assert!(l >= c.min_stride && r <= c.max_stride);
    }

    #[test]
    fn filter_converges_with_the_time_constant() {
        let c = SteerConfig::default();
        let target = c.command([1.0, 1.0, 1.0]);
        let mut s = SteerCommand::default();
        s = c.filter(&s, &target, c.tau);
        // One time constant covers 1 − 1/e of the way.
        let want = 1.0 - (-1.0f64).exp();
        assert!((s.turn / target.turn - want).abs() < 1e-12);
        for _ in 0..200 {
            s = c.filter(&s, &target, 0.02);
        }
        assert!((s.stride - target.stride).abs() < 1e-9);
    }

    #[test]
    fn bad_range_names_the_field() {
        let c = SteerConfig { tau: -1.0, ..Default::default() };
        assert!(c.validate().expect_err("negative tau").contains("gait_prior.steer.tau"));
    }
}
