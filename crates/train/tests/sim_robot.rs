//! The runtime driving the simulator through the `Robot` trait gives the same episodes as
//! `hexapod eval` (the evaluator's episode loop), bit for bit, for the shipped walk policy and
//! for the shipped blind policy (a history actor with 3 steering entries) on two tasks; the
//! robot's allocation-free actor, fed the same observations, stays within 1e-5 of the
//! engine's actions.

use hexapod_env::{EnvConfig, HexapodEnv, TaskKind};
use hexapod_eval::{EvalFile, TraceRow};
use hexapod_rl::ExportedPolicy;
use hexapod_runtime::{load_policy, Actor, Controller, FlatActor, GaitRobot, Robot, ServoMap, JOINTS};
use hexapod_train::evaluate::{eval_config, eval_episode_seed, evaluate, PolicyController};
use hexapod_train::sim_robot::SimRobotError;
use hexapod_train::sim_robot::{SimBody, SimRobot};
use std::path::PathBuf;

/// The base seed of the shipped policies' qualifying evaluations.
const EVAL_SEED: u64 = 2_000_000_000;

fn shipped(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../policies/{name}/policy.safetensors"))
}

/// The config `hexapod eval --task <task>` hands the evaluator for a policy file
/// (`cmd_eval::with_controller`): its recorded env, and on another task than its own that task's
/// map and episode length. The evaluator then applies [`eval_config`].
fn eval_env(p: &ExportedPolicy, task: TaskKind) -> EnvConfig {
    let trained: EnvConfig = serde_json::from_value(p.meta.extra["env"].clone()).expect("env config");
    match trained.task == task {
        true => trained,
        false => EnvConfig { task, terrain: None, episode_seconds: None, ..trained },
    }
}

/// One runtime episode with the engine's actor, the flat actor acting on the same observations.
struct RuntimeEpisode {
    rows: Vec<TraceRow>,
    fell: Option<bool>,
    /// Largest |Δaction| between the flat actor and the engine.
    worst: f32,
}

/// Drives `episodes` evaluation episodes through the runtime on one env and one controller, reset
/// at each start as the evaluator resets its policy.
fn runtime_episodes(name: &str, cfg: &EnvConfig, episodes: usize) -> Vec<RuntimeEpisode> {
    let mut env = HexapodEnv::new(eval_config(cfg)).expect("env");
    let ranges = SimRobot::new(&mut env, 0).expect("reset").joint_ranges();
    let (exact, servo) = load_policy(&shipped(name), ranges).expect("runtime");
    let mut flat = FlatActor::new(&exact);
    let mut c = Controller::with_actor(exact, servo);
    let mut a = vec![0.0f32; c.act_dim()];
    let mut out = Vec::new();
    for k in 0..episodes {
        c.reset();
        flat.reset();
        let mut robot = SimRobot::new(&mut env, eval_episode_seed(EVAL_SEED, k)).expect("reset");
        let mut worst = 0.0f32;
        while robot.done.is_none() {
            c.step(&mut robot).expect("control step");
            let (obs, want, _) = c.last();
            flat.act(obs, &mut a);
            worst = want.iter().zip(&a).map(|(w, g)| (w - g).abs()).fold(worst, f32::max);
        }
        out.push(RuntimeEpisode { rows: robot.rows, fell: robot.done.map(|d| d.0), worst });
    }
    out
}

/// `hexapod eval`'s first `episodes` episodes of a shipped policy on `task`, and the same
/// episodes driven through the runtime: equal row for row, and the evaluator's metrics equal the
/// shipped qualifying evaluation `eval_file`.
fn check(name: &str, task: TaskKind, episodes: usize, eval_file: &str) {
    let mut policy = ExportedPolicy::load(&shipped(name)).expect("policy");
    let cfg = eval_env(&policy, task);
    let mut ctrl = PolicyController { policy: &mut policy, name: "policy".into() };
    let (file, want) = evaluate(&cfg, &mut ctrl, EVAL_SEED, episodes).expect("eval");
    let got = runtime_episodes(name, &cfg, episodes);
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        assert!(g.worst <= 1e-5, "{name} {task:?} episode {k}: flat actor differs by {}", g.worst);
        assert_eq!(g.fell, Some(w.trace.fell), "{name} {task:?} episode {k}");
        assert!(g.rows.len() > 100, "{name} {task:?} episode {k}: {} steps", g.rows.len());
        assert!(g.rows == w.trace.rows, "{name} {task:?} episode {k}: the runtime's episode differs");
    }
    // With randomisation off (the default) the shipped policy still walks the episodes its
    // qualifying evaluation recorded, to the last bit.
    let dir = shipped(name).with_file_name(eval_file);
    let shipped = EvalFile::read(&dir).expect("shipped eval");
    assert_eq!(file.episodes[..], shipped.episodes[..episodes], "{name} {task:?}");
}

