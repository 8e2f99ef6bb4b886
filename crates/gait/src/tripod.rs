//! The scripted tripod gait: the non-learning baseline and the proof that the model walks.
//!
//! Legs LF, RM, LR (tripod 0) and RF, LM, RR (tripod 1) alternate. Over one period each
//! foot spends half the cycle in stance, sliding linearly backward by `stride` in the torso
//! frame, and half in swing, returning forward on a smooth (cosine) profile lifted by
//! `step_height·sin(π s)`. The torso therefore advances `stride` per half period: nominal
//! speed = 2·stride / period. Joint targets come from per-leg inverse kinematics.

use serde::{Deserialize, Serialize};

use crate::kinematics::{leg_ik, IkError};
use crate::robot::{LegId, LegMount, RobotSpec};

/// Parameters of the tripod gait.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct TripodParams {
    /// Foot travel during one stance phase [m]. Default 0.040 (stock JetHexa controller).
    pub stride: f64,
    /// Peak foot lift during swing [m]. Default 0.015 (stock controller).
    pub step_height: f64,
    /// Full gait cycle [s]. Default 0.8.
    pub period: f64,
    /// Height of the coxa plane above flat ground [m]. Default 0.10 (the model's neutral).
    pub body_height: f64,
    /// Radial distance of the foot centre from the coxa axis [m]. Default 0.12.
    pub stance_radius: f64,
    /// Time over which the stride ramps up from zero at the start [s]. Default 0.5.
    pub ramp_time: f64,
    /// Depth the front feet reach below the stance plane early in stance, and come back from
    /// [m]: a foot that meets no ground there goes all the way down, which its encoders see.
    /// Default 0 (off).
    pub reach: f64,
}

impl Default for TripodParams {
    fn default() -> Self {
        Self {
            stride: 0.040,
            step_height: 0.015,
            period: 0.8,
            body_height: 0.10,
            stance_radius: 0.12,
            ramp_time: 0.5,
            reach: 0.0,
        }
    }
}

impl TripodParams {
    /// A fast preset near the robot's servo-speed limit, aimed at the paper's 0.4 m/s
    /// (stride 120 mm, period 0.5 s, step 25 mm, body 0.09 m: the facts file's sweep).
    pub fn fast() -> Self {
        Self { stride: 0.120, step_height: 0.025, period: 0.5, body_height: 0.09, ..Self::default() }
    }

    /// The fast preset's stride rate (nominal 0.48 m/s) in 20 % shorter, lower steps (stride
    /// 96 mm, period 0.4 s, step 20 mm): the pit reflex's gait. Footholds are ≈ 0.17 m apart at
    /// 0.4 m/s instead of ≈ 0.22 m, so on a pit's 0.25 m approach ring the deepest one before the
    /// rim is always ≥ 8 cm in, where the body tilts, not as little as 3 cm
    /// (docs/experiments/pit.md, EXP-pit-13).
    pub fn short_step() -> Self {
        Self { stride: 0.096, step_height: 0.02, period: 0.4, ..Self::fast() }
    }

    /// The same stride rate in still shorter, quicker steps (stride 80 mm, period 0.333 s, step
    /// 20 mm): the pit reflex's default gait. On 280 pit episodes the reflex alone put a
    /// foot over the rim in 5 of them, against 14 with [`Self::short_step`] (docs/experiments/pit.md, EXP-pit-18).
    pub fn brisk() -> Self {
        Self { stride: 0.08, period: 0.333, ..Self::short_step() }
    }

    /// Nominal forward speed [m/s] = 2·stride / period.
    pub fn nominal_speed(&self) -> f64 {
        2.0 * self.stride / self.period
    }

