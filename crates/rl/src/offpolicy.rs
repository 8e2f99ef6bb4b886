//! The off-policy training loop shared by SAC and TD3 (Algorithm 1, lines 3–20).
//!
//! Each call of [`OffPolicyTrainer::run`] advances a given number of vector steps: act
//! (uniform random actions before `learning_starts`, unless `warmup = "policy"`), step all
//! envs, store every transition (with the final observation of ended episodes as `s'`), then
//! run `updates_per_step × num_envs` gradient steps on uniform minibatches. The caller drives the
//! loop in chunks and checkpoints/evaluates between them; a hook sees every episode end and
//! every update's losses and may stop the run.

use crate::env::{StepBatch, VecEnv};
use crate::loop_time::{timed, LoopTime};
use crate::mirror::Mirror;
use crate::replay::{Batch, ReplayBuffer};
use crate::RlError;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::ops::ControlFlow;

pub use crate::replay_config::{ReplayConfig, Warmup};

/// Why [`OffPolicyTrainer::new`] failed.
#[derive(Debug, thiserror::Error)]
pub enum OffPolicyInitError<E: std::error::Error + 'static> {
    /// The replay config does not fit the env.
    #[error(transparent)]
    Config(#[from] RlError),
    /// The env's reset failed.
    #[error(transparent)]
    Env(E),
}

/// What an off-policy learner exposes to the shared loop.
pub trait OffPolicyAgent {
    /// Per-update metrics.
    type Losses;
    /// Exploration actions for `n` rows of `obs` into `out` (`[n, act_dim]`, in `[-1, 1]`).
    fn act_explore(&mut self, obs: &[f32], n: usize, out: &mut [f32]);
    /// Env `env` starts an episode after `env_steps` transitions (before its first
    /// [`Self::act_explore`] row): exploration noise with memory begins afresh. Default: nothing.
    fn episode_start(&mut self, _env: usize, _env_steps: u64) {}
    /// One gradient step on a minibatch.
    fn update(&mut self, batch: &Batch) -> Self::Losses;
    /// The learner's random generator (random warm-up actions, minibatch sampling).
    fn rng(&mut self) -> &mut ChaCha8Rng;
}

/// Something that maps observations to deterministic actions (evaluation, export).
pub trait Policy {
    /// Deterministic actions for `n` rows of `obs` into `out` (`[n, act_dim]`).
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]);

    /// Forget what a policy with memory remembers (call at every episode start). Default: none.
    fn reset_memory(&mut self) {}
}

impl<P: Policy + ?Sized> Policy for &mut P {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        (**self).act_deterministic(obs, n, out);
    }

    fn reset_memory(&mut self) {
        (**self).reset_memory();
    }
}

/// An event reported to the hook.
#[derive(Debug)]
pub enum TrainEvent<'a, L> {
    /// An episode of env `env` ended.
    EpisodeEnd {
        /// Env transitions so far.
        env_steps: u64,
        /// Undiscounted return.
        ret: f32,
        /// Length \[steps\].
        len: u32,
    },
    /// A gradient step happened.
    Update {
        /// Env transitions so far.
        env_steps: u64,
        /// Gradient steps so far.
        updates: u64,
        /// Its metrics.
        losses: &'a L,
    },
}

/// Loop state that persists between chunks.
#[derive(Clone, Debug)]
pub struct OffPolicyTrainer {
    /// Schedule.
    pub cfg: ReplayConfig,
    /// Replay memory M.
    pub replay: ReplayBuffer,
    /// Env transitions so far.
    pub env_steps: u64,
    /// Gradient steps so far.
    pub updates: u64,
    /// Where the wall-clock time of [`Self::run`] went since this trainer was built (not
    /// checkpointed: a resumed run's driver adds it to the totals it saved).
    pub time: LoopTime,
    obs: Vec<f32>,
    act: Vec<f32>,
    step: StepBatch,
    batch: Batch,
    mirror: Option<MirrorScratch>,
    ep_ret: Vec<f32>,
    ep_len: Vec<u32>,
}

/// The env's reflection and buffers for one mirrored transition.
#[derive(Clone, Debug)]
struct MirrorScratch {
    map: Mirror,
    obs: Vec<f32>,
    act: Vec<f32>,
    next: Vec<f32>,
}

impl MirrorScratch {
    fn push(&mut self, replay: &mut ReplayBuffer, t: (&[f32], &[f32], f32, &[f32], bool, bool)) {
        let (obs, act, rew, next, terminated, truncated) = t;
        self.map.obs.apply(obs, &mut self.obs);
        self.map.act.apply(act, &mut self.act);
        self.map.obs.apply(next, &mut self.next);
        replay.push(&self.obs, &self.act, rew, &self.next, terminated, truncated);
    }
}

