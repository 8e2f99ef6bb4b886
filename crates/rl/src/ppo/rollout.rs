//! Rollout collection over many parallel envs, and the PPO training loop.
//!
//! Storage is env-major (row `k = i·T + t` for env `i`, step `t`) so that GAE runs over
//! contiguous slices. A time-limit truncation is bootstrapped by adding `γ·V(s_final)` to the
//! step's reward before GAE treats the step as the end of the episode.

use super::agent::{Ppo, PpoLosses};
use super::loss::gae;
use crate::env::{StepBatch, VecEnv};
use crate::offpolicy::TrainEvent;
use std::ops::ControlFlow;

/// One iteration's transitions.
#[derive(Clone, Debug)]
pub struct Rollout {
    /// Envs.
    pub num_envs: usize,
    /// Steps per env.
    pub num_steps: usize,
    /// Observation width.
    pub obs_dim: usize,
    /// Normalised observations `[N·T, O]`.
    pub obs: Vec<f32>,
    /// Unclipped sampled actions `[N·T, A]`.
    pub act: Vec<f32>,
    /// Behaviour log-probs `[N·T]`.
    pub logp: Vec<f32>,
    /// Rewards (scaled, truncation bootstrap folded in) `[N·T]`.
    pub rew: Vec<f32>,
    /// Values `V(s_t)` `[N·T]`.
    pub val: Vec<f32>,
    /// Episode ended at this step `[N·T]`.
    pub done: Vec<bool>,
    /// GAE advantages `[N·T]`.
    pub adv: Vec<f32>,
    /// Returns `Â + V` `[N·T]`.
    pub ret: Vec<f32>,
}

impl Rollout {
    /// Buffers for `num_envs × num_steps` transitions.
    pub fn new(num_envs: usize, num_steps: usize, obs_dim: usize, act_dim: usize) -> Self {
        let n = num_envs * num_steps;
        Self {
            num_envs,
            num_steps,
            obs_dim,
            obs: vec![0.0; n * obs_dim],
            act: vec![0.0; n * act_dim],
            logp: vec![0.0; n],
            rew: vec![0.0; n],
            val: vec![0.0; n],
            done: vec![false; n],
            adv: vec![0.0; n],
            ret: vec![0.0; n],
        }
    }

    /// Transitions held.
    pub fn len(&self) -> usize {
        self.logp.len()
    }

    /// Whether empty.
    pub fn is_empty(&self) -> bool {
        self.logp.is_empty()
    }
}

/// Per-step scratch of the collector.
#[derive(Clone, Debug)]
struct StepScratch {
    obs: Vec<f32>,
    xn: Vec<f32>,
    xf: Vec<f32>,
    act: Vec<f32>,
    clipped: Vec<f32>,
    logp: Vec<f32>,
    val: Vec<f32>,
    final_val: Vec<f32>,
    step: StepBatch,
    ep_ret: Vec<f32>,
    ep_len: Vec<u32>,
}

/// The PPO loop state between iterations.
#[derive(Clone, Debug)]
pub struct PpoTrainer {
    /// Rollout storage.
    pub rollout: Rollout,
    /// Env transitions so far.
    pub env_steps: u64,
    /// Iterations so far.
    pub iterations: u64,
    s: StepScratch,
}

impl PpoTrainer {
    /// Allocates buffers and resets `env` with `seed`.
    pub fn new<E: VecEnv>(ppo: &Ppo, env: &mut E, seed: u64) -> Result<Self, E::Error> {
        let (n, o, a, t) = (env.num_envs(), env.obs_dim(), env.act_dim(), ppo.cfg.num_steps);
        let mut obs = vec![0.0; n * o];
        env.reset(seed, &mut obs)?;
        let s = StepScratch {
            xn: vec![0.0; obs.len()],
            xf: vec![0.0; obs.len()],
            obs,
            act: vec![0.0; n * a],
            clipped: vec![0.0; n * a],
            logp: vec![0.0; n],
            val: vec![0.0; n],
            final_val: vec![0.0; n],
            step: StepBatch::new(n, o),
            ep_ret: vec![0.0; n],
            ep_len: vec![0; n],
        };
        Ok(Self { rollout: Rollout::new(n, t, o, a), env_steps: 0, iterations: 0, s })
    }

