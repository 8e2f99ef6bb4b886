//! The control step allocates nothing, refuses a tampered policy, and reports bad values as
//! errors.

use hexapod_runtime::bench::FixedRobot;
use hexapod_runtime::{Controller, Robot, StepError, JOINTS};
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

fn robot(c: &Controller) -> FixedRobot {
    FixedRobot { obs: (0..c.obs_dim()).map(|i| (i as f32 * 0.1).cos()).collect(), sent: 0 }
}

#[test]
fn a_control_step_allocates_nothing() {
    let mut c = Controller::load(&walk(), [[-3.0, 3.0]; JOINTS]).expect("walk policy");
    let mut r = robot(&c);
    c.step(&mut r).expect("first step");
    let before = ALLOCS.with(Cell::get);
    for _ in 0..500 {
        c.step(&mut r).expect("step");
    }
    let after = ALLOCS.with(Cell::get);
    assert_eq!(after - before, 0, "allocations in 500 steps");
    assert_eq!(r.sent, 501);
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
    let path = std::env::temp_dir().join(format!("hexapod-runtime-{}.safetensors", std::process::id()));
    std::fs::write(&path, &bytes).expect("write");
    let err = Controller::load(&path, [[-3.0, 3.0]; JOINTS]).err().expect("tampered");
    assert!(err.to_string().contains("checksum"), "{err}");
    std::fs::remove_file(&path).ok();
}
