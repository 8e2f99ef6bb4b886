//! Deterministic evaluation episodes on held-out terrain seeds, for learned policies and the
//! scripted tripod gait alike, scored with the evaluator's metrics.

use hexapod_env::vec_env::episode_seed;
use hexapod_env::{EnvConfig, HexapodEnv, StepInfo, TaskKind};
use hexapod_eval::{episode_metrics, EvalFile, MetricParams, Obstacle, Task, Trace, TraceRow};
use hexapod_rl::Policy;
use hexapod_sim::gait::{TripodGait, TripodParams};
use hexapod_sim::robot::RobotSpec;
use hexapod_terrain::{Obstacle as TerrainObstacle, Terrain, TerrainKind};

use crate::TrainError;

/// Something that drives the robot: a learned policy or a scripted gait.
pub trait Controller {
    /// Short name for reports (`sac`, `tripod`, ...).
    fn name(&self) -> String;
    /// Action for observation `obs` at episode time `t` [s] into `out` (18 values).
    fn act(&mut self, env: &HexapodEnv, obs: &[f32], t: f64, out: &mut [f32]) -> Result<(), TrainError>;
    /// A new episode starts: forget any memory. Default: none.
    fn reset(&mut self) {}
}

/// A learned policy, acting deterministically (mean action).
pub struct PolicyController<'a> {
    /// The policy.
    pub policy: &'a mut dyn Policy,
    /// Name for reports.
    pub name: String,
}

impl Controller for PolicyController<'_> {
    fn name(&self) -> String {
        self.name.clone()
    }

    fn act(&mut self, _env: &HexapodEnv, obs: &[f32], _t: f64, out: &mut [f32]) -> Result<(), TrainError> {
        self.policy.act_deterministic(obs, 1, out);
        Ok(())
    }

    fn reset(&mut self) {
        self.policy.reset_memory();
    }
}

/// The scripted tripod gait, open loop, through the same action mapping.
pub struct TripodController {
    gait: TripodGait,
}

impl TripodController {
    /// A tripod controller with `params`.
    pub fn new(params: TripodParams) -> Self {
        Self { gait: TripodGait::new(RobotSpec::jethexa(), params) }
    }
}

impl Controller for TripodController {
    fn name(&self) -> String {
        "tripod".into()
    }

    fn act(&mut self, env: &HexapodEnv, _obs: &[f32], t: f64, out: &mut [f32]) -> Result<(), TrainError> {
        let q = self.gait.targets(t + env.dt()).map_err(|e| TrainError::Controller(e.to_string()))?;
        out.copy_from_slice(&env.action_for_targets(&q)?);
        Ok(())
    }
}

/// The gait prior alone: a zero residual, so the env's prior (with `gait_prior.reflex`, the pit
/// reflex) drives the robot. The scripted baseline of the prior the policies learn around.
pub struct PriorController {
    /// Name for reports.
    pub name: String,
}

impl Controller for PriorController {
    fn name(&self) -> String {
        self.name.clone()
    }

    fn act(&mut self, env: &HexapodEnv, _obs: &[f32], _t: f64, out: &mut [f32]) -> Result<(), TrainError> {
        if env.config().gait_prior.enabled {
            out.fill(0.0);
            return Ok(());
        }
        Err(TrainError::Controller("the prior controller needs an env with gait_prior.enabled".into()))
    }
}

/// The evaluator's view of a generated terrain's obstacles: none, the pit or hill, or on a course terrain all
/// of its obstacles as one [`Obstacle::Course`].
pub fn obstacle_of(t: &Terrain) -> Obstacle {
    let one = |o: &TerrainObstacle| match o {
        TerrainObstacle::Pit(p) => Obstacle::Pit {
            centre: p.centre_m,
            rim_radius: p.rim_radius_m,
            approach_width: p.approach_width_m,
        },
        TerrainObstacle::Hill(h) => {
            Obstacle::Hill { centre: h.centre_m, base_radius: h.base_radius_m, height: h.height_m }
        }
    };
    match (t.kind, t.obstacles.as_slice()) {
        (_, []) => Obstacle::None,
        (TerrainKind::Course, all) => Obstacle::Course { obstacles: all.iter().map(one).collect() },
        (_, [o]) => one(o),
        (_, all) => Obstacle::Course { obstacles: all.iter().map(one).collect() },
    }
}

/// The evaluator's task for an env task.
pub fn eval_task(t: TaskKind) -> Task {
    match t {
        TaskKind::Walk => Task::Walk,
        TaskKind::AvoidPit => Task::AvoidPit,
        TaskKind::AvoidSlope => Task::AvoidSlope,
        TaskKind::Mixed => Task::Mixed,
    }
}