#[test]
fn the_runtime_driving_the_sim_repeats_the_eval_episode() {
    check("walk", TaskKind::Walk, 1, "eval.json");
}

#[test]
fn the_runtime_runs_the_blind_policy_as_the_evaluator_on_avoid_pit() {
    // Two episodes: the second starts after a reset, so a window left over from the first
    // would change it.
    check("blind", TaskKind::AvoidPit, 2, "eval_avoid-pit.json");
}

#[test]
fn the_runtime_runs_the_blind_policy_as_the_evaluator_on_walk() {
    check("blind", TaskKind::Walk, 1, "eval_walk.json");
}

#[test]
fn a_servo_map_of_other_scales_is_caught_by_the_sim() {
    let seed = eval_episode_seed(EVAL_SEED, 0);
    let policy = ExportedPolicy::load(&shipped("walk")).expect("walk policy");
    let mut env = HexapodEnv::new(eval_config(&eval_env(&policy, TaskKind::Walk))).expect("env");
    let mut robot = SimRobot::new(&mut env, seed).expect("reset");
    let mut c = Controller::with_actor(
        FlatActor::new(&policy),
        ServoMap::new([0.3, 0.15, 0.15], robot.joint_ranges()),
    );
    let mut caught = false;
    for _ in 0..50 {
        if let Err(e) = c.step(&mut robot) {
            assert!(e.to_string().contains("runtime target"), "{e}");
            caught = true;
            break;
        }
    }
    assert!(caught, "a wrong coxa scale went unnoticed for 50 steps");
}

/// The simulator with a driver's likely slip: steering entries that never move the centre the
/// residuals ride on (the sensed one stays).
struct StaleCentre<'a>(SimRobot<'a>);

impl Robot for StaleCentre<'_> {
    type Error = SimRobotError;
    fn joint_ranges(&self) -> [[f64; 2]; JOINTS] {
        self.0.joint_ranges()
    }
    fn sense(&mut self, obs: &mut [f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        self.0.sense(obs, centre)
    }
    fn steer(&mut self, _: &[f32], _: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        Ok(())
    }
    fn actuate(&mut self, targets: &[f64; JOINTS], action: &[f32]) -> Result<(), Self::Error> {
        self.0.actuate(targets, action)
    }
}

#[test]
fn a_centre_the_steering_did_not_move_is_caught_by_the_sim() {
    let policy = ExportedPolicy::load(&shipped("blind")).expect("blind policy");
    let mut env = HexapodEnv::new(eval_config(&eval_env(&policy, TaskKind::Walk))).expect("env");
    let robot = SimRobot::new(&mut env, eval_episode_seed(EVAL_SEED, 0)).expect("reset");
    let mut robot = StaleCentre(robot);
    let (exact, servo) = load_policy(&shipped("blind"), robot.joint_ranges()).expect("runtime");
    let mut c = Controller::with_actor(FlatActor::new(&exact), servo);
    // The first action's steering entries already move the gait off the sensed centre.
    let e = c.step(&mut robot).expect_err("a stale centre went unnoticed").to_string();
    assert!(e.contains("runtime target"), "{e}");
}

