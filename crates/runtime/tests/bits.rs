//! The shipped policies give the same action bits on every architecture: the values below are
//! what the x86-64 build computes (the runtime's dot products are plain f64 IEEE arithmetic, so
//! no SGEMM kernel choice enters; `tanh` is the platform's libm), and the aarch64 build —
//! the robot's own computer — must match them (run under qemu-user by scripts/test-aarch64.sh).
//! A policy checked in simulation on a PC then drives the servos with exactly the actions that
//! were checked. Shipping another policy changes its value: take the new one from the x86-64
//! failure message, then check the aarch64 build against it.

use hexapod_runtime::{Controller, Robot, JOINTS};
use std::path::PathBuf;

/// A body whose readings change every step and which hashes every action it is sent (FNV-1a
/// over the bits).
struct Hashing {
    obs_dim: usize,
    lcg: u64,
    hash: u64,
}

impl Robot for Hashing {
    type Error = std::io::Error;

    fn joint_ranges(&self) -> [[f64; 2]; JOINTS] {
        [[-3.0, 3.0]; JOINTS]
    }

    fn sense(&mut self, obs: &mut [f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        assert_eq!(obs.len(), self.obs_dim);
        // An LCG, not `sin`: the inputs must not depend on the platform's libm.
        for o in obs.iter_mut() {
            self.lcg =
                self.lcg.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            *o = ((self.lcg >> 40) as f32 / (1u64 << 24) as f32 - 0.5) * 1.6;
        }
        centre.fill(0.0);
        Ok(())
    }

    fn steer(&mut self, steering: &[f32], _centre: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        self.mix(steering);
        Ok(())
    }

    fn actuate(&mut self, _targets: &[f64; JOINTS], action: &[f32]) -> Result<(), Self::Error> {
        self.mix(action);
        Ok(())
    }
}

impl Hashing {
    fn mix(&mut self, values: &[f32]) {
        for v in values {
            self.hash = (self.hash ^ u64::from(v.to_bits())).wrapping_mul(0x0100_0000_01b3);
        }
    }
}

fn action_hash(policy: &str, steps: usize) -> u64 {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../policies").join(policy);
    let mut c = Controller::load(&path.join("policy.safetensors"), [[-3.0, 3.0]; JOINTS]).expect("policy");
    let mut r = Hashing { obs_dim: c.obs_dim(), lcg: 1, hash: 0xcbf2_9ce4_8422_2325 };
    for _ in 0..steps {
        c.step(&mut r).expect("step");
    }
    r.hash
}

#[test]
fn the_walk_policy_gives_the_same_action_bits_on_every_architecture() {
    assert_eq!(action_hash("walk", 200), 11_881_168_919_719_713_811);
}

#[test]
fn the_blind_policy_gives_the_same_action_bits_on_every_architecture() {
    assert_eq!(action_hash("blind", 200), 10_494_679_009_249_402_867);
}
