//! The gait prior's per-episode state as a control loop runs it — the environment and a robot
//! alike: the clock, the learned steering command and its filter, and terrain following's
//! foothold memory. One step of the loop is
//!
//! 1. [`GaitDriver::centre`]: the targets the next action is centred on (before the actor);
//! 2. [`GaitDriver::steer`] with the action's steering entries: the filter moves, and the
//!    residuals of the same action ride on [`GaitDriver::centre`] under the moved command;
//! 3. the servos move for one control period;
//! 4. [`GaitDriver::advance`] with where the feet stood: the clock ticks and terrain following
//!    sets the next lift.
//!
//! The environment runs exactly this sequence, so a robot that runs it with the same policy
//! file's `gait_prior` settings computes the centres the policy was trained on.

use crate::prior::{GaitPrior, GaitPriorConfig};
use crate::robot::RobotSpec;
use crate::steer::{SteerCommand, SteerConfig, STEER_DIMS};
use crate::terrain_follow::FootholdMemory;
use crate::GaitError;

/// Where the feet and torso are after a control period, in one world frame (the simulator's, or
/// a robot's leg odometry over the last second or so).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Feet {
    /// Each foot's sole (x, y, z) [m], leg-major.
    pub soles: [[f64; 3]; 6],
    /// The torso's position [m].
    pub torso: [f64; 3],
    /// The torso's heading [rad].
    pub yaw: f64,
}

/// A gait prior with one episode's state.
#[derive(Debug, Clone)]
pub struct GaitDriver {
    prior: GaitPrior,
    steer: SteerConfig,
    dt: f64,
    step: u64,
    phase0: f64,
    command: SteerCommand,
    /// Remembered footholds and the lift they ask for (with terrain following).
    follow: Option<(FootholdMemory, f64)>,
}