    /// Check ranges; the error names the field.
    pub fn validate(&self) -> Result<(), String> {
        let checks = [
            ("stride", self.stride, 0.0, 0.2),
            ("step_height", self.step_height, 0.0, 0.08),
            ("period", self.period, 0.1, 5.0),
            ("body_height", self.body_height, 0.04, 0.18),
            ("stance_radius", self.stance_radius, 0.06, 0.19),
            ("ramp_time", self.ramp_time, 0.0, 10.0),
            ("reach", self.reach, 0.0, 0.05),
        ];
        for (name, v, lo, hi) in checks {
            if !(lo..=hi).contains(&v) {
                return Err(format!("gait parameter `{name}` = {v} outside [{lo}, {hi}]"));
            }
        }
        Ok(())
    }
}

/// Whether a leg at gait phase `phase` ∈ [0, 1) stands: it swings during [0, 0.5).
fn in_stance(phase: f64) -> bool {
    phase >= 0.5
}

/// Fraction of the stance phase over which a reaching foot goes down and comes back.
const REACH_WINDOW: f64 = 0.4;

/// Foot offset (along the walking direction, up) of one leg at gait phase `phase` ∈ [0, 1),
/// where the leg swings during [0, 0.5) and stands during [0.5, 1); a reaching leg dips by
/// `reach·sin(π u / REACH_WINDOW)` over the first [`REACH_WINDOW`] of its stance (u ∈ [0, 1)).
fn foot_offset(phase: f64, stride: f64, step_height: f64, reach: f64) -> (f64, f64) {
    use std::f64::consts::PI;
    if !in_stance(phase) {
        let s = phase / 0.5;
        (-0.5 * stride * (PI * s).cos(), step_height * (PI * s).sin())
    } else {
        let s = (phase - 0.5) / 0.5;
        let dip = if s < REACH_WINDOW { -reach * (PI * s / REACH_WINDOW).sin() } else { 0.0 };
        (0.5 * stride - stride * s, dip)
    }
}

/// Whether `leg` is a front leg (the ones that reach).
fn is_front(leg: &LegMount) -> bool {
    matches!(leg.id, LegId::LeftFront | LegId::RightFront)
}

/// The tripod gait controller: time → 18 joint targets.
#[derive(Debug, Clone)]
pub struct TripodGait {
    spec: RobotSpec,
    params: TripodParams,
}

impl TripodGait {
    /// A controller for `spec` with `params`.
    pub fn new(spec: RobotSpec, params: TripodParams) -> Self {
        Self { spec, params }
    }

    /// The gait parameters.
    pub fn params(&self) -> &TripodParams {
        &self.params
    }

    /// Joint targets [rad] at time `t` [s] since the gait started.
    pub fn targets(&self, t: f64) -> Result<[f64; 18], IkError> {
        self.targets_from(t, 0.0)
    }

    /// Joint targets [rad] at time `t` [s] of a gait whose cycle started at phase `phase0`
    /// (fraction of a period; ½ lets tripod 1 lift first). The start-up ramp still runs from `t` = 0.
    pub fn targets_from(&self, t: f64, phase0: f64) -> Result<[f64; 18], IkError> {
        self.targets_steered(t, phase0, [1.0, 1.0])
    }

    /// Joint targets [rad] of a differential-stride gait: the left legs' stride is scaled by
    /// `stride_scale[0]`, the right legs' by `stride_scale[1]`; a negative scale walks that side
    /// backwards (stance feet move forward), so [−1, 1] turns on the spot to the left. This is how
    /// a wheel-less robot steers without changing its timing: what the action space must allow.
    pub fn targets_steered(&self, t: f64, phase0: f64, stride_scale: [f64; 2]) -> Result<[f64; 18], IkError> {
        self.targets_lifted(t, phase0, stride_scale, 0.0)
    }

    /// Which legs stand (rather than swing) at time `t` of a gait whose cycle started at `phase0`.
    pub fn stance(&self, t: f64, phase0: f64) -> [bool; 6] {
        std::array::from_fn(|i| in_stance(self.leg_phase(&self.spec.legs[i], t, phase0)))
    }

