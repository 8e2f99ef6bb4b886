//! Domain randomisation, `[env.randomize]`: the physics and the sensing of each episode drawn
//! from ranges around the nominal JetHexa, so that a policy meets the real robot's spread.
//!
//! Every range is off by default (zero width): a config without the table, and every shipped
//! policy, runs exactly as before, bit for bit. The draws come from the episode's seed on a
//! ChaCha stream of its own ([`RANDOMIZE_STREAM`]), so switching randomisation on never moves
//! the terrain, spawn or noise draws of the episode stream. The model's fields are written in
//! place at each reset, from the nominal values captured when the environment was built.
//! [`RandomizeConfig::deploy`] is the named set `deploy` (issue #21's ranges).

use hexapod_sim::params::PhysicsParams;
use hexapod_sim::Sim;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};

use crate::obs::Proprio;

/// ChaCha stream of the randomisation draws (the episode stream is stream 0).
pub const RANDOMIZE_STREAM: u64 = 0x5A4D;

/// HX-35H position resolution: 1000 ticks over 240° [rad per tick] (shared/facts/jethexa.md).
pub const HX35H_TICK_RAD: f64 = 240.0 / 1000.0 * std::f64::consts::PI / 180.0;

/// Randomisation ranges; each is off at its default.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RandomizeConfig {
    /// Relative spread of every body's mass (and inertia), uniform in `1 ± mass_scale` [–].
    /// Default 0; deploy 0.15: battery, camera and cable mass differ between robots.
    pub mass_scale: f64,
    /// Shift of the torso's centre of mass along each axis, uniform in `±com_shift_m` [m].
    /// Default 0; deploy 0.01: the battery and the Jetson sit where the build put them.
    pub com_shift_m: f64,
    /// Ground–foot sliding friction, uniform in `[lo, hi]` [–]; `[0, 0]` keeps the model's.
    /// Deploy `[0.4, 1.2]`: smooth floor to rubber on carpet.
    pub friction: [f64; 2],
    /// Relative spread of the servo's loop gain (kp and kv), `1 ± servo_gain_scale` [–].
    /// Default 0; deploy 0.2: servo-to-servo spread and supply voltage.
    pub servo_gain_scale: f64,
    /// Relative spread of the joint's back-EMF damping, `1 ± damping_scale` [–].
    /// Default 0; deploy 0.2: motor-to-motor spread and temperature.
    pub damping_scale: f64,
    /// Gear backlash per joint: the servo's effective target only moves once the command has
    /// moved more than half of it away [rad]. Default 0; deploy 0.01 (≈ 0.6°, hobby-servo gears).
    pub backlash_rad: f64,
    /// Delay between a command and the servos acting on it, uniform in `[lo, hi]` [s], rounded
    /// to physics steps. Default `[0, 0]`; deploy `[0, 0.04]`: USB-serial bus at 50 Hz.
    pub latency_s: [f64; 2],
    /// White noise on each gyro axis [rad/s, std]. Default 0; deploy 0.02 (MEMS IMU).
    pub gyro_noise: f64,
    /// Random walk of the gyro bias [rad/s per √s]; the bias starts at 0. Default 0;
    /// deploy 0.005: an uncalibrated MEMS gyro drifts by this much within a minute.
    pub gyro_bias_walk: f64,
    /// White noise on each joint-angle reading [rad, std]. Default 0; deploy 0.002.
    pub encoder_noise: f64,
    /// Joint-angle readings quantised to this step [rad]; 0 = exact. Deploy
    /// [`HX35H_TICK_RAD`] (1000 ticks over 240°). The grid is about the neutral pose.
    pub encoder_step: f64,
    /// Peak horizontal push on the torso [N], direction and size uniform. Default 0; deploy 8
    /// (≈ a third of the robot's weight, a hand or a cable).
    pub push_force_n: f64,
    /// Time between pushes [s], uniform in `[lo, hi]`. Deploy `[2, 4]`.
    pub push_interval_s: [f64; 2],
    /// Duration of one push [s]. Deploy 0.1.
    pub push_duration_s: f64,
}

impl RandomizeConfig {
    /// The named set `deploy`: the ranges above.
    pub fn deploy() -> Self {
        Self {
            mass_scale: 0.15,
            com_shift_m: 0.01,
            friction: [0.4, 1.2],
            servo_gain_scale: 0.2,
            damping_scale: 0.2,
            backlash_rad: 0.01,
            latency_s: [0.0, 0.04],
            gyro_noise: 0.02,
            gyro_bias_walk: 0.005,
            encoder_noise: 0.002,
            encoder_step: HX35H_TICK_RAD,
            push_force_n: 8.0,
            push_interval_s: [2.0, 4.0],
            push_duration_s: 0.1,
        }
    }