/// `episodes` evaluation episodes of a shipped policy with the runtime running the gait itself
/// ([`GaitRobot`] over a bare [`SimBody`]): the body checks every target against the env's own
/// mapping (so every centre the gait computed is the env's, bit for bit) and each observation
/// the actor read, gait phase included, equals the env's. `phase_shift` offsets the gait's
/// start phase from the env's (0: none).
fn gait_runtime_episodes(
    name: &str,
    cfg: &EnvConfig,
    episodes: usize,
    phase_shift: f64,
) -> Result<Vec<(Vec<TraceRow>, bool)>, String> {
    let path = shipped(name);
    let policy = ExportedPolicy::load(&path).expect("policy");
    let mut env = HexapodEnv::new(eval_config(cfg)).expect("env");
    let ranges = SimRobot::new(&mut env, 0).expect("reset").joint_ranges();
    let (exact, servo) = load_policy(&path, ranges).expect("runtime");
    let mut c = Controller::with_actor(exact, servo);
    let mut out = Vec::new();
    for k in 0..episodes {
        c.reset();
        let (body, phase0) = SimBody::new(&mut env, eval_episode_seed(EVAL_SEED, k)).expect("reset");
        let mut robot = GaitRobot::new(body, &policy, &path).expect("gait of the policy");
        robot.reset((phase0 + phase_shift).rem_euclid(1.0));
        while robot.body().trace().1.is_none() {
            c.step(&mut robot).map_err(|e| e.to_string())?;
            let read = robot.body().read_obs.last().expect("read");
            let same = c.last().0.iter().zip(read).all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(same, "{name} episode {k}: the observation the actor read differs from the env's");
        }
        let (rows, done) = robot.body().trace();
        out.push((rows.to_vec(), done.is_some_and(|d| d.0)));
    }
    Ok(out)
}

#[test]
fn the_runtime_running_the_gait_itself_repeats_the_blind_eval_episodes() {
    let mut policy = ExportedPolicy::load(&shipped("blind")).expect("policy");
    for (task, episodes) in [(TaskKind::AvoidPit, 2), (TaskKind::Walk, 1)] {
        let cfg = eval_env(&policy, task);
        let mut ctrl = PolicyController { policy: &mut policy, name: "policy".into() };
        let (_, want) = evaluate(&cfg, &mut ctrl, EVAL_SEED, episodes).expect("eval");
        let got = gait_runtime_episodes("blind", &cfg, episodes, 0.0).expect("runtime episodes");
        for (k, ((rows, fell), w)) in got.iter().zip(&want).enumerate() {
            assert!(rows.len() > 100, "{task:?} episode {k}: {} steps", rows.len());
            assert_eq!(*fell, w.trace.fell, "{task:?} episode {k}");
            assert!(*rows == w.trace.rows, "{task:?} episode {k}: the runtime's episode differs");
        }
    }
}

#[test]
fn a_gait_started_at_the_wrong_phase_is_caught_by_the_sim() {
    let policy = ExportedPolicy::load(&shipped("blind")).expect("policy");
    let e = gait_runtime_episodes("blind", &eval_env(&policy, TaskKind::Walk), 1, 0.5)
        .expect_err("a gait half a cycle off went unnoticed");
    assert!(e.contains("runtime target"), "{e}");
}

#[test]
fn a_policy_without_a_gait_prior_is_refused_by_the_gait_robot() {
    let path = shipped("blind");
    let mut policy = ExportedPolicy::load(&path).expect("policy");
    policy.meta.extra["env"]["gait_prior"]["enabled"] = serde_json::Value::Bool(false);
    policy.meta.extra["env"]["gait_prior"]["steer"]["enabled"] = serde_json::Value::Bool(false);
    policy.meta.extra["env"]["gait_prior"]["terrain_follow"] = serde_json::Value::Bool(false);
    let mut env = HexapodEnv::new(eval_config(&eval_env(&policy, TaskKind::Walk))).expect("env");
    let (body, _) = SimBody::new(&mut env, 1).expect("reset");
    let e = GaitRobot::new(body, &policy, &path).err().expect("no gait to run").to_string();
    assert!(e.contains("extra.env.gait_prior.enabled") && e.contains("policy.safetensors"), "{e}");
    policy.meta.extra["control_hz"] = serde_json::Value::Null;
    let (body, _) = SimBody::new(&mut env, 1).expect("reset");
    let e = GaitRobot::new(body, &policy, &path).err().expect("no control rate").to_string();
    assert!(e.contains("extra.control_hz"), "{e}");
}
