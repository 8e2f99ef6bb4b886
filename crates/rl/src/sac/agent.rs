//! The SAC learner: actor, twin critics with targets, temperature, one gradient step per call.
//!
//! Shapes for batch `n`, observation `O`, action `A`: actor `[n, O] → [n, 2A]` (`μ ‖ h`),
//! critics `[n, O + A] → [n, 1]`. One [`Sac::update`] is Algorithm 1 lines 9–18:
//! target ŷ (eq. 5) → critic step (eq. 4) → actor step (eq. 9–10) → temperature step
//! (eq. 11) → Polyak targets.

use super::config::SacConfig;
use super::head::{backward_rows, sample_rows, HeadRows};
use super::update::{actor_objective, alpha_loss, bc_penalty_grad, bc_weight, soft_q_target};
use crate::checkpoint::{Checkpoint, CheckpointError, TensorReader, TensorWriter};
use crate::colored_noise::ColoredNoise;
use crate::critic::{ActorQ, CriticLosses, TwinCritic};
use crate::offpolicy::{OffPolicyAgent, Policy};
use crate::replay::Batch;
use crate::RlError;
use hexapod_nn::tanh_gaussian::{mean_action_row, sample_row};
use hexapod_nn::{Activation, Adam, AdamConfig, NetCache, Network, Threads};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// Metrics of one SAC update (CleanRL names).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct SacLosses {
    /// Critic losses.
    pub critic: CriticLosses,
    /// Actor objective `mean(α log π − min Q)`; this, `alpha_loss` and `log_pi` read 0 while
    /// the actor waits (`actor_delay`).
    pub actor_loss: f32,
    /// Temperature loss (eq. 11).
    pub alpha_loss: f32,
    /// Temperature α after the update.
    pub alpha: f32,
    /// Batch mean of `log π(a|s)`.
    pub log_pi: f32,
    /// The behaviour-cloning pull (`bc`; included in `actor_loss`).
    pub bc_loss: f32,
}

/// Per-update scratch buffers (allocated once per batch size).
#[derive(Clone, Debug)]
pub(crate) struct Scratch {
    eps: Vec<f32>,
    act: Vec<f32>,
    logp: Vec<f32>,
    min_q: Vec<f32>,
    pub(crate) y: Vec<f32>,
    da: Vec<f32>,
    std: Vec<f32>,
    dls_dh: Vec<f32>,
    terms: Vec<f32>,
    act_noise: Vec<f32>,
}

impl Scratch {
    fn new(b: usize, a: usize) -> Self {
        let z = |n: usize| vec![0.0; n];
        Self {
            eps: z(b * a),
            act: z(b * a),
            logp: z(b),
            min_q: z(b),
            y: z(b),
            da: z(b * a),
            std: z(b * a),
            dls_dh: z(b * a),
            terms: z(b * a),
            act_noise: z(a),
        }
    }

    fn rows(&mut self, n: usize, a: usize) -> HeadRows<'_> {
        HeadRows {
            eps: &self.eps[..n * a],
            act: &mut self.act[..n * a],
            logp: &mut self.logp[..n],
            std: &mut self.std[..n * a],
            dls_dh: &mut self.dls_dh[..n * a],
            terms: &mut self.terms[..n * a],
        }
    }
}

/// The SAC learner state.
#[derive(Debug)]
pub struct Sac {
    /// Configuration.
    pub cfg: SacConfig,
    /// Policy network π_φ (`[O] → [2A]`).
    pub actor: Network,
    /// Adam state of the actor.
    pub actor_opt: Adam,
    /// Twin critics and targets.
    pub critics: TwinCritic,
    /// `log α`.
    pub log_alpha: f32,
    /// Adam state of `log α`.
    pub alpha_opt: Adam,
    /// Target entropy H₀.
    pub target_entropy: f32,
    /// Gradient steps taken.
    pub updates: u64,
    /// Random generator (noise ε, warm-up actions, minibatches).
    pub rng: ChaCha8Rng,
    obs_dim: usize,
    act_dim: usize,
    actor_cache: NetCache,
    pub(crate) actor_grads: Vec<f32>,
    act_cache: NetCache,
    pub(crate) s: Scratch,
    threads: Threads,
    noise: Option<ColoredNoise>,
}

impl Sac {
    /// Builds the networks for `obs_dim` observations and `act_dim` actions, on `threads` threads.
    pub fn new(cfg: SacConfig, obs_dim: usize, act_dim: usize, threads: usize) -> Result<Self, RlError> {
        cfg.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
        let b = cfg.replay.batch_size.max(1);
        let actor = cfg.actor.build(obs_dim, 2 * act_dim, Activation::Identity, &mut rng)?;
        let cols = cfg.critic_cols.clone();
        let critics = TwinCritic::with_cols(obs_dim, cols, act_dim, &cfg.critic_hidden, b, cfg.lr, &mut rng)?;
        let s = Scratch::new(b, act_dim);
        Ok(Self {
            actor_opt: Adam::new(actor.num_params(), AdamConfig::with_lr(cfg.actor_lr.unwrap_or(cfg.lr))),
            actor_cache: actor.cache(b),
            actor_grads: vec![0.0; actor.num_params()],
            act_cache: actor.cache(1),
            critics,
            log_alpha: cfg.init_alpha.max(1e-8).ln(),
            alpha_opt: Adam::new(1, AdamConfig::with_lr(cfg.lr)),
            target_entropy: cfg.target_entropy.unwrap_or(-(act_dim as f32)),
            updates: 0,
            rng,
            obs_dim,
            act_dim,
            actor,
            s,
            threads: Threads::new(threads)?,
            noise: cfg
                .exploration
                .colored()
                .then(|| ColoredNoise::new(cfg.exploration.clone(), act_dim, cfg.seed)),
            cfg,
        })
    }