    /// Whether every range is off (the default).
    pub fn is_off(&self) -> bool {
        *self == Self::default()
    }

    /// Checks signs and orders; the message names the key.
    pub fn validate(&self) -> Result<(), String> {
        let fields = [
            ("mass_scale", self.mass_scale, 0.0, 0.9),
            ("com_shift_m", self.com_shift_m, 0.0, 0.05),
            ("servo_gain_scale", self.servo_gain_scale, 0.0, 0.9),
            ("damping_scale", self.damping_scale, 0.0, 0.9),
            ("backlash_rad", self.backlash_rad, 0.0, 0.2),
            ("gyro_noise", self.gyro_noise, 0.0, 1.0),
            ("gyro_bias_walk", self.gyro_bias_walk, 0.0, 1.0),
            ("encoder_noise", self.encoder_noise, 0.0, 0.2),
            ("encoder_step", self.encoder_step, 0.0, 0.2),
            ("push_force_n", self.push_force_n, 0.0, 100.0),
            ("push_duration_s", self.push_duration_s, 0.0, 1.0),
        ];
        for (key, v, lo, hi) in fields {
            if !(lo..=hi).contains(&v) {
                return Err(format!("randomize.{key} = {v} outside [{lo}, {hi}]"));
            }
        }
        let ranges = [
            ("friction", self.friction, 0.0, 3.0),
            ("latency_s", self.latency_s, 0.0, 0.2),
            ("push_interval_s", self.push_interval_s, 0.0, 60.0),
        ];
        for (key, [a, b], lo, hi) in ranges {
            if !(lo <= a && a <= b && b <= hi) {
                return Err(format!("randomize.{key} = [{a}, {b}] must satisfy {lo} <= lo <= hi <= {hi}"));
            }
        }
        if self.friction[1] > 0.0 && self.friction[0] <= 0.0 {
            return Err("randomize.friction: a lower bound of 0 leaves the feet without grip".into());
        }
        if self.push_force_n > 0.0 && (self.push_interval_s[0] <= 0.0 || self.push_duration_s <= 0.0) {
            return Err("randomize: pushes need push_interval_s > 0 and push_duration_s > 0".into());
        }
        Ok(())
    }
}

fn spread(rng: &mut ChaCha8Rng, half: f64) -> f64 {
    if half > 0.0 {
        rng.gen_range(1.0 - half..=1.0 + half)
    } else {
        1.0
    }
}

fn uniform(rng: &mut ChaCha8Rng, [lo, hi]: [f64; 2]) -> f64 {
    if hi > lo {
        rng.gen_range(lo..=hi)
    } else {
        lo
    }
}

/// The physics of one episode drawn from the nominal model.
pub fn draw_physics(
    cfg: &RandomizeConfig,
    nominal: &PhysicsParams,
    torso: usize,
    rng: &mut ChaCha8Rng,
) -> PhysicsParams {
    let mut p = nominal.clone();
    for b in 1..p.body_mass.len() {
        let s = spread(rng, cfg.mass_scale);
        p.body_mass[b] *= s;
        p.body_inertia[b].iter_mut().for_each(|i| *i *= s);
    }
    if cfg.com_shift_m > 0.0 {
        p.body_ipos[torso].iter_mut().for_each(|c| *c += rng.gen_range(-cfg.com_shift_m..=cfg.com_shift_m));
    }
    if cfg.friction[1] > 0.0 {
        let mu = uniform(rng, cfg.friction);
        p.friction.iter_mut().for_each(|f| *f = mu);
    }
    for s in p.servo.iter_mut() {
        let g = spread(rng, cfg.servo_gain_scale);
        s.iter_mut().for_each(|v| *v *= g);
    }
    for d in p.damping.iter_mut() {
        *d *= spread(rng, cfg.damping_scale);
    }
    p
}

/// Per-episode state of the randomised sensing and actuation.
#[derive(Debug, Clone)]
pub struct Randomizer {
    cfg: RandomizeConfig,
    nominal: PhysicsParams,
    rng: ChaCha8Rng,
    /// This episode's physics.
    pub physics: PhysicsParams,
    gyro_bias: [f64; 3],
    latency_steps: usize,
    /// Commanded servo targets of the last physics steps, newest last (the latency line).
    line: std::collections::VecDeque<[f64; 18]>,
    /// Effective targets after the backlash.
    backlash_out: [f64; 18],
    next_push: f64,
    push: Option<(f64, [f64; 3])>,
    t: f64,
}

impl Randomizer {
    /// Captures the nominal physics of `sim`.
    pub fn new(cfg: &RandomizeConfig, sim: &Sim) -> Self {
        let nominal = sim.physics();
        Self {
            cfg: cfg.clone(),
            physics: nominal.clone(),
            nominal,
            rng: ChaCha8Rng::seed_from_u64(0),
            gyro_bias: [0.0; 3],
            latency_steps: 0,
            line: Default::default(),
            backlash_out: [0.0; 18],
            next_push: f64::INFINITY,
            push: None,
            t: 0.0,
        }
    }