    /// Runs `iterations` collect + update iterations.
    pub fn run<E: VecEnv>(
        &mut self,
        ppo: &mut Ppo,
        env: &mut E,
        iterations: u64,
        hook: &mut dyn FnMut(TrainEvent<'_, PpoLosses>) -> ControlFlow<()>,
    ) -> Result<ControlFlow<()>, E::Error> {
        for _ in 0..iterations {
            if self.collect(ppo, env, hook)?.is_break() {
                return Ok(ControlFlow::Break(()));
            }
            self.advantages(ppo);
            let losses = ppo.update(&self.rollout);
            self.iterations += 1;
            let ev =
                TrainEvent::Update { env_steps: self.env_steps, updates: self.iterations, losses: &losses };
            if hook(ev).is_break() {
                return Ok(ControlFlow::Break(()));
            }
        }
        Ok(ControlFlow::Continue(()))
    }

    fn collect<E: VecEnv>(
        &mut self,
        ppo: &mut Ppo,
        env: &mut E,
        hook: &mut dyn FnMut(TrainEvent<'_, PpoLosses>) -> ControlFlow<()>,
    ) -> Result<ControlFlow<()>, E::Error> {
        let (n, o, a, t_max) = (env.num_envs(), env.obs_dim(), env.act_dim(), self.rollout.num_steps);
        let (gamma, scale) = (ppo.cfg.gamma, ppo.cfg.reward_scale);
        let (s, ro) = (&mut self.s, &mut self.rollout);
        for t in 0..t_max {
            if ppo.cfg.normalize_obs {
                ppo.obs_norm.update(&s.obs, n);
            }
            ppo.normalize_into(&s.obs, n, &mut s.xn);
            ppo.sample(&s.xn, n, &mut s.act, &mut s.logp, &mut s.val);
            s.clipped.iter_mut().zip(&s.act).for_each(|(c, v)| *c = v.clamp(-1.0, 1.0));
            env.step(&s.clipped, &mut s.step)?;
            if s.step.truncated.iter().any(|&b| b) {
                ppo.normalize_into(&s.step.final_obs, n, &mut s.xf);
                ppo.values(&s.xf, n, &mut s.final_val);
            }
            for i in 0..n {
                let k = i * t_max + t;
                ro.obs[k * o..(k + 1) * o].copy_from_slice(&s.xn[i * o..(i + 1) * o]);
                ro.act[k * a..(k + 1) * a].copy_from_slice(&s.act[i * a..(i + 1) * a]);
                (ro.logp[k], ro.val[k], ro.done[k]) = (s.logp[i], s.val[i], s.step.done(i));
                let boot = s.step.truncated[i] && !s.step.terminated[i];
                ro.rew[k] = s.step.reward[i] * scale + if boot { gamma * s.final_val[i] } else { 0.0 };
                s.ep_ret[i] += s.step.reward[i];
                s.ep_len[i] += 1;
                self.env_steps += 1;
                if s.step.done(i) {
                    let ev = TrainEvent::EpisodeEnd {
                        env_steps: self.env_steps,
                        ret: s.ep_ret[i],
                        len: s.ep_len[i],
                    };
                    (s.ep_ret[i], s.ep_len[i]) = (0.0, 0);
                    if hook(ev).is_break() {
                        return Ok(ControlFlow::Break(()));
                    }
                }
            }
            s.obs.copy_from_slice(&s.step.obs);
        }
        Ok(ControlFlow::Continue(()))
    }

    /// GAE over each env's slice, bootstrapped with `V(s_T)`.
    fn advantages(&mut self, ppo: &mut Ppo) {
        let (n, t) = (self.rollout.num_envs, self.rollout.num_steps);
        ppo.normalize_into(&self.s.obs, n, &mut self.s.xn);
        ppo.values(&self.s.xn, n, &mut self.s.val);
        let (g, l) = (ppo.cfg.gamma, ppo.cfg.gae_lambda);
        let ro = &mut self.rollout;
        for i in 0..n {
            let r = i * t..(i + 1) * t;
            let (adv, ret) = (&mut ro.adv[r.clone()], &mut ro.ret[r.clone()]);
            gae(&ro.rew[r.clone()], &ro.val[r.clone()], &ro.done[r], self.s.val[i], g, l, adv, ret);
        }
    }
}

impl crate::checkpoint::Checkpoint for PpoTrainer {
    /// Counters (the rollout is rebuilt from the env on resume).
    fn save(&self, w: &mut crate::checkpoint::TensorWriter) {
        w.u64("trainer.counters", &[self.env_steps, self.iterations]);
    }

    fn load(
        &mut self,
        r: &crate::checkpoint::TensorReader<'_>,
    ) -> Result<(), crate::checkpoint::CheckpointError> {
        let c = r.u64("trainer.counters", 2)?;
        (self.env_steps, self.iterations) = (c[0], c[1]);
        Ok(())
    }
}