impl OffPolicyTrainer {
    /// Allocates the replay buffer and resets `env` with `seed`. With `cfg.mirror` the env's
    /// reflection is taken now; an env without one, or one whose widths do not match, is a
    /// config error.
    pub fn new<E: VecEnv>(
        cfg: ReplayConfig,
        env: &mut E,
        seed: u64,
    ) -> Result<Self, OffPolicyInitError<E::Error>> {
        let (n, o, a) = (env.num_envs(), env.obs_dim(), env.act_dim());
        let mirror = if cfg.mirror {
            let map = Mirror::of_env(env, "replay.mirror")?;
            Some(MirrorScratch { map, obs: vec![0.0; o], act: vec![0.0; a], next: vec![0.0; o] })
        } else {
            None
        };
        let mut obs = vec![0.0; n * o];
        env.reset(seed, &mut obs).map_err(OffPolicyInitError::Env)?;
        Ok(Self {
            mirror,
            replay: ReplayBuffer::new(cfg.buffer_size.max(1), o, a),
            batch: Batch::new(cfg.batch_size.max(1), o, a),
            cfg,
            env_steps: 0,
            updates: 0,
            time: LoopTime::default(),
            obs,
            act: vec![0.0; n * a],
            step: StepBatch::new(n, o),
            ep_ret: vec![0.0; n],
            ep_len: vec![0; n],
        })
    }

    /// Runs `vector_steps` vector steps. Returns `Ok(Break)` if the hook asked to stop.
    pub fn run<E: VecEnv + Send, A: OffPolicyAgent>(
        &mut self,
        agent: &mut A,
        env: &mut E,
        vector_steps: u64,
        hook: &mut dyn FnMut(TrainEvent<'_, A::Losses>) -> ControlFlow<()>,
    ) -> Result<ControlFlow<()>, E::Error> {
        let n = env.num_envs();
        let updates_per_vector_step = self.cfg.updates_per_step * n;
        for _ in 0..vector_steps {
            let mut time = self.time;
            timed(&mut time.act_s, || self.choose_actions(agent, n));
            let stepped = self.env_steps + n as u64;
            let overlap = self.cfg.overlap_env_step && self.may_update(stepped);
            let during = if overlap {
                timed(&mut time.overlapped_s, || {
                    self.step_during_updates(agent, env, (updates_per_vector_step, stepped), hook)
                })?
            } else {
                timed(&mut time.env_s, || env.step(&self.act, &mut self.step))?;
                ControlFlow::Continue(())
            };
            let stored = timed(&mut time.store_s, || {
                let flow = self.store_step(env.obs_dim(), env.act_dim(), hook);
                self.obs.copy_from_slice(&self.step.obs);
                flow
            });
            self.time = time;
            if stored.is_break() || during.is_break() {
                return Ok(ControlFlow::Break(()));
            }
            if !self.cfg.overlap_env_step && self.may_update(self.env_steps) {
                let mut ctx =
                    UpdateCtx { replay: &self.replay, batch: &mut self.batch, updates: &mut self.updates };
                let flow = timed(&mut self.time.update_s, || {
                    ctx.run(agent, updates_per_vector_step, self.env_steps, hook)
                });
                if flow.is_break() {
                    return Ok(ControlFlow::Break(()));
                }
            }
        }
        Ok(ControlFlow::Continue(()))
    }

    /// Whether gradient steps run once `env_steps` transitions have been taken.
    fn may_update(&self, env_steps: u64) -> bool {
        env_steps >= self.cfg.learning_starts && self.replay.len > 0
    }

    /// Uniform random actions before `learning_starts` (unless `warmup` gives the agent
    /// those steps too), the agent's exploration after.
    fn choose_actions<A: OffPolicyAgent>(&mut self, agent: &mut A, n: usize) {
        for (i, _) in self.ep_len.iter().enumerate().filter(|(_, &len)| len == 0) {
            agent.episode_start(i, self.env_steps);
        }
        if self.env_steps < self.cfg.learning_starts && self.cfg.warmup == Warmup::Uniform {
            let rng = agent.rng();
            self.act.iter_mut().for_each(|v| *v = rng.gen_range(-1.0..1.0));
        } else {
            agent.act_explore(&self.obs, n, &mut self.act);
        }
    }

    /// Steps `env` on a scoped thread while `count` gradient steps run on this one (sampling
    /// the replay as it was before this step); `stepped` is the env-step count after this step.
    fn step_during_updates<E: VecEnv + Send, A: OffPolicyAgent>(
        &mut self,
        agent: &mut A,
        env: &mut E,
        (count, stepped): (usize, u64),
        hook: &mut dyn FnMut(TrainEvent<'_, A::Losses>) -> ControlFlow<()>,
    ) -> Result<ControlFlow<()>, E::Error> {
        let (act, step) = (&self.act, &mut self.step);
        let mut ctx = UpdateCtx { replay: &self.replay, batch: &mut self.batch, updates: &mut self.updates };
        std::thread::scope(|s| {
            let stepping = s.spawn(move || env.step(act, step));
            let flow = ctx.run(agent, count, stepped, hook);
            match stepping.join() {
                Ok(result) => result.map(|()| flow),
                Err(panic) => std::panic::resume_unwind(panic),
            }
        })
    }

    /// Stores the transitions just stepped (and their mirror images) and reports ended episodes.
    fn store_step<L>(
        &mut self,
        o: usize,
        a: usize,
        hook: &mut dyn FnMut(TrainEvent<'_, L>) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        for i in 0..self.ep_ret.len() {
            let s = &self.step;
            let next = if s.done(i) { &s.final_obs[i * o..(i + 1) * o] } else { &s.obs[i * o..(i + 1) * o] };
            let (obs_i, act_i) = (&self.obs[i * o..(i + 1) * o], &self.act[i * a..(i + 1) * a]);
            let t = (obs_i, act_i, s.reward[i], next, s.terminated[i], s.truncated[i]);
            self.replay.push(t.0, t.1, t.2, t.3, t.4, t.5);
            if let Some(m) = self.mirror.as_mut() {
                m.push(&mut self.replay, t);
            }
            self.ep_ret[i] += s.reward[i];
            self.ep_len[i] += 1;
            self.env_steps += 1;
            if s.done(i) {
                let ev = TrainEvent::EpisodeEnd {
                    env_steps: self.env_steps,
                    ret: self.ep_ret[i],
                    len: self.ep_len[i],
                };
                (self.ep_ret[i], self.ep_len[i]) = (0.0, 0);
                if hook(ev).is_break() {
                    return ControlFlow::Break(());
                }
            }
        }
        ControlFlow::Continue(())
    }
}

/// What the gradient steps of one vector step touch (apart from the envs' buffers).
struct UpdateCtx<'a> {
    replay: &'a ReplayBuffer,
    batch: &'a mut Batch,
    updates: &'a mut u64,
}

impl UpdateCtx<'_> {
    /// `count` gradient steps on uniform minibatches; events report `env_steps` transitions.
    fn run<A: OffPolicyAgent>(
        &mut self,
        agent: &mut A,
        count: usize,
        env_steps: u64,
        hook: &mut dyn FnMut(TrainEvent<'_, A::Losses>) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        for _ in 0..count {
            self.replay.sample(agent.rng(), self.batch);
            let losses = agent.update(self.batch);
            *self.updates += 1;
            let ev = TrainEvent::Update { env_steps, updates: *self.updates, losses: &losses };
            if hook(ev).is_break() {
                return ControlFlow::Break(());
            }
        }
        ControlFlow::Continue(())
    }
}