    /// Whether anything is randomised.
    pub fn active(&self) -> bool {
        !self.cfg.is_off()
    }

    /// Draws the episode of `seed` and writes its physics into `sim` (nothing when off).
    pub fn reset(&mut self, sim: &mut Sim, seed: u64) {
        if !self.active() {
            return;
        }
        self.rng = ChaCha8Rng::seed_from_u64(seed);
        self.rng.set_stream(RANDOMIZE_STREAM);
        let torso = sim.indices().torso_body;
        self.physics = draw_physics(&self.cfg, &self.nominal, torso, &mut self.rng);
        sim.set_physics(&self.physics);
        sim.set_torso_force([0.0; 3]);
        self.gyro_bias = [0.0; 3];
        let dt = sim.timestep();
        self.latency_steps = (uniform(&mut self.rng, self.cfg.latency_s) / dt).round() as usize;
        self.t = 0.0;
        self.push = None;
        self.next_push = if self.cfg.push_force_n > 0.0 {
            uniform(&mut self.rng, self.cfg.push_interval_s)
        } else {
            f64::INFINITY
        };
    }

    /// Starts the latency line and the backlash at the settled `pose` (after the settling).
    pub fn prime(&mut self, pose: &[f64; 18]) {
        self.line.clear();
        self.line.extend(std::iter::repeat_n(*pose, self.latency_steps));
        self.backlash_out = *pose;
    }

    fn backlash(&mut self, cmd: &[f64; 18]) -> [f64; 18] {
        let h = 0.5 * self.cfg.backlash_rad;
        for (y, c) in self.backlash_out.iter_mut().zip(cmd) {
            if *c > *y + h {
                *y = c - h;
            } else if *c < *y - h {
                *y = c + h;
            }
        }
        self.backlash_out
    }

    fn update_push(&mut self, sim: &mut Sim, dt: f64) {
        if let Some((end, _)) = self.push {
            if self.t >= end {
                self.push = None;
                sim.set_torso_force([0.0; 3]);
            }
        }
        if self.t >= self.next_push {
            let dir = self.rng.gen_range(0.0..std::f64::consts::TAU);
            let f = self.rng.gen_range(0.0..=self.cfg.push_force_n);
            let force = [f * dir.cos(), f * dir.sin(), 0.0];
            self.push = Some((self.t + self.cfg.push_duration_s, force));
            sim.set_torso_force(force);
            self.next_push = self.t + uniform(&mut self.rng, self.cfg.push_interval_s);
        }
        self.t += dt;
    }

    /// One control period as [`Sim::step_control`], through the latency line, the backlash and
    /// the pushes (exactly `Sim::step_control` when off).
    pub fn step_control(&mut self, sim: &mut Sim, from: &[f64; 18], to: &[f64; 18], substeps: usize) {
        if !self.active() {
            sim.step_control(from, to, substeps);
            return;
        }
        let dt = sim.timestep();
        for k in 1..=substeps {
            let a = k as f64 / substeps as f64;
            self.line.push_back(std::array::from_fn(|j| from[j] + a * (to[j] - from[j])));
            let delayed = self.line.pop_front().unwrap_or(*to);
            let q = self.backlash(&delayed);
            self.update_push(sim, dt);
            sim.data_mut().ctrl_mut()[..18].copy_from_slice(&q);
            sim.data_mut().step();
        }
    }

    /// Corrupts one step's readings: gyro noise and drifting bias, encoder noise and
    /// quantisation (`dt` [s] is the control period). Nothing when off.
    pub fn corrupt(&mut self, p: &mut Proprio, dt: f64) {
        if !self.active() {
            return;
        }
        let c = &self.cfg;
        let walk = c.gyro_bias_walk * dt.sqrt();
        for (w, b) in p.ang_vel.iter_mut().zip(self.gyro_bias.iter_mut()) {
            if walk > 0.0 {
                *b += walk * Normal::new(0.0, 1.0).map_or(0.0, |n| n.sample(&mut self.rng));
            }
            let noise = Normal::new(0.0, c.gyro_noise).map_or(0.0, |n| n.sample(&mut self.rng));
            *w += *b + noise;
        }
        for q in p.joint_pos.iter_mut() {
            if c.encoder_noise > 0.0 {
                *q += Normal::new(0.0, c.encoder_noise).map_or(0.0, |n| n.sample(&mut self.rng));
            }
            if c.encoder_step > 0.0 {
                *q = (*q / c.encoder_step).round() * c.encoder_step;
            }
        }
    }
}