    /// Gait phase ∈ [0, 1) of `leg` at `t`: tripod 1 runs half a cycle behind tripod 0.
    fn leg_phase(&self, leg: &LegMount, t: f64, phase0: f64) -> f64 {
        (t / self.params.period + phase0 + 0.5 * leg.id.tripod() as f64).rem_euclid(1.0)
    }

    /// [`Self::targets_steered`] with the body raised by `lift` [m] above the gait's body height
    /// (every foot target lowered by it), for terrain following.
    pub fn targets_lifted(
        &self,
        t: f64,
        phase0: f64,
        stride_scale: [f64; 2],
        lift: f64,
    ) -> Result<[f64; 18], IkError> {
        let p = &self.params;
        let ramp = if p.ramp_time > 0.0 { (t / p.ramp_time).min(1.0) } else { 1.0 };
        let mut q = [0.0; 18];
        for (i, leg) in self.spec.legs.iter().enumerate() {
            let phase = self.leg_phase(leg, t, phase0);
            let side = if leg.hip[1] > 0.0 { stride_scale[0] } else { stride_scale[1] };
            let reach = if is_front(leg) { p.reach * ramp } else { 0.0 };
            let (dx, dz) = foot_offset(phase, p.stride * side * ramp, p.step_height * ramp, reach);
            let (s, c) = leg.rest_yaw.sin_cos();
            let target = [
                leg.hip[0] + p.stance_radius * c + dx,
                leg.hip[1] + p.stance_radius * s,
                -(p.body_height + lift - self.spec.foot_radius) + dz,
            ];
            q[3 * i..3 * i + 3].copy_from_slice(&leg_ik(&self.spec, leg, target)?);
        }
        Ok(q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn foot_path_is_continuous_and_closed() {
        let (s, h) = (0.1, 0.02);
        let n = 1000;
        let mut prev = foot_offset(0.0, s, h, 0.0);
        for i in 1..=n {
            let cur = foot_offset(i as f64 / n as f64 % 1.0, s, h, 0.01);
            assert!((cur.0 - prev.0).abs() < 2e-3 && (cur.1 - prev.1).abs() < 2e-3, "jump at {i}");
            prev = cur;
        }
    }

    #[test]
    fn stance_moves_foot_backward_by_stride() {
        let (a, _) = foot_offset(0.5, 0.1, 0.02, 0.0);
        let (b, z) = foot_offset(0.999_999, 0.1, 0.02, 0.01);
        assert!((a - b - 0.1).abs() < 1e-5 && z == 0.0);
    }

    #[test]
    fn negative_stride_moves_the_stance_foot_forward() {
        let (a, _) = foot_offset(0.5, -0.1, 0.02, 0.0);
        let (b, z) = foot_offset(0.999_999, -0.1, 0.02, 0.0);
        assert!((b - a - 0.1).abs() < 1e-5 && z == 0.0);
    }

    #[test]
    fn steering_scales_each_side_and_unit_scale_is_the_plain_gait() {
        let spec = RobotSpec::jethexa();
        let g = TripodGait::new(spec.clone(), TripodParams::fast());
        assert_eq!(
            g.targets_steered(0.83, 0.5, [1.0, 1.0]).expect("ok"),
            g.targets_from(0.83, 0.5).expect("ok")
        );
        let spin = g.targets_steered(0.83, 0.0, [-1.0, 1.0]).expect("reachable");
        let stop = g.targets_steered(0.83, 0.0, [0.0, 0.0]).expect("reachable");
        let plain = g.targets(0.83).expect("ok");
        for (i, leg) in spec.legs.iter().enumerate() {
            let j = 3 * i; // coxa
            if leg.hip[1] > 0.0 {
                let (d_spin, d_plain) = (spin[j] - stop[j], plain[j] - stop[j]);
                assert!(
                    d_plain.abs() > 0.05 && (d_spin + d_plain).abs() < 0.05,
                    "left leg {i} mirrors its sweep"
                );
            } else {
                assert_eq!(spin[j..j + 3], plain[j..j + 3], "right leg {i} unchanged");
            }
        }
    }

    #[test]
    fn short_step_keeps_the_fast_speed_in_shorter_steps() {
        let (fast, short) = (TripodParams::fast(), TripodParams::short_step());
        assert!((fast.nominal_speed() - short.nominal_speed()).abs() < 1e-12);
        assert!(short.stride < 0.85 * fast.stride && short.validate().is_ok());
    }

    #[test]
    fn every_preset_is_reachable() {
        for p in
            [TripodParams::default(), TripodParams::fast(), TripodParams::short_step(), TripodParams::brisk()]
        {
            let g = TripodGait::new(RobotSpec::jethexa(), p);
            for i in 0..100 {
                g.targets(i as f64 * 0.01).expect("reachable");
            }
        }
    }

    #[test]
    fn a_lift_is_a_higher_body() {
        let p = TripodParams::fast();
        let g = TripodGait::new(RobotSpec::jethexa(), p.clone());
        let higher =
            TripodGait::new(RobotSpec::jethexa(), TripodParams { body_height: p.body_height + 0.007, ..p });
        for i in 0..50 {
            let t = i as f64 * 0.02;
            let a = g.targets_lifted(t, 0.5, [1.0, -0.5], 0.007).expect("reachable");
            let b = higher.targets_steered(t, 0.5, [1.0, -0.5]).expect("reachable");
            assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-12), "t = {t}");
        }
    }