/// One evaluated episode.
pub struct Episode {
    /// Per-step trace.
    pub trace: Trace,
    /// The terrain it ran on.
    pub terrain: Terrain,
    /// Undiscounted return.
    pub ret: f64,
}

/// The evaluator's row of one step's measurements.
pub fn trace_row(i: &StepInfo) -> TraceRow {
    TraceRow {
        t: i.t,
        pos: i.pos,
        rpy: i.rpy,
        speed: i.forward_speed,
        vert_acc: i.vert_acc,
        feet_xy: i.feet_xy,
        ground_z: i.ground_z,
        joints: i.joints,
    }
}

/// Called with the env and the episode time [s] right after reset (t = 0) and after every control
/// step: where a replay records body poses.
pub type StepObserver<'a> = &'a mut dyn FnMut(&mut HexapodEnv, f64);

/// Run one episode from `seed` with `ctrl`.
pub fn run_episode(
    env: &mut HexapodEnv,
    ctrl: &mut dyn Controller,
    seed: u64,
) -> Result<Episode, TrainError> {
    run_episode_observed(env, ctrl, seed, &mut |_, _| {})
}

/// [`run_episode`], calling `observe` after reset and after every step.
pub fn run_episode_observed(
    env: &mut HexapodEnv,
    ctrl: &mut dyn Controller,
    seed: u64,
    observe: StepObserver,
) -> Result<Episode, TrainError> {
    let mut obs = env.reset(seed)?;
    ctrl.reset();
    observe(env, 0.0);
    let start_yaw = hexapod_sim::attitude::rpy(env.sim_mut().torso_quat())[2];
    let mut act = vec![0.0f32; env.act_dim()];
    let (mut rows, mut ret) = (Vec::with_capacity(env.max_steps()), 0.0);
    let mut t = 0.0;
    let fell = loop {
        ctrl.act(env, &obs, t, &mut act)?;
        let s = env.step(&act)?;
        t = s.info.t;
        rows.push(trace_row(&s.info));
        ret += s.reward;
        obs = s.obs;
        observe(env, t);
        if s.terminated || s.truncated {
            break s.terminated;
        }
    };
    let trace = Trace { dt: env.dt(), v_target: env.config().v_target, start_yaw, rows, fell };
    Ok(Episode { trace, terrain: env.terrain().clone(), ret })
}

/// Seed of the k-th evaluation episode under base `seed` (disjoint from training seeds,
/// which are derived from the run's own seed).
pub fn eval_episode_seed(seed: u64, k: usize) -> u64 {
    episode_seed(seed, usize::MAX, k as u64)
}

/// The evaluation protocol's env config. One protocol for every controller, whatever its training
/// used: an early end at the rim would make an entry look like a fall and hide whether the robot
/// got out again, and every evaluation episode has its obstacle.
pub fn eval_config(cfg: &EnvConfig) -> EnvConfig {
    let mut cfg = cfg.clone();
    cfg.termination.pit_entry = false;
    cfg.obstacle_prob = 1.0;
    cfg.curriculum = Default::default();
    cfg
}

/// Evaluate `ctrl` for `episodes` episodes on terrains drawn from `seed`.
pub fn evaluate(
    cfg: &EnvConfig,
    ctrl: &mut dyn Controller,
    seed: u64,
    episodes: usize,
) -> Result<(EvalFile, Vec<Episode>), TrainError> {
    evaluate_observed(cfg, ctrl, seed, episodes, &mut |_, _, _| {})
}

/// [`evaluate`], calling `observe(k, env, t)` after reset and after every step of episode k.
pub fn evaluate_observed(
    cfg: &EnvConfig,
    ctrl: &mut dyn Controller,
    seed: u64,
    episodes: usize,
    observe: &mut dyn FnMut(usize, &mut HexapodEnv, f64),
) -> Result<(EvalFile, Vec<Episode>), TrainError> {
    let cfg = eval_config(cfg);
    let task = eval_task(cfg.task);
    let mut env = HexapodEnv::new(cfg)?;
    let params = MetricParams::default();
    let (mut metrics, mut obstacles) = (Vec::with_capacity(episodes), Vec::with_capacity(episodes));
    let mut eps = Vec::with_capacity(episodes);
    for k in 0..episodes {
        let ep =
            run_episode_observed(&mut env, ctrl, eval_episode_seed(seed, k), &mut |e, t| observe(k, e, t))?;
        let obstacle = obstacle_of(&ep.terrain);
        metrics.push(episode_metrics(&ep.trace, &obstacle, task, &params)?);
        obstacles.push(obstacle);
        eps.push(ep);
    }
    let mut file = EvalFile::new(task, seed, ctrl.name(), params, metrics)?;
    file.controller = Some(ctrl.name());
    file.obstacles = obstacles;
    Ok((file, eps))
}