/// Mean and per-episode undiscounted returns of `episodes` deterministic episodes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EvalResult {
    /// Mean return.
    pub mean_return: f32,
    /// Per-episode returns.
    pub returns: Vec<f32>,
}

/// Runs `policy` deterministically until `episodes` episodes have ended (first to end count).
pub fn evaluate<E: VecEnv>(
    policy: &mut dyn Policy,
    env: &mut E,
    episodes: usize,
    seed: u64,
) -> Result<EvalResult, E::Error> {
    let (n, o, a) = (env.num_envs(), env.obs_dim(), env.act_dim());
    let mut obs = vec![0.0; n * o];
    let mut act = vec![0.0; n * a];
    let mut step = StepBatch::new(n, o);
    let mut ret = vec![0.0f32; n];
    let mut returns = Vec::with_capacity(episodes);
    env.reset(seed, &mut obs)?;
    while returns.len() < episodes {
        policy.act_deterministic(&obs, n, &mut act);
        env.step(&act, &mut step)?;
        for i in 0..n {
            ret[i] += step.reward[i];
            if step.done(i) && returns.len() < episodes {
                returns.push(ret[i]);
                ret[i] = 0.0;
            }
        }
        obs.copy_from_slice(&step.obs);
    }
    let mean_return = returns.iter().sum::<f32>() / returns.len().max(1) as f32;
    Ok(EvalResult { mean_return, returns })
}

impl crate::checkpoint::Checkpoint for OffPolicyTrainer {
    /// Counters only; pass `&trainer.replay` as another part to keep the replay buffer.
    fn save(&self, w: &mut crate::checkpoint::TensorWriter) {
        crate::checkpoint::save_counters(w, self.env_steps, self.updates);
    }

    fn load(
        &mut self,
        r: &crate::checkpoint::TensorReader<'_>,
    ) -> Result<(), crate::checkpoint::CheckpointError> {
        (self.env_steps, self.updates) = crate::checkpoint::load_counters(r)?;
        Ok(())
    }
}
