//! The control step allocates nothing (memoryless and history policies), refuses a tampered
//! policy and one whose action width its metadata does not explain, and reports bad values as
//! errors.

use hexapod_nn::Activation;
use hexapod_rl::{export_policy, ExportedPolicy};
use hexapod_runtime::bench::{FixedBody, FixedRobot};
use hexapod_runtime::{Controller, GaitRobot, Robot, StepError, JOINTS};
use rand::SeedableRng;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::PathBuf;

/// Counts the allocations of the thread that asks (other tests run on other threads).
struct Counting;

thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.with(|a| a.set(a.get() + 1));
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn walk() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../policies/walk/policy.safetensors")
}

fn blind() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../policies/blind/policy.safetensors")
}

fn temp_policy(tag: &str) -> PathBuf {
    std::env::temp_dir().join(format!("hexapod-runtime-{tag}-{}.safetensors", std::process::id()))
}

fn robot(c: &Controller) -> FixedRobot {
    FixedRobot { obs: (0..c.obs_dim()).map(|i| (i as f32 * 0.1).cos()).collect(), sent: 0 }
}

/// Allocations of 500 control steps after a first one (which may size lazily).
fn allocations_of_500_steps(policy: &std::path::Path) -> usize {
    let mut c = Controller::load(policy, [[-3.0, 3.0]; JOINTS]).expect("policy");
    let mut r = robot(&c);
    c.step(&mut r).expect("first step");
    let before = ALLOCS.with(Cell::get);
    for k in 0..500 {
        if k == 250 {
            c.reset();
        }
        c.step(&mut r).expect("step");
    }
    let after = ALLOCS.with(Cell::get);
    assert_eq!(r.sent, 501);
    after - before
}

#[test]
fn a_control_step_allocates_nothing() {
    assert_eq!(allocations_of_500_steps(&walk()), 0, "allocations in 500 steps");
}

#[test]
fn a_history_policy_step_with_steering_allocates_nothing() {
    let c = Controller::load(&blind(), [[-3.0, 3.0]; JOINTS]).expect("blind policy");
    assert_eq!((c.obs_dim(), c.act_dim()), (95, 21), "one frame in, 18 residuals + 3 steering out");
    assert_eq!(allocations_of_500_steps(&blind()), 0, "allocations in 500 steps");
}

#[test]
fn a_step_with_the_runtime_running_the_gait_allocates_nothing() {
    let path = blind();
    let policy = ExportedPolicy::load(&path).expect("blind policy");
    let mut c = Controller::load(&path, [[-3.0, 3.0]; JOINTS]).expect("blind policy");
    let body = FixedBody { obs: robot(&c).obs, reads: 0, sent: 0 };
    let mut r = GaitRobot::new(body, &policy, &path).expect("the policy's gait");
    assert!(r.gait().follows_terrain(), "the blind policy's gait follows the terrain");
    c.step(&mut r).expect("first step");
    let before = ALLOCS.with(Cell::get);
    for k in 0..500 {
        if k == 250 {
            c.reset();
            r.reset(0.5);
        }
        c.step(&mut r).expect("step");
    }
    let after = ALLOCS.with(Cell::get);
    assert_eq!((r.body().sent, r.gait().steps()), (501, 249), "a reset at step 250 restarts the clock");
    assert_eq!(after - before, 0, "allocations in 500 steps");
}

#[test]
fn bad_values_are_errors_not_panics() {
    let mut c = Controller::load(&walk(), [[-3.0, 3.0]; JOINTS]).expect("walk policy");
    let mut r = robot(&c);
    r.obs[7] = f32::NAN;
    let err = c.step(&mut r).expect_err("NaN observation");
    assert!(matches!(err, StepError::NonFiniteObservation { index: 7 }), "{err}");
    assert_eq!(r.sent, 0);

    struct Broken;
    impl Robot for Broken {
        type Error = std::io::Error;
        fn joint_ranges(&self) -> [[f64; 2]; JOINTS] {
            [[-1.0, 1.0]; JOINTS]
        }
        fn sense(&mut self, _: &mut [f32], _: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
            Err(std::io::Error::other("IMU timeout"))
        }
        fn steer(&mut self, _: &[f32], _: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
            Ok(())
        }
        fn actuate(&mut self, _: &[f64; JOINTS], _: &[f32]) -> Result<(), Self::Error> {
            Ok(())
        }
    }
    let err = c.step(&mut Broken).expect_err("sensor failure");
    assert!(err.to_string().contains("IMU timeout"), "{err}");
}

#[test]
fn a_tampered_policy_does_not_load() {
    let mut bytes = std::fs::read(walk()).expect("read");
    let n = bytes.len();
    bytes[n - 4] ^= 0x40;
    let path = temp_policy("tampered");
    std::fs::write(&path, &bytes).expect("write");
    let err = Controller::load(&path, [[-3.0, 3.0]; JOINTS]).err().expect("tampered");
    assert!(err.to_string().contains("checksum"), "{err}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn an_action_width_the_metadata_does_not_explain_is_refused() {
    const FIELD: &str = "extra.env.gait_prior.steer.enabled";
    // 21 actions recorded without steering.
    let p = ExportedPolicy::load(&blind()).expect("blind policy");
    let mut meta = p.meta.clone();
    meta.extra["env"]["gait_prior"]["steer"]["enabled"] = false.into();
    let path = temp_policy("no-steer");
    export_policy(&path, &meta, &p.actor, p.norm.as_ref()).expect("write");
    let err = Controller::load(&path, [[-3.0, 3.0]; JOINTS]).err().expect("21 without steering");
    let msg = err.to_string();
    assert!(msg.contains(&path.display().to_string()) && msg.contains(FIELD), "{msg}");
    assert!(msg.contains("act_dim 21"), "{msg}");
    std::fs::remove_file(&path).ok();

    // 19 actions, neither the servos alone nor with the steering entries.
    let p = ExportedPolicy::load(&walk()).expect("walk policy");
    let mut meta = p.meta.clone();
    meta.act_dim = 19;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let actor = meta.actor.build(meta.obs_dim, 2 * 19, Activation::Identity, &mut rng).expect("actor");
    let path = temp_policy("act19");
    export_policy(&path, &meta, &actor, p.norm.as_ref()).expect("write");
    let err = Controller::load(&path, [[-3.0, 3.0]; JOINTS]).err().expect("19 actions");
    let msg = err.to_string();
    assert!(msg.contains("act_dim 19") && msg.contains(FIELD), "{msg}");
    std::fs::remove_file(&path).ok();
}
