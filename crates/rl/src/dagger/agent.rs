//! The student: a tanh-Gaussian actor (the same head and file format as SAC's, so that every
//! tool that runs a SAC policy runs it) fitted to the teacher's actions by Adam.

use super::config::DaggerConfig;
use super::loss::weighted_imitation_loss_grad;
use crate::checkpoint::{Checkpoint, CheckpointError, TensorReader, TensorWriter};
use crate::history::HistoryConfig;
use crate::nets::ActorArch;
use crate::offpolicy::Policy;
use crate::RlError;
use hexapod_nn::tanh_gaussian::mean_action_row;
use hexapod_nn::{Activation, Adam, AdamConfig, NetCache, Network, Threads};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Metrics of one student update.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct DaggerLosses {
    /// Imitation loss of the minibatch, every row weighted alike
    /// ([`super::loss::imitation_loss_grad`]): `near_part + far_part`.
    pub imitation_loss: f32,
    /// The near teacher's rows' share of that loss, `Σ_near err_i / n`: divided by
    /// `near_share` it is their mean error (0 without a near teacher).
    pub near_part: f32,
    /// The other rows' share of it, `Σ_far err_i / n`.
    pub far_part: f32,
    /// Share of the minibatch's rows that the near teacher labelled.
    pub near_share: f32,
    /// The teacher's share β of the executed actions when the step ran.
    pub teacher_share: f32,
}

/// The DAgger student.
#[derive(Debug)]
pub struct Dagger {
    /// Configuration.
    pub cfg: DaggerConfig,
    /// Student network `[O] → [2A]` (`μ ‖ log σ`).
    pub actor: Network,
    /// Adam state of the student.
    pub actor_opt: Adam,
    /// Random generator (β draws, minibatches).
    pub rng: ChaCha8Rng,
    arch: ActorArch,
    history: Option<HistoryConfig>,
    act_dim: usize,
    cache: NetCache,
    act_cache: NetCache,
    pub(crate) grads: Vec<f32>,
    row_err: Vec<f32>,
    threads: Threads,
}

impl Dagger {
    /// A student of architecture `arch` over `obs_dim`-wide rows (ending with `history`'s
    /// window, if any) and `act_dim` actions, on `threads` threads.
    pub fn new(
        cfg: DaggerConfig,
        arch: ActorArch,
        history: Option<HistoryConfig>,
        obs_dim: usize,
        act_dim: usize,
        threads: usize,
    ) -> Result<Self, RlError> {
        cfg.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
        let actor = arch.build(obs_dim, 2 * act_dim, Activation::Identity, &mut rng)?;
        Ok(Self {
            actor_opt: Adam::new(actor.num_params(), AdamConfig::with_lr(cfg.lr)),
            cache: actor.cache(cfg.batch_size),
            act_cache: actor.cache(1),
            grads: vec![0.0; actor.num_params()],
            row_err: vec![],
            rng,
            arch,
            history,
            act_dim,
            actor,
            threads: Threads::new(threads)?,
            cfg,
        })
    }

    /// Action width.
    pub fn act_dim(&self) -> usize {
        self.act_dim
    }

    /// Observation width (the student's rows).
    pub fn obs_dim(&self) -> usize {
        self.actor.in_dim()
    }

    /// Copies `policy`'s actor into the student (e.g. a blind SAC policy, so that distillation
    /// starts from what that policy already does); the Adam state stays fresh. The policy must be
    /// a tanh-Gaussian actor of the student's architecture, widths and window, without
    /// observation normalisation.
    pub fn init_actor(&mut self, policy: &crate::export::ExportedPolicy) -> Result<(), RlError> {
        let shape = crate::actor_file::ActorShape {
            arch: &self.arch,
            history: &self.history,
            obs_dim: self.obs_dim(),
            act_dim: self.act_dim,
        };
        crate::actor_file::copy_actor(policy, &shape, &mut self.actor.params)?;
        Ok(())
    }

    /// The imitation loss of the rows against `target`, weighted by `weights` (one per row),
    /// and its gradient into the student's gradient buffer, without a step (finite-difference
    /// tests).
    pub(crate) fn loss_grad(&mut self, rows: &[f32], target: &[f32], weights: &[f32]) -> f32 {
        let n = weights.len();
        if self.cache.batch() < n {
            self.cache = self.actor.cache(n);
        }
        self.row_err.resize(n, 0.0);
        self.actor.forward(rows, n, &mut self.cache);
        let (head, d_head) = self.actor.output_and_grad_mut(&mut self.cache, n);
        let loss =
            weighted_imitation_loss_grad(head, target, weights, self.act_dim, d_head, &mut self.row_err);
        self.actor.backward(rows, n, &mut self.cache, Some(&mut self.grads), None);
        loss
    }

    /// Each row's error `Σ_j (tanh μ_ij − a*_ij)² / A` in the last update, before its step.
    pub fn row_errors(&self) -> &[f32] {
        &self.row_err
    }

    /// One Adam step on the imitation loss of the rows against the teacher's actions `target`,
    /// each row weighted by its entry of `weights`; returns the weighted loss before the step.
    pub fn update(&mut self, rows: &[f32], target: &[f32], weights: &[f32]) -> f32 {
        let threads = std::mem::replace(&mut self.threads, Threads::single());
        let loss = threads.install(|| {
            let loss = self.loss_grad(rows, target, weights);
            decay_weights(&mut self.actor.params, self.cfg.lr * self.cfg.weight_decay);
            self.actor_opt.step(&mut self.actor.params, &self.grads);
            loss
        });
        self.threads = threads;
        loss
    }

    /// Exports the student as a SAC-format policy (tanh-Gaussian head, its window recorded);
    /// `extra` records the action mapping.
    pub fn export_policy(
        &self,
        path: &std::path::Path,
        extra: serde_json::Value,
    ) -> Result<(), CheckpointError> {
        let head = crate::export::PolicyHead::TanhGaussian;
        let (arch, history) = (&self.arch, self.history.clone());
        crate::export::export_actor(
            path,
            "dagger",
            head,
            &self.actor,
            self.act_dim,
            arch,
            None,
            extra,
            history,
        )
    }
}

/// Decoupled weight decay (AdamW, Loshchilov & Hutter 2019, PyTorch's order: before the Adam
/// step): `θ ← (1 − lr·λ) θ`, here `rate` = lr·λ; nothing at 0.
fn decay_weights(params: &mut [f32], rate: f32) {
    if rate > 0.0 {
        params.iter_mut().for_each(|p| *p *= 1.0 - rate);
    }
}

impl Policy for Dagger {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        if self.act_cache.batch() < n {
            self.act_cache = self.actor.cache(n);
        }
        let a = self.act_dim;
        let head = self.actor.forward(obs, n, &mut self.act_cache);
        for i in 0..n {
            mean_action_row(&head[i * 2 * a..(i + 1) * 2 * a], &mut out[i * a..(i + 1) * a]);
        }
    }
}

impl Checkpoint for Dagger {
    fn save(&self, w: &mut TensorWriter) {
        w.network("actor", &self.actor);
        w.adam("actor_adam", &self.actor_opt);
        w.rng("dagger.rng", &self.rng);
    }

    fn load(&mut self, r: &TensorReader<'_>) -> Result<(), CheckpointError> {
        r.network("actor", &mut self.actor)?;
        r.adam("actor_adam", &mut self.actor_opt)?;
        self.rng = r.rng("dagger.rng")?;
        Ok(())
    }
}