    #[test]
    fn one_tripod_stands_while_the_other_swings() {
        let g = TripodGait::new(RobotSpec::jethexa(), TripodParams::fast());
        for i in 0..50 {
            let t = 0.013 + i as f64 * 0.02;
            let s = g.stance(t, 0.0);
            for (leg, spec) in g.spec.legs.iter().enumerate() {
                let same = g.spec.legs.iter().position(|l| l.id.tripod() == spec.id.tripod()).expect("leg");
                assert_eq!(s[leg], s[same], "t = {t}: a tripod's legs stand together");
            }
            assert_eq!(s.iter().filter(|&&x| x).count(), 3, "t = {t}");
            // Phase 0.5 later the other tripod stands.
            let later = g.stance(t + 0.5 * g.params.period, 0.0);
            assert!(s.iter().zip(&later).all(|(a, b)| a != b), "t = {t}");
        }
    }

    #[test]
    fn only_the_front_feet_reach_and_only_early_in_stance() {
        use crate::kinematics::foot_position;
        let spec = RobotSpec::jethexa();
        let p = TripodParams { ramp_time: 0.0, ..TripodParams::short_step() };
        let plain = TripodGait::new(spec.clone(), p.clone());
        let reaching = TripodGait::new(spec.clone(), TripodParams { reach: 0.02, ..p.clone() });
        for k in 0..40 {
            let t = k as f64 * p.period / 40.0;
            let (a, b) = (plain.targets(t).expect("ok"), reaching.targets(t).expect("ok"));
            for (i, leg) in spec.legs.iter().enumerate() {
                let q = |x: &[f64; 18]| [x[3 * i], x[3 * i + 1], x[3 * i + 2]];
                let dz = foot_position(&spec, leg, q(&b))[2] - foot_position(&spec, leg, q(&a))[2];
                let u = (plain.leg_phase(leg, t, 0.0) - 0.5) / 0.5;
                let expected = if is_front(leg) && (0.0..REACH_WINDOW).contains(&u) {
                    -0.02 * (std::f64::consts::PI * u / REACH_WINDOW).sin()
                } else {
                    0.0
                };
                assert!((dz - expected).abs() < 1e-9, "leg {i} t {t}: {dz} vs {expected}");
            }
        }
    }
}
