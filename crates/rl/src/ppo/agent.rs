//! The PPO learner: Gaussian policy with state-independent log-std, value network, running
//! observation normalisation, minibatch epochs with a global gradient-norm clip.
//!
//! Minibatch loss (CleanRL): `L = mean clip-surrogate − c_ent·mean H + c_v·mean ½(V − R)²`.

use super::config::PpoConfig;
use super::loss::{clipped_surrogate, gaussian_entropy, gaussian_log_prob, gaussian_log_prob_grad};
use super::rollout::Rollout;
use crate::checkpoint::{Checkpoint, CheckpointError, TensorReader, TensorWriter};
use crate::normalize::RunningNorm;
use crate::offpolicy::Policy;
use crate::RlError;
use hexapod_nn::{Activation, Adam, AdamConfig, NetCache, NetSpec, Network};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// Metrics of one PPO iteration (means over minibatches of the last epoch).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PpoLosses {
    /// Clipped surrogate loss.
    pub pg_loss: f32,
    /// Value loss `½(V − R)²`.
    pub v_loss: f32,
    /// Policy entropy.
    pub entropy: f32,
    /// Approximate KL `mean((ρ − 1) − log ρ)`.
    pub approx_kl: f32,
    /// Fraction of samples with `|ρ − 1| > ε`.
    pub clipfrac: f32,
    /// Gradient norm before clipping.
    pub grad_norm: f32,
}

/// Minibatch buffers.
#[derive(Clone, Debug)]
struct Minibatch {
    idx: Vec<usize>,
    obs: Vec<f32>,
    act: Vec<f32>,
    logp: Vec<f32>,
    adv: Vec<f32>,
    ret: Vec<f32>,
}

/// The PPO learner state.
#[derive(Debug)]
pub struct Ppo {
    /// Configuration.
    pub cfg: PpoConfig,
    /// Policy mean network `[O] → [A]`.
    pub actor: Network,
    /// State-independent log-std `[A]`.
    pub log_std: Vec<f32>,
    /// Value network `[O] → [1]`.
    pub critic: Network,
    /// Observation statistics.
    pub obs_norm: RunningNorm,
    /// Adam states of actor, log-std, critic.
    pub opt: [Adam; 3],
    /// Random generator (action noise, minibatch shuffling).
    pub rng: ChaCha8Rng,
    act_dim: usize,
    grads: [Vec<f32>; 3],
    caches: [NetCache; 2],
    mb: Minibatch,
    norm_buf: Vec<f32>,
}

impl Ppo {
    /// Builds the networks; minibatch buffers are sized for `num_envs × num_steps` rollouts.
    pub fn new(cfg: PpoConfig, obs_dim: usize, act_dim: usize, num_envs: usize) -> Result<Self, RlError> {
        cfg.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
        let mut actor = cfg.actor.build(obs_dim, act_dim, Activation::Identity, &mut rng)?;
        actor.scale_output_layer(0.01);
        let spec = NetSpec::Plain { inp: obs_dim, hidden: cfg.critic_hidden.clone(), out: 1 };
        let critic = Network::new(&spec, Activation::Identity, &mut rng)?;
        let total = cfg.num_steps * num_envs;
        let m = (total / cfg.num_minibatches.max(1)).max(1);
        let adam = |n| Adam::new(n, AdamConfig { eps: cfg.adam_eps, ..AdamConfig::with_lr(cfg.lr) });
        Ok(Self {
            opt: [adam(actor.num_params()), adam(act_dim), adam(critic.num_params())],
            grads: [vec![0.0; actor.num_params()], vec![0.0; act_dim], vec![0.0; critic.num_params()]],
            caches: [actor.cache(m.max(num_envs)), critic.cache(m.max(num_envs))],
            mb: Minibatch {
                idx: (0..total).collect(),
                obs: vec![0.0; m * obs_dim],
                act: vec![0.0; m * act_dim],
                logp: vec![0.0; m],
                adv: vec![0.0; m],
                ret: vec![0.0; m],
            },
            norm_buf: vec![0.0; num_envs * obs_dim],
            log_std: vec![cfg.init_log_std; act_dim],
            obs_norm: RunningNorm::new(obs_dim, cfg.obs_clip),
            actor,
            critic,
            rng,
            act_dim,
            cfg,
        })
    }

