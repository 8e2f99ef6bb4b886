//! µs per control step of the runtime, against a robot that answers at once (the policy's
//! forward pass, the checks and the servo mapping; no sensor or bus time), and with the
//! policy's gait prior run by the runtime over a body that answers at once.

use crate::actor::Actor;
use crate::controller::Controller;
use crate::gait::Body;
use crate::robot::{Robot, JOINTS};
use hexapod_gait::Feet;
use std::time::Instant;

/// A robot whose sensors always read the same observation, whose gait stays put under any
/// steering and whose servos accept anything.
pub struct FixedRobot {
    /// The observation it reads.
    pub obs: Vec<f32>,
    /// Joint targets sent so far.
    pub sent: usize,
}

impl Robot for FixedRobot {
    type Error = std::io::Error;

    fn joint_ranges(&self) -> [[f64; 2]; JOINTS] {
        [[-3.0, 3.0]; JOINTS]
    }

    fn sense(&mut self, obs: &mut [f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        obs.copy_from_slice(&self.obs);
        centre.fill(0.0);
        Ok(())
    }

    fn steer(&mut self, _steering: &[f32], _centre: &mut [f64; JOINTS]) -> Result<(), Self::Error> {
        Ok(())
    }

    fn actuate(&mut self, _targets: &[f64; JOINTS], _action: &[f32]) -> Result<(), Self::Error> {
        self.sent += 1;
        Ok(())
    }
}

/// A body whose sensors always read the same observation, whose odometry reports the torso
/// 8 mm further along at each read with the soles around it on rolling ground (so that terrain
/// following records footholds), and whose servos accept anything.
pub struct FixedBody {
    /// The observation it reads.
    pub obs: Vec<f32>,
    /// Reads so far.
    pub reads: usize,
    /// Joint targets sent so far.
    pub sent: usize,
}

impl Body for FixedBody {
    type Error = std::io::Error;

    fn joint_ranges(&self) -> [[f64; 2]; JOINTS] {
        [[-3.0, 3.0]; JOINTS]
    }

    fn read(&mut self, obs: &mut [f32]) -> Result<Option<Feet>, Self::Error> {
        obs.copy_from_slice(&self.obs);
        self.reads += 1;
        let x = 0.008 * self.reads as f64;
        let soles = std::array::from_fn(|i| {
            let (ax, ay) = ([0.18, 0.0, -0.18][i % 3], if i < 3 { 0.15 } else { -0.15 });
            [x + ax, ay, 0.01 * (6.0 * (x + ax)).sin()]
        });
        Ok(Some(Feet { soles, torso: [x, 0.0, 0.1], yaw: 0.0 }))
    }

    fn send(&mut self, _targets: &[f64; JOINTS], _action: &[f32]) -> Result<(), Self::Error> {
        self.sent += 1;
        Ok(())
    }
}

/// The observation the benchmark robots read.
pub fn bench_obs(dim: usize) -> Vec<f32> {
    (0..dim).map(|i| ((i as f32) * 0.37).sin() * 0.5).collect()
}

/// Runs `steps` control steps; returns (mean µs per step, median µs over 100-step blocks).
pub fn bench_steps<A: Actor>(c: &mut Controller<A>, steps: usize) -> Result<(f64, f64), String> {
    let mut robot = FixedRobot { obs: bench_obs(c.obs_dim()), sent: 0 };
    bench_on(c, &mut robot, steps)
}

/// [`bench_steps`] on a given robot (a `GaitRobot` over a [`FixedBody`], for one).
pub fn bench_on<A: Actor, R: Robot>(
    c: &mut Controller<A>,
    robot: &mut R,
    steps: usize,
) -> Result<(f64, f64), String> {
    let mut blocks = Vec::new();
    let start = Instant::now();
    for _ in 0..steps.div_ceil(100) {
        let t = Instant::now();
        for _ in 0..100 {
            c.step(robot).map_err(|e| e.to_string())?;
        }
        blocks.push(t.elapsed().as_secs_f64() * 1e6 / 100.0);
    }
    let mean = start.elapsed().as_secs_f64() * 1e6 / (blocks.len() * 100) as f64;
    blocks.sort_by(f64::total_cmp);
    Ok((mean, blocks[blocks.len() / 2]))
}
