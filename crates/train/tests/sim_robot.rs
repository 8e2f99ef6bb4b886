//! The runtime driving the simulator through the `Robot` trait gives the same episode as
//! `hexapod eval` (the evaluator's episode loop), bit for bit.

use hexapod_env::{EnvConfig, HexapodEnv};
use hexapod_eval::{episode_metrics, EvalFile, MetricParams, Task};
use hexapod_rl::ExportedPolicy;
use hexapod_runtime::{load_policy, Actor, Controller, FlatActor, Robot, ServoMap};
use hexapod_train::evaluate::{eval_episode_seed, obstacle_of, run_episode, PolicyController};
use hexapod_train::sim_robot::SimRobot;
use std::path::PathBuf;

fn walk() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../policies/walk/policy.safetensors")
}

/// The evaluator's config for the shipped walk policy (as `hexapod eval` builds it).
fn eval_config(p: &ExportedPolicy) -> EnvConfig {
    let mut cfg: EnvConfig = serde_json::from_value(p.meta.extra["env"].clone()).expect("env config");
    cfg.termination.pit_entry = false;
    cfg.obstacle_prob = 1.0;
    cfg
}

#[test]
fn the_runtime_driving_the_sim_repeats_the_eval_episode() {
    let seed = eval_episode_seed(2_000_000_000, 0);
    let mut policy = ExportedPolicy::load(&walk()).expect("walk policy");
    let cfg = eval_config(&policy);
    let mut env = HexapodEnv::new(cfg.clone()).expect("env");
    let name = policy.meta.algo.clone();
    let want =
        run_episode(&mut env, &mut PolicyController { policy: &mut policy, name }, seed).expect("episode");

    let mut env = HexapodEnv::new(cfg).expect("env");
    let mut robot = SimRobot::new(&mut env, seed).expect("reset");
    let (exact, servo) = load_policy(&walk(), robot.joint_ranges()).expect("runtime");
    let mut flat = FlatActor::new(&exact);
    let mut c = Controller::with_actor(exact, servo);
    let (mut a, mut worst) = ([0.0f32; 18], 0.0f32);
    while robot.done.is_none() {
        c.step(&mut robot).expect("control step");
        // The robot's allocation-free actor on the same observation.
        let (obs, want, _) = c.last();
        flat.act(obs, &mut a);
        worst = want.iter().zip(&a).map(|(w, g)| (w - g).abs()).fold(worst, f32::max);
    }
    assert!(worst <= 1e-5, "flat actor differs from the engine by {worst}");
    assert_eq!(robot.done.map(|d| d.0), Some(want.trace.fell));
    assert_eq!(robot.rows.len(), want.trace.rows.len());
    assert!(robot.rows.len() > 100, "{} steps", robot.rows.len());
    assert_eq!(robot.rows, want.trace.rows);

    // With randomisation off (the default) the shipped policy still walks the episode its
    // qualifying evaluation recorded, to the last bit.
    let shipped = EvalFile::read(&walk().with_file_name("eval.json")).expect("eval.json");
    let obstacle = obstacle_of(&want.terrain);
    let m = episode_metrics(&want.trace, &obstacle, Task::Walk, &MetricParams::default()).expect("metrics");
    assert_eq!(m, shipped.episodes[0]);
}

#[test]
fn a_servo_map_of_other_scales_is_caught_by_the_sim() {
    let seed = eval_episode_seed(2_000_000_000, 0);
    let policy = ExportedPolicy::load(&walk()).expect("walk policy");
    let mut env = HexapodEnv::new(eval_config(&policy)).expect("env");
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