    /// Writes the normalised `n` observation rows into `out` (a copy if normalisation is off).
    pub fn normalize_into(&self, obs: &[f32], n: usize, out: &mut [f32]) {
        let d = self.obs_norm.mean.len();
        if self.cfg.normalize_obs {
            self.obs_norm.apply(obs, n, out);
        } else {
            out[..n * d].copy_from_slice(&obs[..n * d]);
        }
    }

    fn ensure_cache(&mut self, n: usize) {
        if self.caches[0].batch() < n {
            self.caches = [self.actor.cache(n), self.critic.cache(n)];
        }
    }

    /// For `n` normalised rows: sampled actions `a ~ N(μ, σ²)` (unclipped), their log-probs and
    /// values `V(s)`.
    pub fn sample(&mut self, obs_n: &[f32], n: usize, act: &mut [f32], logp: &mut [f32], value: &mut [f32]) {
        self.ensure_cache(n);
        let a = self.act_dim;
        let mu = self.actor.forward(obs_n, n, &mut self.caches[0]);
        for i in 0..n {
            for j in 0..a {
                let e: f32 = self.rng.sample(rand_distr::StandardNormal);
                act[i * a + j] = mu[i * a + j] + self.log_std[j].exp() * e;
            }
            logp[i] = gaussian_log_prob(&act[i * a..(i + 1) * a], &mu[i * a..(i + 1) * a], &self.log_std);
        }
        self.values(obs_n, n, value);
    }

    /// `V(s)` of `n` normalised rows.
    pub fn values(&mut self, obs_n: &[f32], n: usize, out: &mut [f32]) {
        self.ensure_cache(n);
        out[..n].copy_from_slice(self.critic.forward(obs_n, n, &mut self.caches[1]));
    }

    /// Gathers minibatch `rows` of the rollout into the minibatch buffers.
    fn gather(&mut self, ro: &Rollout, lo: usize, hi: usize) {
        let (o, a) = (ro.obs_dim, self.act_dim);
        for (r, &k) in self.mb.idx[lo..hi].iter().enumerate() {
            self.mb.obs[r * o..(r + 1) * o].copy_from_slice(&ro.obs[k * o..(k + 1) * o]);
            self.mb.act[r * a..(r + 1) * a].copy_from_slice(&ro.act[k * a..(k + 1) * a]);
            (self.mb.logp[r], self.mb.adv[r], self.mb.ret[r]) = (ro.logp[k], ro.adv[k], ro.ret[k]);
        }
        if self.cfg.norm_adv {
            let m = hi - lo;
            let adv = &mut self.mb.adv[..m];
            let mean = adv.iter().sum::<f32>() / m as f32;
            let std =
                (adv.iter().map(|x| (x - mean) * (x - mean)).sum::<f32>() / (m.max(2) - 1) as f32).sqrt();
            adv.iter_mut().for_each(|x| *x = (*x - mean) / (std + 1e-8));
        }
    }