impl GaitDriver {
    /// The prior of `cfg` for `spec` at a control period of `dt` [s], at the start of an episode
    /// with phase 0; `None` when `cfg` disables the prior. Refuses what [`GaitPrior::new`]
    /// refuses, and a non-positive `dt`.
    pub fn new(spec: &RobotSpec, cfg: &GaitPriorConfig, dt: f64) -> Result<Option<Self>, GaitError> {
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(GaitError(format!("gait driver: control period {dt} s is not positive")));
        }
        let Some(prior) = GaitPrior::new(spec, cfg)? else { return Ok(None) };
        let follow = cfg.terrain_follow.then(|| (FootholdMemory::for_robot(spec, cfg.follow_max_lift), 0.0));
        let mut d = Self {
            prior,
            steer: cfg.steer.clone(),
            dt,
            step: 0,
            phase0: 0.0,
            command: SteerCommand::default(),
            follow,
        };
        d.reset(0.0);
        Ok(Some(d))
    }

    /// Episode start with the gait's cycle at phase `phase0` (0 or ½): the clock at 0, the
    /// steering command straight ahead, no footholds remembered.
    pub fn reset(&mut self, phase0: f64) {
        self.step = 0;
        self.phase0 = phase0;
        self.command = SteerCommand::default();
        if let Some((memory, lift)) = self.follow.as_mut() {
            memory.clear();
            *lift = 0.0;
        }
    }

    /// The prior.
    pub fn prior(&self) -> &GaitPrior {
        &self.prior
    }

    /// The pose the robot settles in before the first action (the gait at t = 0).
    pub fn start_pose(&self) -> Result<[f64; 18], GaitError> {
        self.prior.centre(0.0, self.phase0)
    }

    /// Control periods since the episode started.
    pub fn steps(&self) -> u64 {
        self.step
    }

    /// Episode time at the end of the control period the next action covers [s].
    pub fn time(&self) -> f64 {
        (self.step + 1) as f64 * self.dt
    }

    /// The gait phase the observation carries, (sin 2πφ, cos 2πφ) at [`Self::time`].
    pub fn phase(&self) -> [f64; 2] {
        self.prior.phase(self.time(), self.phase0)
    }

    /// The filtered steering command (learned steering only).
    pub fn command(&self) -> Option<SteerCommand> {
        self.steer.enabled.then_some(self.command)
    }

    /// The command the filter moves to under the steering entries `entries`, without moving it
    /// (learned steering with exactly [`STEER_DIMS`] entries only; otherwise [`Self::command`]).
    pub fn command_after(&self, entries: &[f32]) -> Option<SteerCommand> {
        match <[f32; STEER_DIMS]>::try_from(entries) {
            Ok(a) if self.steer.enabled => {
                Some(self.steer.filter(&self.command, &self.steer.command(a), self.dt))
            }
            _ => self.command(),
        }
    }

    /// Moves the steering filter by this step's entries (see [`Self::command_after`]).
    pub fn steer(&mut self, entries: &[f32]) {
        if let Some(c) = self.command_after(entries) {
            self.command = c;
        }
    }

    /// Joint targets [rad] the next action is centred on: the gait at [`Self::time`] under the
    /// filtered command, lifted by terrain following.
    pub fn centre(&self) -> Result<[f64; 18], GaitError> {
        self.centre_under(self.command(), [1.0, 1.0])
    }

    /// [`Self::centre`] under the command `learned`, or (none) with per-side stride scales
    /// `stride_scale` from another source (a scripted reflex).
    pub fn centre_under(
        &self,
        learned: Option<SteerCommand>,
        stride_scale: [f64; 2],
    ) -> Result<[f64; 18], GaitError> {
        let scale = learned.map_or(stride_scale, |c| self.steer.stride_scales(&c));
        let lift = self.follow.as_ref().map_or(0.0, |f| f.1) + learned.map_or(0.0, |c| c.lift);
        self.prior.centre_lifted(self.time(), self.phase0, scale, lift)
    }

    /// Whether terrain following wants [`Feet`] at each [`Self::advance`].
    pub fn follows_terrain(&self) -> bool {
        self.follow.is_some()
    }

    /// End of a control period: the clock ticks; with terrain following and `feet`, the legs
    /// that stand now are recorded and the next centre's lift is set (without `feet` the lift
    /// stays as it was).
    pub fn advance(&mut self, feet: Option<&Feet>) {
        self.step += 1;
        let (Some((memory, lift)), Some(f)) = (self.follow.as_mut(), feet) else { return };
        let stance = self.prior.stance(self.step as f64 * self.dt, self.phase0);
        let support = self.prior.stance((self.step - 1) as f64 * self.dt, self.phase0);
        *lift = memory.update(stance, support, f.soles, f.torso, f.yaw);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tripod::TripodParams;

    fn cfg(steer: bool, follow: bool) -> GaitPriorConfig {
        let mut c = GaitPriorConfig { enabled: true, terrain_follow: follow, ..GaitPriorConfig::default() };
        c.gait = TripodParams::fast();
        c.steer.enabled = steer;
        c
    }

    #[test]
    fn disabled_prior_gives_none_and_bad_period_is_refused() {
        let spec = RobotSpec::jethexa();
        let off = GaitPriorConfig::default();
        assert!(GaitDriver::new(&spec, &off, 0.02).expect("valid").is_none());
        let err = GaitDriver::new(&spec, &cfg(false, false), 0.0).expect_err("dt = 0");
        assert!(err.to_string().contains("control period"), "{err}");
    }

    #[test]
    fn centre_follows_the_prior_clock_and_the_filtered_command() {
        let spec = RobotSpec::jethexa();
        let mut d = GaitDriver::new(&spec, &cfg(true, false), 0.02).expect("valid").expect("enabled");
        d.reset(0.5);
        assert_eq!(d.centre().expect("reachable"), d.prior().centre(0.02, 0.5).expect("reachable"));
        let entries = [1.0, -0.5, 0.0];
        let moved = d.command_after(&entries).expect("steering");
        d.steer(&entries);
        assert_eq!(d.command(), Some(moved));
        let scale = SteerConfig { enabled: true, ..SteerConfig::default() }.stride_scales(&moved);
        let want = d.prior().centre_lifted(0.02, 0.5, scale, moved.lift).expect("reachable");
        assert_eq!(d.centre().expect("reachable"), want);
        d.advance(None);
        assert_eq!((d.steps(), d.time()), (1, 0.04));
        d.reset(0.0);
        assert_eq!((d.steps(), d.command()), (0, Some(SteerCommand::default())));
    }

    #[test]
    fn terrain_following_matches_a_hand_run_memory_and_needs_feet() {
        let (spec, dt) = (RobotSpec::jethexa(), 0.02);
        let c = cfg(false, true);
        let mut d = GaitDriver::new(&spec, &c, dt).expect("valid").expect("enabled");
        assert!(d.follows_terrain());
        let mut memory = FootholdMemory::for_robot(&spec, c.follow_max_lift);
        let mut lift = 0.0;
        for k in 1..=60u32 {
            // The robot walks over rolling ground (a plane would ask for no lift).
            let x = 0.008 * f64::from(k);
            let soles = std::array::from_fn(|i| {
                let (h, sx) = (spec.legs[i].hip, x + 1.5 * spec.legs[i].hip[0]);
                [sx, 1.5 * h[1], 0.02 * (8.0 * sx).sin()]
            });
            let feet = Feet { soles, torso: [x, 0.0, 0.1], yaw: 0.0 };
            d.advance(Some(&feet));
            let stance = d.prior().stance(f64::from(k) * dt, 0.0);
            let support = d.prior().stance(f64::from(k - 1) * dt, 0.0);
            lift = memory.update(stance, support, feet.soles, feet.torso, feet.yaw);
            let want = d.prior().centre_lifted(d.time(), 0.0, [1.0, 1.0], lift).expect("reachable");
            assert_eq!(d.centre().expect("reachable"), want, "step {k}");
        }
        assert!(lift != 0.0, "rolling ground asks for a lift");
        d.advance(None);
        let want = d.prior().centre_lifted(d.time(), 0.0, [1.0, 1.0], lift).expect("reachable");
        assert_eq!(d.centre().expect("reachable"), want, "no feet: the lift stays");
        d.reset(0.0);
        let want = d.prior().centre_lifted(d.time(), 0.0, [1.0, 1.0], 0.0).expect("reachable");
        assert_eq!(d.centre().expect("reachable"), want, "a new episode forgets the footholds");
    }
}
