//! A blind pit reflex that steers the gait prior (ours, off by default: `gait_prior.reflex`).
//!
//! It reads only the IMU's orientation (relative to the start heading, as observed). It walks
//! straight, holding the start heading by differential stride; when the low-passed torso pitches
//! nose-down or rolls past a threshold — as when the front feet step down a pit's approach ring —
//! it walks backwards for a moment, turns on the spot away from the lower side, walks along the
//! turned heading (turning further away while the body still tilts), then steers back. Its output
//! is the pair of stride scales of [`hexapod_sim::gait::TripodGait::targets_steered`], so the
//! policy's residual is centred on a gait that already detours.
//!
//! Why: with the tripod prior no pit policy learned to turn at the ring (docs/experiments.md,
//! sessions 2–4). A reflex makes the detour a primitive the policy can refine, not a rare
//! sequence of coordinated residuals exploration has to find. Its state (mode, side, heading
//! error) is observed, so the MDP stays Markov. Thresholds were set by hand on validation seeds.

use hexapod_sim::attitude::{rpy, wrap_angle};

// Hand-set constants, not config: changing them changes the MDP.
/// Low-passed nose-down pitch that triggers the reflex [rad].
const PITCH_TRIGGER: f64 = 0.07;
/// Low-passed |roll| that triggers the reflex [rad].
const ROLL_TRIGGER: f64 = 0.08;
/// Time constant of the attitude low-pass [s].
const FILTER_S: f64 = 0.06;
/// Time spent walking backwards after a trigger [s].
const BACK_S: f64 = 0.5;
/// Heading of the turn away, relative to the start heading [rad].
const TURN_RAD: f64 = 1.4;
/// Heading while a tilt persists during the detour [rad].
const MAX_HEADING: f64 = 1.6;
/// Time spent walking along the turned heading after the last tilt [s].
const SKIRT_S: f64 = 2.0;
/// Turn command per rad of heading error [1/rad].
const HEADING_GAIN: f64 = 1.5;
/// Heading error below which the turn on the spot ends [rad].
const TURN_DONE: f64 = 0.15;

/// Width of the reflex's observation: mode one-hot (walk, back, turn, skirt), side, heading error.
pub const REFLEX_OBS: usize = 6;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Walk,
    Back { until: f64 },
    Turn,
    Skirt { until: f64 },
}

/// The reflex's state within one episode.
#[derive(Debug, Clone)]
pub struct Reflex {
    mode: Mode,
    filtered: [f64; 2],
    /// Heading it steers to [rad, relative to the start heading].
    heading: f64,
    /// +1: the detour goes left, −1: right, 0: not chosen yet (fixed at the first trigger).
    side: f64,
    yaw: f64,
}

impl Default for Reflex {
    fn default() -> Self {
        Self { mode: Mode::Walk, filtered: [0.0; 2], heading: 0.0, side: 0.0, yaw: 0.0 }
    }
}

impl Reflex {
    /// Stride scales (left, right) for the next control period.
    pub fn stride_scale(&self) -> [f64; 2] {
        let err = wrap_angle(self.heading - self.yaw);
        match self.mode {
            Mode::Back { .. } => [-1.0, -1.0],
            Mode::Turn => [-err.signum(), err.signum()],
            Mode::Walk | Mode::Skirt { .. } => {
                let u = (HEADING_GAIN * err).clamp(-0.5, 0.5);
                [(1.0 - 2.0 * u).min(1.0), (1.0 + 2.0 * u).min(1.0)]
            }
        }
    }

    /// The observed state: mode one-hot, side, heading error [rad].
    pub fn observation(&self) -> [f64; REFLEX_OBS] {
        let mut o = [0.0; REFLEX_OBS];
        o[match self.mode {
            Mode::Walk => 0,
            Mode::Back { .. } => 1,
            Mode::Turn => 2,
            Mode::Skirt { .. } => 3,
        }] = 1.0;
        o[4] = self.side;
        o[5] = wrap_angle(self.heading - self.yaw);
        o
    }

