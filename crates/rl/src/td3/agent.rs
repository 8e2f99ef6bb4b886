//! The TD3 learner.

use crate::checkpoint::{Checkpoint, CheckpointError, TensorReader, TensorWriter};
use crate::critic::{td_target, ActorQ, CriticLosses, TwinCritic};
use crate::nets::{paper_critic_hidden, ActorArch};
use crate::offpolicy::{OffPolicyAgent, Policy, ReplayConfig};
use crate::replay::Batch;
use crate::RlError;
use hexapod_nn::{polyak, Activation, Adam, AdamConfig, NetCache, Network, Threads};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};

/// TD3 configuration; defaults from Fujimoto et al. 2018 (§6 and the authors' code).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Td3Config {
    /// Replay and update schedule (default as SAC).
    pub replay: ReplayConfig,
    /// Adam learning rate of actor and critics (default 3e-4).
    pub lr: f32,
    /// Discount γ (default 0.99).
    pub gamma: f32,
    /// Polyak τ (default 0.005).
    pub tau: f32,
    /// Target smoothing noise σ̃ in normalised action units (default 0.2).
    pub policy_noise: f32,
    /// Target noise clip c (default 0.5).
    pub noise_clip: f32,
    /// Critic updates per actor/target update (default 2).
    pub policy_delay: u64,
    /// Std of the Gaussian exploration noise in normalised action units (default 0.1; the
    /// paper's public run used none).
    pub exploration_noise: f32,
    /// Actor architecture (default `[256, 256]`).
    pub actor: ActorArch,
    /// Critic hidden widths (default `[64, 256, 256]`).
    pub critic_hidden: Vec<usize>,
    /// Seed.
    pub seed: u64,
}

impl Default for Td3Config {
    fn default() -> Self {
        Self {
            replay: ReplayConfig::default(),
            lr: 3e-4,
            gamma: 0.99,
            tau: 0.005,
            policy_noise: 0.2,
            noise_clip: 0.5,
            policy_delay: 2,
            exploration_noise: 0.1,
            actor: ActorArch::default(),
            critic_hidden: paper_critic_hidden(),
            seed: 1,
        }
    }
}

impl Td3Config {
    /// Rejects out-of-range values (named in the error).
    pub fn validate(&self) -> Result<(), RlError> {
        self.replay.validate()?;
        crate::check_range("lr", self.lr.into(), 0.0, 1.0)?;
        crate::check_range("gamma", self.gamma.into(), 0.0, 1.0)?;
        crate::check_range("tau", self.tau.into(), 0.0, 1.0)?;
        crate::check_range("policy_noise", self.policy_noise.into(), 0.0, 10.0)?;
        crate::check_range("exploration_noise", self.exploration_noise.into(), 0.0, 10.0)?;
        crate::check_range("policy_delay", self.policy_delay as f64, 1.0, f64::MAX)
    }
}

/// Metrics of one TD3 update.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Td3Losses {
    /// Critic losses.
    pub critic: CriticLosses,
    /// `−mean Q_1(s, π(s))` when the actor was updated, else `None`.
    pub actor_loss: Option<f32>,
}

/// The TD3 learner state.
#[derive(Debug)]
pub struct Td3 {
    /// Configuration.
    pub cfg: Td3Config,
    /// Deterministic policy π_φ (`[O] → [A]`, tanh output).
    pub actor: Network,
    /// Target policy π_φ'.
    pub actor_target: Network,
    /// Adam state of the actor.
    pub actor_opt: Adam,
    /// Twin critics and targets.
    pub critics: TwinCritic,
    /// Gradient steps taken.
    pub updates: u64,
    /// Random generator.
    pub rng: ChaCha8Rng,
    act_dim: usize,
    cache: NetCache,
    act_cache: NetCache,
    grads: Vec<f32>,
    act: Vec<f32>,
    y: Vec<f32>,
    da: Vec<f32>,
    threads: Threads,
}

impl Td3 {
    /// Builds the networks for `obs_dim` observations and `act_dim` actions on `threads` threads.
    pub fn new(cfg: Td3Config, obs_dim: usize, act_dim: usize, threads: usize) -> Result<Self, RlError> {
        cfg.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
        let b = cfg.replay.batch_size.max(1);
        let actor = cfg.actor.build(obs_dim, act_dim, Activation::Tanh, &mut rng)?;
        let critics = TwinCritic::new(obs_dim, act_dim, &cfg.critic_hidden, b, cfg.lr, &mut rng)?;
        Ok(Self {
            actor_target: actor.clone(),
            actor_opt: Adam::new(actor.num_params(), AdamConfig::with_lr(cfg.lr)),
            cache: actor.cache(b),
            act_cache: actor.cache(1),
            grads: vec![0.0; actor.num_params()],
            act: vec![0.0; b * act_dim],
            y: vec![0.0; b],
            da: vec![0.0; b * act_dim],
            actor,
            critics,
            updates: 0,
            rng,
            act_dim,
            threads: Threads::new(threads)?,
            cfg,
        })
    }

    fn targets(&mut self, b: &Batch) -> Result<(), rand_distr::NormalError> {
        let n = b.n;
        let noise = Normal::new(0.0, self.cfg.policy_noise.max(0.0))?;
        let next = self.actor_target.forward(&b.next_obs, n, &mut self.cache);
        let c = self.cfg.noise_clip;
        for (a, &mu) in self.act[..n * self.act_dim].iter_mut().zip(next) {
            let e: f32 = noise.sample(&mut self.rng);
            *a = (mu + e.clamp(-c, c)).clamp(-1.0, 1.0);
        }
        self.critics.set_inputs(&b.next_obs, &self.act, n);
        self.critics.target_min(n, &mut self.y);
        for i in 0..n {
            self.y[i] = td_target(b.rew[i], b.terminated[i], self.y[i], self.cfg.gamma);
        }
        Ok(())
    }