    /// Observation width.
    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    /// Action width.
    pub fn act_dim(&self) -> usize {
        self.act_dim
    }

    /// Temperature α.
    pub fn alpha(&self) -> f32 {
        self.log_alpha.exp()
    }

    /// Actor forward on `obs` (batch cache) and reparameterised sample into `s.act`, `s.logp`.
    fn sample_actions(&mut self, obs: &[f32], n: usize, resample: bool) {
        let a = self.act_dim;
        if resample {
            for e in &mut self.s.eps[..n * a] {
                *e = StandardNormal.sample(&mut self.rng);
            }
        }
        let head = self.actor.forward(obs, n, &mut self.actor_cache);
        sample_rows(head, self.s.rows(n, a), a);
    }

    /// ŷ for the batch into `s.y` (eq. 5).
    fn compute_targets(&mut self, b: &Batch) {
        let (n, alpha) = (b.n, self.alpha());
        self.sample_actions(&b.next_obs, n, true);
        self.critics.set_inputs(&b.next_obs, &self.s.act, n);
        self.critics.target_min(n, &mut self.s.min_q);
        for i in 0..n {
            let g = self.cfg.gamma;
            self.s.y[i] = soft_q_target(b.rew[i], b.terminated[i], self.s.min_q[i], self.s.logp[i], g, alpha);
        }
    }

    /// Actor step (eq. 9–10); returns (actor objective, mean log π, behaviour-cloning pull).
    fn actor_step(&mut self, obs: &[f32], act: &[f32], n: usize) -> (f32, f32, f32) {
        let r = self.actor_loss_grad(obs, act, n, true);
        self.actor_opt.step(&mut self.actor.params, &self.actor_grads);
        r
    }

    /// Actor objective `mean(α log π − min Q)` plus the `bc` pull towards the stored actions
    /// `act`, and its gradient w.r.t. φ into `actor_grads` (eq. 10); `resample = false` reuses
    /// the previous noise ε (finite-difference tests). The pull's weight scales with the mean |ŷ|
    /// of the last targets, which do not depend on φ.
    pub(crate) fn actor_loss_grad(
        &mut self,
        obs: &[f32],
        act: &[f32],
        n: usize,
        resample: bool,
    ) -> (f32, f32, f32) {
        let (a, alpha) = (self.act_dim, self.alpha());
        let w = self.bc_weight(n);
        self.sample_actions(obs, n, resample);
        self.critics.set_inputs(obs, &self.s.act, n);
        // ∂L/∂a = −(1/n)·∂min Q/∂a ; ∂L/∂log π = α/n.
        let mean_q = self.critics.action_grad(n, ActorQ::Min, -1.0 / n as f32, &mut self.s.da);
        let mean_logp = self.s.logp[..n].iter().sum::<f32>() / n as f32;
        let gp = alpha / n as f32;
        let (head, d_head) = self.actor.output_and_grad_mut(&mut self.actor_cache, n);
        let da = std::mem::take(&mut self.s.da);
        backward_rows(&self.s.rows(n, a), &da, gp, d_head, a);
        self.s.da = da;
        let bc = if w > 0.0 { bc_penalty_grad(head, act, n, a, w, d_head) } else { 0.0 };
        self.actor.backward(obs, n, &mut self.actor_cache, Some(&mut self.actor_grads), None);
        (actor_objective(alpha, mean_logp, mean_q) + bc, mean_logp, bc)
    }

    /// The behaviour-cloning weight of this actor step (0 without `bc`: no pass over the targets).
    fn bc_weight(&self, n: usize) -> f32 {
        if self.cfg.bc == 0.0 {
            return 0.0;
        }
        let k = self.updates.saturating_sub(self.cfg.actor_delay);
        let mean_abs_y = self.s.y[..n].iter().map(|y| y.abs()).sum::<f32>() / n as f32;
        bc_weight(self.cfg.bc, self.cfg.bc_decay, k, mean_abs_y)
    }

    /// Temperature step (eq. 11); returns the loss.
    fn alpha_step(&mut self, mean_logp: f32) -> f32 {
        if !self.cfg.autotune {
            return 0.0;
        }
        let (loss, grad) = alpha_loss(self.log_alpha, mean_logp, self.target_entropy);
        let mut p = [self.log_alpha];
        self.alpha_opt.step(&mut p, &[grad]);
        self.log_alpha = p[0];
        loss
    }

