//! A blind pit reflex that steers the gait prior (not in the paper; off by default: `gait_prior.reflex`).
//!
//! It reads only the IMU's orientation (relative to the start heading, as observed). It walks
//! straight, holding the start heading by differential stride; when the low-passed torso pitches
//! nose-down or rolls past a threshold — as when the front feet step down a pit's approach ring —
//! it walks backwards until the body is level again (off the approach slope: turning on it slid the
//! robot into the pit), turns on the spot away from the lower side, walks along the turned heading
//! (turning further away while the body still tilts), then steers back. Its output
//! is the pair of stride scales of [`hexapod_sim::gait::TripodGait::targets_steered`], so the
//! policy's residual is centred on a gait that already detours.
//!
//! Why: with the tripod prior no pit policy learned to turn at the ring (docs/experiments/pit.md,
//! EXP-pit-01 to EXP-pit-05). A reflex makes the detour a primitive the policy can refine, not a rare
//! sequence of coordinated residuals exploration has to find. Its state (mode, side, heading
//! error) is observed, so the MDP stays Markov. Thresholds were set by hand on validation seeds.

use hexapod_sim::attitude::{rpy, wrap_angle};

/// The reflex's hand-set constants, not config: changing them changes the MDP.
#[derive(Debug, Clone, Copy)]
struct Params {
    /// Low-passed nose-down pitch that triggers the reflex [rad].
    pitch_trigger: f64,
    /// Low-passed |roll| that triggers the reflex [rad].
    roll_trigger: f64,
    /// Time constant of the attitude low-pass [s].
    filter_s: f64,
    /// Shortest time spent walking backwards after a trigger [s].
    back_s: f64,
    /// Tilt below which the body counts as level again, ending the walk backwards [rad].
    level: f64,
    /// Time the body must stay level before the walk backwards ends [s].
    level_s: f64,
    /// Longest time spent walking backwards [s].
    back_max_s: f64,
    /// Heading of the turn away, relative to the start heading [rad].
    turn_rad: f64,
    /// Heading while a tilt persists during the detour [rad].
    max_heading: f64,
    /// Time spent walking along the turned heading after the last tilt [s].
    skirt_s: f64,
    /// Turn command per rad of heading error [1/rad].
    heading_gain: f64,
    /// Heading error below which the turn on the spot ends [rad].
    turn_done: f64,
    /// Largest steering command: 0.5 stops the inner side, 1 turns on the spot.
    steer_max: f64,
}

const PARAMS: Params = Params {
    pitch_trigger: 0.07,
    roll_trigger: 0.08,
    filter_s: 0.06,
    back_s: 0.5,
    level: 0.04,
    level_s: 0.3,
    back_max_s: 2.5,
    turn_rad: 1.4,
    max_heading: 1.6,
    skirt_s: 2.0,
    heading_gain: 1.5,
    turn_done: 0.15,
    steer_max: 1.0,
};

/// Width of the reflex's observation: mode one-hot (walk, back, turn, skirt), side, heading error.
pub const REFLEX_OBS: usize = 6;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Walk,
    Back { start: f64, until: f64 },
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
        let p = PARAMS;
        let err = wrap_angle(self.heading - self.yaw);
        match self.mode {
            Mode::Back { .. } => [-1.0, -1.0],
            Mode::Turn => [-err.signum(), err.signum()],
            Mode::Walk | Mode::Skirt { .. } => {
                let u = (p.heading_gain * err).clamp(-p.steer_max, p.steer_max);
                [(1.0 - 2.0 * u).clamp(-1.0, 1.0), (1.0 + 2.0 * u).clamp(-1.0, 1.0)]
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
        let p = PARAMS;
        let [roll, pitch, yaw] = rpy(quat);
        let k = (dt / p.filter_s).min(1.0);
        self.filtered[0] += k * (roll - self.filtered[0]);
        self.filtered[1] += k * (pitch - self.filtered[1]);
        self.yaw = yaw;
        self.react(t);
    }

    /// Mode changes on a tilt: positive pitch is nose-down, positive roll lowers the right side.
    fn react(&mut self, t: f64) {
        let p = PARAMS;
        let [roll, pitch] = self.filtered;
        let tilted = pitch > p.pitch_trigger || roll.abs() > p.roll_trigger;
        match self.mode {
            Mode::Walk if tilted => {
                if self.side == 0.0 {
                    self.side = if roll >= 0.0 { 1.0 } else { -1.0 };
                }
                self.heading = self.side * p.turn_rad;
                self.mode = Mode::Back { start: t, until: t + p.back_s };
            }
            // Already turned: the ring is beside the robot, so turn further away and keep going.
            Mode::Skirt { .. } if tilted => {
                self.heading = self.side * p.max_heading;
                self.mode = Mode::Skirt { until: t + p.skirt_s };
            }
            // Back off until the body has been level for a while: the turn and the skirt need
            // level ground, on the approach slope the feet slide towards the rim.
            Mode::Back { start, until } => {
                let until =
                    if pitch.abs().max(roll.abs()) > p.level { until.max(t + p.level_s) } else { until };
                self.mode = if t >= until.min(start + p.back_max_s) {
                    Mode::Turn
                } else {
                    Mode::Back { start, until }
                };
            }
            Mode::Turn if wrap_angle(self.heading - self.yaw).abs() < p.turn_done => {
                self.mode = Mode::Skirt { until: t + p.skirt_s };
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
        r.update(t + 0.02, 0.02, quat(0.0, 0.0, PARAMS.turn_rad));
        assert_eq!(r.observation()[..4], [0.0, 0.0, 0.0, 1.0], "skirting");
    }

    /// While the body still leans (on the approach slope) it keeps backing off, and it turns only
    /// once the body has been level for `level_s`, or when `back_max_s` runs out.
    #[test]
    fn it_backs_off_until_the_body_is_level() {
        let backing = |r: &Reflex| r.observation()[1] == 1.0;
        let run = |lean_s: f64| {
            let mut r = Reflex::default();
            let mut t = 0.0;
            r.update(0.02, 0.02, quat(0.0, 0.3, 0.0));
            assert!(backing(&r), "a sharp nose-down pitch triggers");
            let mut ended = None;
            while t < 4.0 && ended.is_none() {
                t += 0.02;
                // Still nose-down by 0.05 rad (under the trigger, over `level`) for `lean_s`.
                let pitch = if t < lean_s { 0.05 } else { 0.0 };
                r.update(t, 0.02, quat(0.0, pitch, 0.0));
                ended = (!backing(&r)).then_some(t);
            }
            ended.expect("the walk backwards ends")
        };
        let short = run(0.0);
        assert!((PARAMS.back_s..PARAMS.back_s + 0.05).contains(&short), "level at once: {short}");
        let long = run(1.5);
        assert!((long - (1.5 + PARAMS.level_s)).abs() < 0.1, "leaning 1.5 s: {long}");
        let capped = run(10.0);
        assert!((capped - PARAMS.back_max_s).abs() < 0.05, "never level: {capped}");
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