    /// Read the orientation `quat` (w, x, y, z; relative to the start heading) at episode time
    /// `t` [s], `dt` [s] after the previous reading, and decide the next stride scales.
    pub fn update(&mut self, t: f64, dt: f64, quat: [f64; 4]) {
        let [roll, pitch, yaw] = rpy(quat);
        let k = (dt / FILTER_S).min(1.0);
        self.filtered[0] += k * (roll - self.filtered[0]);
        self.filtered[1] += k * (pitch - self.filtered[1]);
        self.yaw = yaw;
        self.react(t);
    }

    /// Mode changes on a tilt: positive pitch is nose-down, positive roll lowers the right side.
    fn react(&mut self, t: f64) {
        let [roll, pitch] = self.filtered;
        let tilted = pitch > PITCH_TRIGGER || roll.abs() > ROLL_TRIGGER;
        match self.mode {
            Mode::Walk if tilted => {
                if self.side == 0.0 {
                    self.side = if roll >= 0.0 { 1.0 } else { -1.0 };
                }
                self.heading = self.side * TURN_RAD;
                self.mode = Mode::Back { until: t + BACK_S };
            }
            // Already turned: the ring is beside the robot, so turn further away and keep going.
            Mode::Skirt { .. } if tilted => {
                self.heading = self.side * MAX_HEADING;
                self.mode = Mode::Skirt { until: t + SKIRT_S };
            }
            Mode::Back { until } if t >= until => self.mode = Mode::Turn,
            Mode::Turn if wrap_angle(self.heading - self.yaw).abs() < TURN_DONE => {
                self.mode = Mode::Skirt { until: t + SKIRT_S };
            }
            Mode::Skirt { until } if t >= until => {
                self.heading = 0.0;
                self.mode = Mode::Walk;
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quat(roll: f64, pitch: f64, yaw: f64) -> [f64; 4] {
        let (cr, sr) = ((roll / 2.0).cos(), (roll / 2.0).sin());
        let (cp, sp) = ((pitch / 2.0).cos(), (pitch / 2.0).sin());
        let (cy, sy) = ((yaw / 2.0).cos(), (yaw / 2.0).sin());
        [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ]
    }

    #[test]
    fn level_walk_holds_the_heading() {
        let mut r = Reflex::default();
        r.update(0.02, 0.02, quat(0.0, 0.0, 0.0));
        assert_eq!(r.stride_scale(), [1.0, 1.0]);
        r.update(0.04, 0.02, quat(0.0, 0.0, 0.1));
        let [l, rr] = r.stride_scale();
        assert!(l > rr, "yawed left, so it steers right: {l} vs {rr}");
        assert_eq!(r.observation()[..4], [1.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn a_right_side_drop_backs_off_then_turns_left() {
        let mut r = Reflex::default();
        let mut t = 0.0;
        for _ in 0..20 {
            t += 0.02;
            r.update(t, 0.02, quat(0.12, 0.1, 0.0));
        }
        assert_eq!(r.stride_scale(), [-1.0, -1.0], "backing off");
        assert_eq!(r.observation()[4], 1.0, "detour to the left");
        for _ in 0..30 {
            t += 0.02;
            r.update(t, 0.02, quat(0.0, 0.0, 0.0));
        }
        assert_eq!(r.stride_scale(), [-1.0, 1.0], "spinning left on the spot");
        r.update(t + 0.02, 0.02, quat(0.0, 0.0, TURN_RAD));
        assert_eq!(r.observation()[..4], [0.0, 0.0, 0.0, 1.0], "skirting");
    }

    #[test]
    fn perlin_sized_tilts_do_not_trigger() {
        let mut r = Reflex::default();
        for i in 0..500 {
            let t = i as f64 * 0.02;
            let wobble = 0.03 * (t * 12.0).sin();
            r.update(t, 0.02, quat(wobble, wobble, 0.0));
            assert_eq!(r.observation()[0], 1.0, "triggered at t = {t}");
        }
    }
}
