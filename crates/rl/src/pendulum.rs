//! Pendulum swing-up, Gymnasium `Pendulum-v1` dynamics, as a [`VecEnv`] for learning tests.
//!
//! State `(θ, θ̇)`, θ = 0 upright. Action `a ∈ [-1, 1]` → torque `u = 2a` [N·m].
//! Dynamics (g = 10, m = 1, l = 1, dt = 0.05 s):
//! `θ̇' = clip(θ̇ + (3g/(2l)·sin θ + 3/(m l²)·u)·dt, −8, 8)`, `θ' = θ + θ̇'·dt`.
//! Reward `−(norm(θ)² + 0.1θ̇² + 0.001u²)`, observation `[cos θ, sin θ, θ̇]`.
//! Start `θ ~ U(−π, π)`, `θ̇ ~ U(−1, 1)`; never terminates, truncated after 200 steps.

use crate::env::{StepBatch, VecEnv};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f32::consts::PI;

/// Episode length \[steps\].
pub const MAX_STEPS: u32 = 200;
const MAX_SPEED: f32 = 8.0;
const MAX_TORQUE: f32 = 2.0;
const DT: f32 = 0.05;
const G: f32 = 10.0;

/// `num_envs` independent pendulums.
#[derive(Clone, Debug)]
pub struct Pendulum {
    th: Vec<f32>,
    thdot: Vec<f32>,
    t: Vec<u32>,
    rngs: Vec<ChaCha8Rng>,
}

/// Never fails.
#[derive(Debug, thiserror::Error)]
#[error("pendulum error")]
pub struct NoError;

fn angle_normalize(x: f32) -> f32 {
    (x + PI).rem_euclid(2.0 * PI) - PI
}

impl Pendulum {
    /// `num_envs` pendulums (call [`VecEnv::reset`] before stepping).
    pub fn new(num_envs: usize) -> Self {
        Self {
            th: vec![0.0; num_envs],
            thdot: vec![0.0; num_envs],
            t: vec![0; num_envs],
            rngs: (0..num_envs).map(|i| ChaCha8Rng::seed_from_u64(i as u64)).collect(),
        }
    }

    fn reset_one(&mut self, i: usize) {
        self.th[i] = self.rngs[i].gen_range(-PI..PI);
        self.thdot[i] = self.rngs[i].gen_range(-1.0..1.0);
        self.t[i] = 0;
    }

    fn write_obs(&self, i: usize, out: &mut [f32]) {
        out[3 * i..3 * i + 3].copy_from_slice(&[self.th[i].cos(), self.th[i].sin(), self.thdot[i]]);
    }
}

impl VecEnv for Pendulum {
    type Error = NoError;

    fn num_envs(&self) -> usize {
        self.th.len()
    }

    fn obs_dim(&self) -> usize {
        3
    }

    fn act_dim(&self) -> usize {
        1
    }

    /// θ → −θ: `[cos θ, −sin θ, −θ̇]`, torque −u; the cost is even in all three.
    fn mirror(&self) -> Option<crate::MirrorMap> {
        Some(crate::MirrorMap { obs: vec![(0, 1.0), (1, -1.0), (2, -1.0)], act: vec![(0, -1.0)] })
    }

    fn reset(&mut self, seed: u64, obs_out: &mut [f32]) -> Result<(), NoError> {
        for i in 0..self.num_envs() {
            self.rngs[i] = ChaCha8Rng::seed_from_u64(seed.wrapping_mul(0x9E37_79B9).wrapping_add(i as u64));
            self.reset_one(i);
            self.write_obs(i, obs_out);
        }
        Ok(())
    }

    fn step(&mut self, actions: &[f32], out: &mut StepBatch) -> Result<(), NoError> {
        for i in 0..self.num_envs() {
            let u = (actions[i].clamp(-1.0, 1.0)) * MAX_TORQUE;
            let (th, thdot) = (self.th[i], self.thdot[i]);
            let cost = angle_normalize(th).powi(2) + 0.1 * thdot * thdot + 0.001 * u * u;
            let new_thdot = (thdot + (3.0 * G / 2.0 * th.sin() + 3.0 * u) * DT).clamp(-MAX_SPEED, MAX_SPEED);
            self.th[i] = th + new_thdot * DT;
            self.thdot[i] = new_thdot;
            self.t[i] += 1;
            out.reward[i] = -cost;
            out.terminated[i] = false;
            out.truncated[i] = self.t[i] >= MAX_STEPS;
            if out.truncated[i] {
                self.write_obs(i, &mut out.final_obs);
                self.reset_one(i);
            }
            self.write_obs(i, &mut out.obs);
        }
        Ok(())
    }
}