    fn actor_step(&mut self, obs: &[f32], n: usize) -> f32 {
        let a = self.actor.forward(obs, n, &mut self.cache);
        self.act[..n * self.act_dim].copy_from_slice(a);
        self.critics.set_inputs(obs, &self.act, n);
        let mean_q = self.critics.action_grad(n, ActorQ::First, -1.0 / n as f32, &mut self.da);
        let na = n * self.act_dim;
        self.actor.output_grad_mut(&mut self.cache)[..na].copy_from_slice(&self.da[..na]);
        self.actor.backward(obs, n, &mut self.cache, Some(&mut self.grads), None);
        self.actor_opt.step(&mut self.actor.params, &self.grads);
        -mean_q
    }

    fn update_inner(&mut self, b: &Batch) -> Td3Losses {
        if self.y.len() < b.n {
            // A larger batch than configured: grow once instead of failing.
            let (n, a) = (b.n, self.act_dim);
            (self.cache, self.act, self.y, self.da) =
                (self.actor.cache(n), vec![0.0; n * a], vec![0.0; n], vec![0.0; n * a]);
            self.critics.ensure_batch(n);
        }
        // Normal::new fails only for a negative or NaN std, which `max(0.0)` excludes.
        let _ = self.targets(b);
        self.critics.set_inputs(&b.obs, &b.act, b.n);
        let critic = self.critics.fit(&self.y[..b.n]);
        self.updates += 1;
        let mut actor_loss = None;
        if self.updates.is_multiple_of(self.cfg.policy_delay.max(1)) {
            actor_loss = Some(self.actor_step(&b.obs, b.n));
            self.critics.update_targets(self.cfg.tau);
            polyak(&mut self.actor_target.params, &self.actor.params, self.cfg.tau);
        }
        Td3Losses { critic, actor_loss }
    }

    /// One gradient step on `batch`.
    pub fn update(&mut self, batch: &Batch) -> Td3Losses {
        let threads = std::mem::replace(&mut self.threads, Threads::single());
        let losses = threads.install(|| self.update_inner(batch));
        self.threads = threads;
        losses
    }

    /// `π(s)` for `n` rows, plus exploration noise if `explore`, clipped to `[-1, 1]`.
    pub fn act(&mut self, obs: &[f32], n: usize, explore: bool, out: &mut [f32]) {
        if self.act_cache.batch() < n {
            self.act_cache = self.actor.cache(n);
        }
        let mu = self.actor.forward(obs, n, &mut self.act_cache);
        out[..mu.len()].copy_from_slice(mu);
        if let (true, Ok(noise)) = (explore, Normal::new(0.0f32, self.cfg.exploration_noise.max(0.0))) {
            for v in &mut out[..mu.len()] {
                *v = (*v + noise.sample(&mut self.rng)).clamp(-1.0, 1.0);
            }
        }
    }
}

impl OffPolicyAgent for Td3 {
    type Losses = Td3Losses;

    fn act_explore(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        self.act(obs, n, true, out);
    }

    fn update(&mut self, batch: &Batch) -> Td3Losses {
        Td3::update(self, batch)
    }

    fn rng(&mut self) -> &mut ChaCha8Rng {
        &mut self.rng
    }
}

impl Policy for Td3 {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        self.act(obs, n, false, out);
    }
}

impl Checkpoint for Td3 {
    fn save(&self, w: &mut TensorWriter) {
        w.network("actor", &self.actor);
        w.network("actor_target", &self.actor_target);
        w.adam("actor_adam", &self.actor_opt);
        self.critics.save(w);
        w.u64("td3.updates", &[self.updates]);
        w.rng("td3.rng", &self.rng);
    }

    fn load(&mut self, r: &TensorReader<'_>) -> Result<(), CheckpointError> {
        r.network("actor", &mut self.actor)?;
        r.network("actor_target", &mut self.actor_target)?;
        r.adam("actor_adam", &mut self.actor_opt)?;
        self.critics.load(r)?;
        self.updates = r.u64("td3.updates", 1)?[0];
        self.rng = r.rng("td3.rng")?;
        Ok(())
    }
}

impl Td3 {
    /// Exports the actor alone (see [`crate::export`]); `extra` records the action mapping.
    pub fn export_policy(
        &self,
        path: &std::path::Path,
        extra: serde_json::Value,
    ) -> Result<(), CheckpointError> {
        let norm = None;
        let head = crate::export::PolicyHead::Tanh;
        crate::export::export_actor(
            path,
            "td3",
            head,
            &self.actor,
            self.act_dim,
            &self.cfg.actor,
            norm,
            extra,
            None,
        )
    }
}

impl Td3Losses {
    /// Named scalars for logging (the actor loss only on delayed-update steps).
    pub fn scalars(&self) -> Vec<(&'static str, f32)> {
        let mut v = vec![
            ("losses/qf1_loss", self.critic.qf1_loss),
            ("losses/qf2_loss", self.critic.qf2_loss),
            ("losses/qf1_values", self.critic.qf1_mean),
        ];
        v.extend(self.actor_loss.map(|l| ("losses/actor_loss", l)));
        v
    }
}
