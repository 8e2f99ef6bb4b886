//! N environments stepped in parallel on a thread pool, in one batched call.
//!
//! Determinism: env i's k-th episode is seeded with `episode_seed(base, i, k)`, and each env
//! runs its own MuJoCo data sequentially, so results are bit-identical for any thread count.
//! Auto-reset: an env whose episode ended is reset inside the same call; `obs` then holds the
//! new episode's first observation and `final_obs` the ended episode's last one.

use crate::config::EnvConfig;
use crate::env::HexapodEnv;
use crate::step::StepInfo;
use crate::vec_worker::{Part, Rows, Worker};
use crate::EnvError;

/// SplitMix64 finaliser: decorrelates nearby integers.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Seed of env `index`'s `episode`-th episode under base seed `base`.
pub fn episode_seed(base: u64, index: usize, episode: u64) -> u64 {
    mix(mix(mix(base) ^ index as u64) ^ episode)
}

/// Per-env outputs of one batched step.
#[derive(Debug, Clone, Default)]
pub struct VecStep {
    /// Observations after the step (after auto-reset), `[n, obs_dim]`.
    pub obs: Vec<f32>,
    /// Last observation of episodes that ended this step, `[n, obs_dim]`.
    pub final_obs: Vec<f32>,
    /// Rewards.
    pub reward: Vec<f32>,
    /// Terminated flags.
    pub terminated: Vec<bool>,
    /// Truncated flags.
    pub truncated: Vec<bool>,
    /// Measurements of the step (before any auto-reset).
    pub info: Vec<StepInfo>,
}

/// A batch of [`HexapodEnv`]s: the calling thread steps the first slice of them, each worker
/// thread one further slice ([`crate::vec_worker`]).
pub struct VecEnv {
    own: Part,
    workers: Vec<Worker>,
    obs_dim: usize,
    act_dim: usize,
    base_seed: u64,
}

impl VecEnv {
    /// `n` environments with the same config, stepped on `threads` threads (at most `n`).
    pub fn new(cfg: &EnvConfig, n: usize, threads: usize) -> Result<Self, EnvError> {
        let n = n.max(1);
        let threads = threads.clamp(1, n);
        let envs = (0..n).map(|_| HexapodEnv::new(cfg.clone())).collect::<Result<Vec<_>, _>>()?;
        let (obs_dim, act_dim) = (envs[0].obs_dim(), envs[0].act_dim());
        // Contiguous slices, sizes differing by at most one: thread t owns envs bounds[t]..bounds[t + 1].
        let bounds: Vec<usize> = (0..=threads).map(|t| t * n / threads).collect();
        let mut rest = envs.into_iter();
        let mut slice =
            |t: usize| Part::new(rest.by_ref().take(bounds[t + 1] - bounds[t]).collect(), bounds[t]);
        let own = slice(0);
        let workers = (1..threads).map(|t| Worker::spawn(slice(t), obs_dim)).collect();
        Ok(Self { own, workers, obs_dim, act_dim, base_seed: 0 })
    }

    /// Number of environments.
    pub fn len(&self) -> usize {
        self.own.envs.len() + self.workers.iter().map(Worker::len).sum::<usize>()
    }

    /// Always false (at least one env).
    pub fn is_empty(&self) -> bool {
        self.own.envs.is_empty()
    }

    /// Observation width.
    pub fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    /// Action width of every env.
    pub fn act_dim(&self) -> usize {
        self.act_dim
    }

    /// The first env (layout, config, action map).
    pub fn first(&self) -> &HexapodEnv {
        &self.own.envs[0]
    }

    /// Reset all envs from `seed`; writes `[n, obs_dim]` into `obs`.
    pub fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        self.base_seed = seed;
        for w in &self.workers {
            w.start(seed, None)?;
        }
        let m = self.own.envs.len();
        let mine = self.own.reset(seed, &mut obs[..m * self.obs_dim], self.obs_dim);
        self.collect(Rows::Obs(obs))?;
        mine
    }

    /// Step every env with its row of `actions` (`[n, act_dim]`), auto-resetting ended episodes.
    pub fn step(&mut self, actions: &[f32], out: &mut VecStep) -> Result<(), EnvError> {
        let (n, d, a) = (self.len(), self.obs_dim, self.act_dim);
        if actions.len() != n * a {
            return Err(EnvError::BatchSize { got: actions.len(), envs: n, act_dim: a });
        }
        resize(out, n, d);
        let mut at = self.own.envs.len();
        for w in &self.workers {
            w.start(self.base_seed, Some(&actions[at * a..(at + w.len()) * a]))?;
            at += w.len();
        }
        let m = self.own.envs.len();
        let r = self.own.step(self.base_seed, &actions[..m * a], out, d);
        r.and(self.collect(Rows::Step(out)))
    }

    /// Wait for every worker (all of them, even after an error) and copy its rows into `into`.
    fn collect(&self, mut into: Rows<'_>) -> Result<(), EnvError> {
        let mut at = self.own.envs.len();
        let mut first_err = Ok(());
        for w in &self.workers {
            first_err = first_err.and(w.finish(at, &mut into));
            at += w.len();
        }
        first_err
    }
}

pub(crate) fn resize(out: &mut VecStep, n: usize, d: usize) {
    out.obs.resize(n * d, 0.0);
    out.final_obs.resize(n * d, 0.0);
    out.reward.resize(n, 0.0);
    out.terminated.resize(n, false);
    out.truncated.resize(n, false);
    out.info.resize(n, StepInfo::default());
}