    /// Loss gradients of one gathered minibatch of `m` rows into `grads`; returns metrics.
    pub(super) fn minibatch_grads(&mut self, m: usize) -> PpoLosses {
        let (a, c) = (self.act_dim, &self.cfg);
        let (clip, ent_coef, vf) = (c.clip_coef, c.ent_coef, c.vf_coef);
        let mut out = PpoLosses::default();
        self.grads[1].iter_mut().for_each(|g| *g = -ent_coef); // ∂(−c_ent·H)/∂log σ_j
        self.actor.forward(&self.mb.obs, m, &mut self.caches[0]);
        let (mu, dmu) = self.actor.output_and_grad_mut(&mut self.caches[0], m);
        for r in 0..m {
            let (ar, mr) = (&self.mb.act[r * a..(r + 1) * a], &mu[r * a..(r + 1) * a]);
            let logp = gaussian_log_prob(ar, mr, &self.log_std);
            let (pg, dlogp) = clipped_surrogate(logp, self.mb.logp[r], self.mb.adv[r], clip);
            let log_ratio = logp - self.mb.logp[r];
            out.pg_loss += pg / m as f32;
            out.approx_kl += (log_ratio.exp() - 1.0 - log_ratio) / m as f32;
            out.clipfrac += f32::from(u8::from((log_ratio.exp() - 1.0).abs() > clip)) / m as f32;
            for j in 0..a {
                let (gm, gs) = gaussian_log_prob_grad(ar[j], mr[j], self.log_std[j]);
                dmu[r * a + j] = dlogp * gm / m as f32;
                self.grads[1][j] += dlogp * gs / m as f32;
            }
        }
        self.actor.backward(&self.mb.obs, m, &mut self.caches[0], Some(&mut self.grads[0]), None);
        self.critic.forward(&self.mb.obs, m, &mut self.caches[1]);
        let (v, dv) = self.critic.output_and_grad_mut(&mut self.caches[1], m);
        for r in 0..m {
            let e = v[r] - self.mb.ret[r];
            out.v_loss += 0.5 * e * e / m as f32;
            dv[r] = vf * e / m as f32;
        }
        self.critic.backward(&self.mb.obs, m, &mut self.caches[1], Some(&mut self.grads[2]), None);
        out.entropy = gaussian_entropy(&self.log_std);
        out
    }

    /// Gathers the whole rollout as one minibatch in order (tests).
    #[cfg(test)]
    pub(super) fn gather_all(&mut self, ro: &Rollout) {
        self.mb.idx = (0..ro.len()).collect();
        self.gather(ro, 0, ro.len());
    }

    /// Copies of the three gradient vectors (tests).
    #[cfg(test)]
    pub(super) fn grads_snapshot(&self) -> [Vec<f32>; 3] {
        self.grads.clone()
    }

    /// Reads parameter `i` of tensor `t` (actor, log-std, critic), optionally setting it (tests).
    #[cfg(test)]
    pub(super) fn param_mut(&mut self, t: usize, i: usize, set: Option<f32>) -> f32 {
        let p = match t {
            0 => &mut self.actor.params[i],
            1 => &mut self.log_std[i],
            _ => &mut self.critic.params[i],
        };
        if let Some(v) = set {
            *p = v;
        }
        *p
    }

    /// Clips the global gradient norm to `max_grad_norm` and steps the three optimisers.
    fn apply_grads(&mut self) -> f32 {
        let norm = self.grads.iter().flatten().map(|g| (*g as f64).powi(2)).sum::<f64>().sqrt() as f32;
        let max = self.cfg.max_grad_norm;
        if norm > max {
            let s = max / (norm + 1e-6);
            self.grads.iter_mut().flatten().for_each(|g| *g *= s);
        }
        let [g0, g1, g2] = &self.grads;
        self.opt[0].step(&mut self.actor.params, g0);
        self.opt[1].step(&mut self.log_std, g1);
        self.opt[2].step(&mut self.critic.params, g2);
        norm
    }

    /// `update_epochs` shuffled passes of `num_minibatches` minibatches over a finished rollout.
    pub fn update(&mut self, ro: &Rollout) -> PpoLosses {
        let total = ro.len();
        if self.mb.idx.len() != total {
            // Rollout of another size than `new` was told (num_envs mismatch): resize once.
            let (o, a, m) = (ro.obs_dim, self.act_dim, (total / self.cfg.num_minibatches.max(1)).max(1));
            let z = |n: usize| vec![0.0; n];
            self.mb = Minibatch {
                idx: (0..total).collect(),
                obs: z(m * o),
                act: z(m * a),
                logp: z(m),
                adv: z(m),
                ret: z(m),
            };
        }
        let m = self.mb.logp.len().min(total);
        self.ensure_cache(m);
        let mut last = PpoLosses::default();
        for _ in 0..self.cfg.update_epochs {
            let idx = &mut self.mb.idx[..total];
            for i in (1..total).rev() {
                idx.swap(i, self.rng.gen_range(0..=i));
            }
            let (mut acc, mut count) = (PpoLosses::default(), 0.0);
            for lo in (0..total - total % m).step_by(m) {
                self.gather(ro, lo, lo + m);
                let l = self.minibatch_grads(m);
                let grad_norm = self.apply_grads();
                acc = PpoLosses { grad_norm: acc.grad_norm + grad_norm, ..sum(acc, l) };
                count += 1.0;
            }
            last = scale(acc, 1.0 / f32::max(count, 1.0));
        }
        last
    }
}