    /// One gradient step (Algorithm 1, lines 9–18) on `batch`.
    pub fn update(&mut self, batch: &Batch) -> SacLosses {
        let threads = std::mem::replace(&mut self.threads, Threads::single());
        let losses = threads.install(|| self.update_inner(batch));
        self.threads = threads;
        losses
    }

    fn update_inner(&mut self, b: &Batch) -> SacLosses {
        if self.s.logp.len() < b.n {
            // A larger batch than configured: grow once instead of failing.
            (self.s, self.actor_cache) = (Scratch::new(b.n, self.act_dim), self.actor.cache(b.n));
            self.critics.ensure_batch(b.n);
        }
        self.compute_targets(b);
        self.critics.set_inputs(&b.obs, &b.act, b.n);
        let critic = self.critics.fit(&self.s.y[..b.n]);
        let (actor_loss, log_pi, bc_loss, alpha_loss) = if self.updates < self.cfg.actor_delay {
            (0.0, 0.0, 0.0, 0.0)
        } else {
            let (actor_loss, log_pi, bc) = self.actor_step(&b.obs, &b.act, b.n);
            (actor_loss, log_pi, bc, self.alpha_step(log_pi))
        };
        self.critics.update_targets(self.cfg.tau);
        self.updates += 1;
        SacLosses { critic, actor_loss, alpha_loss, alpha: self.alpha(), log_pi, bc_loss }
    }

    /// Actions for `n` observation rows: sampled (`deterministic = false`) or `tanh μ`.
    pub fn act(&mut self, obs: &[f32], n: usize, deterministic: bool, out: &mut [f32]) {
        if self.act_cache.batch() < n {
            self.act_cache = self.actor.cache(n);
        }
        let a = self.act_dim;
        let head = self.actor.forward(obs, n, &mut self.act_cache);
        for i in 0..n {
            let (h, o) = (&head[i * 2 * a..(i + 1) * 2 * a], &mut out[i * a..(i + 1) * a]);
            if deterministic {
                mean_action_row(h, o);
            } else {
                let eps = &mut self.s.act_noise;
                match self.noise.as_mut() {
                    Some(noise) => noise.next(i, eps),
                    None => eps.iter_mut().for_each(|e| *e = StandardNormal.sample(&mut self.rng)),
                }
                sample_row(h, eps, o);
            }
        }
    }
}

impl OffPolicyAgent for Sac {
    type Losses = SacLosses;

    fn act_explore(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        self.act(obs, n, false, out);
    }

    fn episode_start(&mut self, env: usize, env_steps: u64) {
        if let Some(noise) = self.noise.as_mut() {
            noise.episode_start(env, env_steps);
        }
    }

    fn update(&mut self, batch: &Batch) -> SacLosses {
        Sac::update(self, batch)
    }

    fn rng(&mut self) -> &mut ChaCha8Rng {
        &mut self.rng
    }
}

impl Policy for Sac {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        self.act(obs, n, true, out);
    }
}

impl Checkpoint for Sac {
    fn save(&self, w: &mut TensorWriter) {
        w.network("actor", &self.actor);
        w.adam("actor_adam", &self.actor_opt);
        self.critics.save(w);
        w.f32("log_alpha", vec![1], &[self.log_alpha]);
        w.adam("alpha_adam", &self.alpha_opt);
        w.u64("sac.updates", &[self.updates]);
        w.rng("sac.rng", &self.rng);
    }

    fn load(&mut self, r: &TensorReader<'_>) -> Result<(), CheckpointError> {
        r.network("actor", &mut self.actor)?;
        r.adam("actor_adam", &mut self.actor_opt)?;
        self.critics.load(r)?;
        let mut la = [0.0];
        r.f32("log_alpha", &[1], &mut la)?;
        self.log_alpha = la[0];
        r.adam("alpha_adam", &mut self.alpha_opt)?;
        self.updates = r.u64("sac.updates", 1)?[0];
        self.rng = r.rng("sac.rng")?;
        Ok(())
    }
}

impl Sac {
    /// Exports the actor alone (see [`crate::export`]); `extra` records the action mapping.
    pub fn export_policy(
        &self,
        path: &std::path::Path,
        extra: serde_json::Value,
    ) -> Result<(), CheckpointError> {
        let norm = None;
        let head = crate::export::PolicyHead::TanhGaussian;
        crate::export::export_actor(
            path,
            "sac",
            head,
            &self.actor,
            self.act_dim,
            &self.cfg.actor,
            norm,
            extra,
            self.cfg.history.clone(),
        )
    }
}

impl SacLosses {
    /// Named scalars for logging (CleanRL names and prefixes).
    pub fn scalars(&self) -> Vec<(&'static str, f32)> {
        vec![
            ("losses/qf1_loss", self.critic.qf1_loss),
            ("losses/qf2_loss", self.critic.qf2_loss),
            ("losses/qf1_values", self.critic.qf1_mean),
            ("losses/actor_loss", self.actor_loss),
            ("losses/alpha_loss", self.alpha_loss),
            ("losses/alpha", self.alpha),
            ("losses/log_pi", self.log_pi),
            ("losses/bc_loss", self.bc_loss),
        ]
    }
}
