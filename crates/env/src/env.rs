//! One JetHexa environment: reset on a freshly drawn terrain, step at the control rate.

use hexapod_gait::{Feet, GaitDriver};
use hexapod_sim::attitude::{relative_to_heading, rpy};
use hexapod_sim::kinematics::neutral_pose;
use hexapod_sim::mjcf::PhysicsOptions;
use hexapod_sim::robot::RobotSpec;
use hexapod_sim::scene::{build, hfield_ground, spawn};
use hexapod_sim::Sim;
use hexapod_terrain::{Terrain, TerrainSpec};
use rand::{Rng, RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::action::ActionMap;
use crate::config::EnvConfig;
use crate::obs::{add_noise, write_obs, ObsLayout, Proprio};
use crate::privileged::{write_privileged, BodyState, PRIVILEGED_DIM};
use crate::randomize::Randomizer;
use crate::reflex::{Reflex, REFLEX_OBS};
use crate::steer::STEER_DIMS;
use crate::step::{Step, StepResult};
use crate::task::{TaskKind, HFIELD_RANGE};
use crate::velocity_estimate::{odometry_step, LegOdometry};
use crate::EnvError;

mod measure;

#[derive(Debug, Clone)]
struct Episode {
    step: usize,
    yaw0: f64,
    /// The task this episode's terrain was drawn for (the config's, or the curriculum's draw).
    task: TaskKind,
    /// World (x, y) of the goal with `velocity = "goal"` [m].
    goal: [f64; 2],
    /// The previous action; the first `act_dim` entries are used.
    prev_action: [f32; 18 + STEER_DIMS],
    prev_targets: [f64; 18],
    /// Torso height above the ground under it at the last measurement [m].
    height: f64,
    /// Phase the gait prior's cycle started at (0 or ½).
    phase0: f64,
    /// The pit reflex steering the prior (with `gait_prior.reflex`).
    reflex: Option<Reflex>,
    /// The leg-odometry velocity estimate (with `obs.velocity_estimate`).
    odometry: Option<LegOdometry>,
    rng: ChaCha8Rng,
}

/// One environment.
pub struct HexapodEnv {
    spec: RobotSpec,
    cfg: EnvConfig,
    layout: ObsLayout,
    amap: ActionMap,
    /// The gait prior with this episode's clock, steering command and footholds.
    gait: Option<GaitDriver>,
    sim: Sim,
    terrain_spec: TerrainSpec,
    terrain: Terrain,
    act_dim: usize,
    substeps: usize,
    max_steps: usize,
    episode: Option<Episode>,
    rand: Randomizer,
}

impl HexapodEnv {
    /// Build the environment (compiles one MuJoCo model; later terrains are swapped in place).
    pub fn new(cfg: EnvConfig) -> Result<Self, EnvError> {
        cfg.validate()?;
        let spec = RobotSpec::jethexa();
        let terrain_spec = cfg.terrain.clone().unwrap_or_else(|| cfg.task.default_terrain());
        // One compiled height field takes every episode's terrain: with courses in the
        // curriculum it must be the course's longer map.
        let terrain_spec = match cfg.curriculum.mixed > 0.0 && cfg.task != TaskKind::Mixed {
            true => terrain_spec.with_grid(TaskKind::Mixed.default_terrain().grid()),
            false => terrain_spec,
        };
        let terrain = terrain_spec.generate(0)?;
        let (lo, elev, base) = HFIELD_RANGE;
        let hf = terrain.heightmap.to_mujoco_hfield_in_range(lo, elev, base)?;
        let sim = build(&spec, &hfield_ground(&hf), &PhysicsOptions::default())?;
        let neutral = neutral_pose(&spec).map_err(hexapod_sim::SimError::from)?;
        let substeps = ((1.0 / cfg.control_hz) / sim.timestep()).round().max(1.0) as usize;
        let dt = substeps as f64 * sim.timestep();
        let gait = GaitDriver::new(&spec, &cfg.gait_prior, dt)?;
        let act_dim = if cfg.gait_prior.steer.enabled { 18 + STEER_DIMS } else { 18 };
        let rand = Randomizer::new(&cfg.randomize, &sim);
        Ok(Self {
            layout: ObsLayout::new(&cfg.obs, gait.is_some(), cfg.gait_prior.reflex, act_dim),
            amap: ActionMap::new(&spec, neutral, &cfg.action),
            gait,
            act_dim,
            max_steps: (cfg.episode_seconds() * cfg.control_hz).round() as usize,
            spec,
            cfg,
            sim,
            terrain_spec,
            terrain,
            substeps,
            episode: None,
            rand,
        })
    }

    /// Observation layout.
    pub fn layout(&self) -> &ObsLayout {
        &self.layout
    }

    /// Observation width.
    pub fn obs_dim(&self) -> usize {
        self.layout.dim
    }

    /// Action width: 18 joint residuals, plus the steering entries with `gait_prior.steer`.
    pub fn act_dim(&self) -> usize {
        self.act_dim
    }

    /// The config.
    pub fn config(&self) -> &EnvConfig {
        &self.cfg
    }

    /// The action mapping.
    pub fn action_map(&self) -> &ActionMap {
        &self.amap
    }

    /// The current episode's terrain (ground truth for evaluation).
    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }

    /// The simulation (tests and evaluation).
    pub fn sim_mut(&mut self) -> &mut Sim {
        &mut self.sim
    }

    /// Control period [s].
    pub fn dt(&self) -> f64 {
        self.substeps as f64 * self.sim.timestep()
    }

    /// Episode length [control steps].
    pub fn max_steps(&self) -> usize {
        self.max_steps
    }

    /// Start an episode: draw its terrain and spawn yaw from `seed`, spawn on the surface,
    /// settle in the neutral pose, and write the first observation into `obs`.
    pub fn reset_into(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let terrain_seed = rng.next_u64();
        // Drawn only below 1, so configs without the option keep their episode streams.
        let bare = self.cfg.obstacle_prob < 1.0 && rng.gen::<f64>() >= self.cfg.obstacle_prob;
        // Drawn only with a curriculum, for the same reason.
        let drawn = self.cfg.curriculum.active().then(|| self.cfg.curriculum.draw(&mut rng));
        let task = if bare { TaskKind::Walk } else { drawn.unwrap_or(self.cfg.task) };
        let grid = self.terrain_spec.grid();
        self.terrain = match drawn {
            _ if bare => TaskKind::bare_terrain(&self.terrain_spec).generate(terrain_seed)?,
            Some(t) if t != self.cfg.task => t.default_terrain().with_grid(grid).generate(terrain_seed)?,
            _ => self.terrain_spec.generate(terrain_seed)?,
        };
        let (lo, elev, base) = HFIELD_RANGE;
        let hf = self.terrain.heightmap.to_mujoco_hfield_in_range(lo, elev, base)?;
        self.sim.set_hfield(&hf.data)?;
        self.rand.reset(&mut self.sim, seed);
        let yaw = if self.cfg.spawn_yaw > 0.0 {
            rng.gen_range(-self.cfg.spawn_yaw..self.cfg.spawn_yaw)
        } else {
            0.0
        };
        // Drawn only when asked for, so other configs keep their episode streams.
        let phase0 = if self.cfg.gait_prior.random_start_phase && rng.gen::<bool>() { 0.5 } else { 0.0 };
        let [x, y] = self.cfg.spawn_xy;
        spawn(&mut self.sim, &self.spec, &self.terrain.heightmap, x, y, yaw)?;
        // Settle in the pose the first action is centred on (the gait's start with a prior).
        let pose = match self.gait.as_mut() {
            Some(g) => {
                g.reset(phase0);
                g.start_pose()?
            }
            None => *self.amap.neutral(),
        };
        for _ in 0..self.cfg.settle_steps {
            self.sim.step_control(&pose, &pose, self.substeps);
        }
        self.rand.prime(&pose);
        let yaw0 = rpy(self.sim.torso_quat())[2];
        let height = self.height_above_ground();
        let p0 = self.sim.torso_pos();
        let goal = [p0[0] + self.cfg.goal_distance * yaw0.cos(), p0[1] + self.cfg.goal_distance * yaw0.sin()];
        // `GaitPrior::new` refused a reflex without the prior.
        let gp = &self.cfg.gait_prior;
        let reflex = gp.reflex.then(Reflex::default);
        self.episode = Some(Episode {
            step: 0,
            yaw0,
            task,
            goal,
            prev_action: [0.0; 18 + STEER_DIMS],
            prev_targets: pose,
            height,
            phase0,
            reflex,
            odometry: self
                .cfg
                .obs
                .velocity_estimate
                .enabled
                .then(|| LegOdometry::new(&self.cfg.obs.velocity_estimate)),
            rng,
        });
        self.observe(obs);
        Ok(())
    }

    /// `reset_into` with an owned observation.
    pub fn reset(&mut self, seed: u64) -> Result<Vec<f32>, EnvError> {
        let mut obs = vec![0.0; self.obs_dim()];
        self.reset_into(seed, &mut obs)?;
        Ok(obs)
    }

    /// `step_into` with an owned observation.
    pub fn step(&mut self, action: &[f32]) -> Result<Step, EnvError> {
        let mut obs = vec![0.0; self.obs_dim()];
        let r = self.step_into(action, &mut obs)?;
        Ok(Step { obs, reward: r.reward, terminated: r.terminated, truncated: r.truncated, info: r.info })
    }

    /// Apply `action` for one control period; write the next observation into `obs`.
    pub fn step_into(&mut self, action: &[f32], obs: &mut [f32]) -> Result<StepResult, EnvError> {
        if action.len() != self.act_dim {
            return Err(EnvError::ActionSize { got: action.len(), expected: self.act_dim });
        }
        self.steer(&action[18..])?;
        let centre = self.action_centre()?;
        let targets = self.amap.targets_about(&centre, &action[..18])?;
        let ep = self.episode.as_ref().ok_or(EnvError::NotReset)?;
        let prev_targets = ep.prev_targets;
        self.rand.step_control(&mut self.sim, &prev_targets, &targets, self.substeps);
        let (info, reward) = self.measure(action);
        let terminated = self.ends_episode(info.fell, info.in_pit, info.diverged);
        let ep = self.episode.as_mut().ok_or(EnvError::NotReset)?;
        ep.step += 1;
        ep.prev_targets = targets;
        ep.height = info.pos[2] - info.ground_z;
        ep.prev_action.iter_mut().zip(action).for_each(|(p, a)| *p = a.clamp(-1.0, 1.0));
        let truncated = !terminated && ep.step >= self.max_steps;
        self.advance_gait();
        self.observe(obs);
        Ok(StepResult { reward, terminated, truncated, info })
    }

    /// Joint targets [rad] the next action is centred on: the neutral pose, or with the gait
    /// prior the gait's targets at the end of the next control period.
    pub fn action_centre(&self) -> Result<[f64; 18], EnvError> {
        self.centre_under(self.gait.as_ref().and_then(GaitDriver::command))
    }

    /// The centre the residuals of an action whose steering entries are `steering` ride on:
    /// what [`Self::step_into`] maps them about once those entries have moved the steering
    /// filter (it is [`Self::action_centre`] without learned steering). A controller outside
    /// the env (the robot runtime) maps its targets about this centre.
    pub fn action_centre_for(&self, steering: &[f32]) -> Result<[f64; 18], EnvError> {
        self.centre_under(self.gait.as_ref().and_then(|g| g.command_after(steering)))
    }

    /// The centre under the learned steering command `learned` (none: the reflex's or none).
    fn centre_under(
        &self,
        learned: Option<hexapod_gait::steer::SteerCommand>,
    ) -> Result<[f64; 18], EnvError> {
        let ep = self.episode.as_ref().ok_or(EnvError::NotReset)?;
        let reflex = ep.reflex.as_ref().map_or([1.0, 1.0], Reflex::stride_scale);
        match &self.gait {
            Some(g) => Ok(g.centre_under(learned, reflex)?),
            None => Ok(*self.amap.neutral()),
        }
    }

    /// The gait prior's clock for the next action: episode time [s] at the end of the control
    /// period it covers (or the one being measured, before the step counter advances), and the
    /// phase the episode's gait started at (0 or ½); `None` outside an episode. Scripted
    /// controllers that follow the prior's timing read it.
    pub fn gait_clock(&self) -> Option<(f64, f64)> {
        self.episode.as_ref().map(|ep| ((ep.step + 1) as f64 * self.dt(), ep.phase0))
    }

    /// The next action that commands joint targets `q` (for scripted controllers).
    pub fn action_for_targets(&self, q: &[f64; 18]) -> Result<[f32; 18], EnvError> {
        Ok(self.amap.action_about(&self.action_centre()?, q))
    }

    /// With learned steering: filter the command of the steering entries `a` into the episode's
    /// state (the centre of this step's action then follows it). Checks the entries are finite.
    fn steer(&mut self, a: &[f32]) -> Result<(), EnvError> {
        if let Some((i, v)) = a.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(EnvError::NonFiniteAction { index: 18 + i, value: *v });
        }
        self.episode.as_ref().ok_or(EnvError::NotReset)?;
        if let Some(g) = self.gait.as_mut() {
            g.steer(a);
        }
        Ok(())
    }

    /// The gait's clock ticks; with terrain following it records the feet that stand now and
    /// sets the next targets' lift.
    fn advance_gait(&mut self) {
        let feet = self.gait.as_ref().filter(|g| g.follows_terrain()).map(|_| self.feet());
        if let Some(g) = self.gait.as_mut() {
            g.advance(feet.as_ref());
        }
    }

    /// Where the feet's soles and the torso are now, in the world frame, and the torso's heading:
    /// what a robot's leg odometry would report to terrain following.
    pub fn feet(&self) -> Feet {
        let (data, r) = (self.sim.data(), self.spec.foot_radius);
        let soles = self.sim.indices().foot_geoms.map(|g| {
            let p = data.geom_xpos()[g];
            [p[0], p[1], p[2] - r]
        });
        Feet { soles, torso: self.sim.torso_pos(), yaw: rpy(self.sim.torso_quat())[2] }
    }

    fn observe(&mut self, out: &mut [f32]) {
        let phase = self.gait.as_ref().map(GaitDriver::phase);
        let dt = self.dt();
        let ep = self.episode.as_mut().expect("observe runs inside an episode");
        let sim = &self.sim;
        let idx = sim.indices();
        let quat = relative_to_heading(sim.torso_quat(), ep.yaw0);
        let mut p = Proprio {
            position: sim.torso_pos(),
            orientation: quat,
            lin_vel: sim.sensor::<3>(idx.imu_adr[3]),
            ang_vel: sim.sensor::<3>(idx.imu_adr[1]),
            joint_pos: sim.joint_angles(),
            joint_vel: sim.joint_velocities(),
            lin_vel_est: [0.0; 3],
            joint_err: [0.0; 18],
        };
        p.joint_pos.iter_mut().zip(self.amap.neutral()).for_each(|(q, q0)| *q -= q0);
        add_noise(&self.cfg.obs.noise, &mut p, &mut ep.rng);
        self.rand.corrupt(&mut p, dt);
        // From the encoders as read (noise and quantisation included): what the robot computes.
        if self.cfg.obs.joint_error_scale.is_some() {
            let neutral = self.amap.neutral();
            for (j, e) in p.joint_err.iter_mut().enumerate() {
                *e = ep.prev_targets[j] - neutral[j] - p.joint_pos[j];
            }
        }
        if let Some(odo) = ep.odometry.as_mut() {
            p.lin_vel_est = odometry_step(odo, &self.spec, &p, self.amap.neutral(), self.gait.is_some(), dt);
        }
        // The reflex reads the orientation as observed (noise included): it is blind too.
        let (mut prior_obs, mut n) = ([0.0; 2 + REFLEX_OBS + PRIVILEGED_DIM], 0);
        if let Some(ph) = phase {
            prior_obs[..2].copy_from_slice(&ph);
            n = 2;
        }
        if let Some(r) = ep.reflex.as_mut() {
            r.update(ep.step as f64 * dt, dt, p.orientation);
            prior_obs[n..n + REFLEX_OBS].copy_from_slice(&r.observation());
            n += REFLEX_OBS;
        }
        if self.cfg.obs.privileged {
            let (data, r) = (sim.data(), self.spec.foot_radius);
            let soles = idx.foot_geoms.map(|g| {
                let q = data.geom_xpos()[g];
                [q[0], q[1], q[2] - r]
            });
            let body = BodyState { pos: sim.torso_pos(), yaw: rpy(sim.torso_quat())[2], soles };
            let reach = self.cfg.obs.privileged_reach_m;
            write_privileged(&self.terrain, &body, reach, &mut prior_obs[n..n + PRIVILEGED_DIM]);
            n += PRIVILEGED_DIM;
        }
        let prev = &ep.prev_action[..self.act_dim];
        write_obs(&self.cfg.obs, &self.layout, &p, prev, self.cfg.v_target, &prior_obs[..n], out);
        // A diverged state must not poison the learner: non-finite readings become 0 (the
        // episode is terminated, so the value is never bootstrapped from).
        out.iter_mut().filter(|v| !v.is_finite()).for_each(|v| *v = 0.0);
    }
}