fn sum(a: PpoLosses, b: PpoLosses) -> PpoLosses {
    PpoLosses {
        pg_loss: a.pg_loss + b.pg_loss,
        v_loss: a.v_loss + b.v_loss,
        entropy: a.entropy + b.entropy,
        approx_kl: a.approx_kl + b.approx_kl,
        clipfrac: a.clipfrac + b.clipfrac,
        grad_norm: a.grad_norm + b.grad_norm,
    }
}

fn scale(a: PpoLosses, s: f32) -> PpoLosses {
    PpoLosses {
        pg_loss: a.pg_loss * s,
        v_loss: a.v_loss * s,
        entropy: a.entropy * s,
        approx_kl: a.approx_kl * s,
        clipfrac: a.clipfrac * s,
        grad_norm: a.grad_norm * s,
    }
}

impl Policy for Ppo {
    /// `clip(μ(x̂), −1, 1)` with the current observation statistics.
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        self.ensure_cache(n);
        let mut x = std::mem::take(&mut self.norm_buf);
        x.resize(n * self.obs_norm.mean.len(), 0.0);
        self.normalize_into(obs, n, &mut x);
        let mu = self.actor.forward(&x, n, &mut self.caches[0]);
        out[..mu.len()].iter_mut().zip(mu).for_each(|(o, m)| *o = m.clamp(-1.0, 1.0));
        self.norm_buf = x;
    }
}

impl Checkpoint for Ppo {
    fn save(&self, w: &mut TensorWriter) {
        w.network("actor", &self.actor);
        w.f32("log_std", vec![self.log_std.len()], &self.log_std);
        w.network("vf", &self.critic);
        self.obs_norm.save(w);
        for (name, opt) in ["actor_adam", "log_std_adam", "vf_adam"].iter().zip(&self.opt) {
            w.adam(name, opt);
        }
        w.rng("ppo.rng", &self.rng);
    }

    fn load(&mut self, r: &TensorReader<'_>) -> Result<(), CheckpointError> {
        r.network("actor", &mut self.actor)?;
        r.f32("log_std", &[self.log_std.len()], &mut self.log_std)?;
        r.network("vf", &mut self.critic)?;
        self.obs_norm.load(r)?;
        for (name, opt) in ["actor_adam", "log_std_adam", "vf_adam"].iter().zip(&mut self.opt) {
            r.adam(name, opt)?;
        }
        self.rng = r.rng("ppo.rng")?;
        Ok(())
    }
}

impl Ppo {
    /// Exports the mean network and observation statistics (see [`crate::export`]).
    pub fn export_policy(
        &self,
        path: &std::path::Path,
        extra: serde_json::Value,
    ) -> Result<(), CheckpointError> {
        let norm = self.cfg.normalize_obs.then_some(&self.obs_norm);
        let head = crate::export::PolicyHead::Gaussian;
        crate::export::export_actor(
            path,
            "ppo",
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

impl PpoLosses {
    /// Named scalars for logging (CleanRL names and prefixes).
    pub fn scalars(&self) -> Vec<(&'static str, f32)> {
        vec![
            ("losses/policy_loss", self.pg_loss),
            ("losses/value_loss", self.v_loss),
            ("losses/entropy", self.entropy),
            ("losses/approx_kl", self.approx_kl),
            ("losses/clipfrac", self.clipfrac),
            ("losses/grad_norm", self.grad_norm),
        ]
    }
}
