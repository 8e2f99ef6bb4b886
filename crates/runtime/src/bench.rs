//! µs per control step of the runtime, against a robot that answers at once (the policy's
//! forward pass, the checks and the servo mapping; no sensor or bus time).

use crate::actor::Actor;
use crate::controller::Controller;
use crate::robot::{Robot, JOINTS};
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

/// Runs `steps` control steps; returns (mean µs per step, median µs over 100-step blocks).
pub fn bench_steps<A: Actor>(c: &mut Controller<A>, steps: usize) -> Result<(f64, f64), String> {
    let obs: Vec<f32> = (0..c.obs_dim()).map(|i| ((i as f32) * 0.37).sin() * 0.5).collect();
    let mut robot = FixedRobot { obs, sent: 0 };
    let mut blocks = Vec::new();
    let start = Instant::now();
    for _ in 0..steps.div_ceil(100) {
        let t = Instant::now();
        for _ in 0..100 {
            c.step(&mut robot).map_err(|e| e.to_string())?;
        }
        blocks.push(t.elapsed().as_secs_f64() * 1e6 / 100.0);
    }
    let mean = start.elapsed().as_secs_f64() * 1e6 / (blocks.len() * 100) as f64;
    blocks.sort_by(f64::total_cmp);
    Ok((mean, blocks[blocks.len() / 2]))
}
