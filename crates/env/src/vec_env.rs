//! N environments stepped in parallel on a thread pool, in one batched call.
//!
//! Determinism: env i's k-th episode is seeded with `episode_seed(base, i, k)`, and each env
//! runs its own MuJoCo data sequentially, so results are bit-identical for any thread count.
//! Auto-reset: an env whose episode ended is reset inside the same call; `obs` then holds the
//! new episode's first observation and `final_obs` the ended episode's last one.

use rayon::prelude::*;

use crate::config::EnvConfig;
use crate::env::HexapodEnv;
use crate::step::StepInfo;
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

/// A batch of [`HexapodEnv`]s.
pub struct VecEnv {
    envs: Vec<HexapodEnv>,
    episodes: Vec<u64>,
    base_seed: u64,
    pool: rayon::ThreadPool,
}

impl VecEnv {
    /// `n` environments with the same config, stepped on `threads` threads.
    pub fn new(cfg: &EnvConfig, n: usize, threads: usize) -> Result<Self, EnvError> {
        let envs = (0..n.max(1)).map(|_| HexapodEnv::new(cfg.clone())).collect::<Result<Vec<_>, _>>()?;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.max(1))
            .build()
            .map_err(|e| EnvError::Sim(hexapod_sim::SimError::Load(format!("thread pool: {e}"))))?;
        Ok(Self { episodes: vec![0; envs.len()], envs, base_seed: 0, pool })
    }

    /// Number of environments.
    pub fn len(&self) -> usize {
        self.envs.len()
    }

    /// Always false (at least one env).
    pub fn is_empty(&self) -> bool {
        self.envs.is_empty()
    }

    /// Observation width.
    pub fn obs_dim(&self) -> usize {
        self.envs[0].obs_dim()
    }

    /// The first env (layout, config, action map).
    pub fn first(&self) -> &HexapodEnv {
        &self.envs[0]
    }

    /// Reset all envs from `seed`; writes `[n, obs_dim]` into `obs`.
    pub fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
        self.base_seed = seed;
        self.episodes.iter_mut().for_each(|e| *e = 0);
        let d = self.obs_dim();
        let base = self.base_seed;
        let envs = &mut self.envs;
        self.pool.install(|| {
            envs.par_iter_mut()
                .zip(obs.par_chunks_mut(d))
                .enumerate()
                .try_for_each(|(i, (env, o))| env.reset_into(episode_seed(base, i, 0), o))
        })
    }

    /// Step every env with its row of `actions` (`[n, 18]`), auto-resetting ended episodes.
    pub fn step(&mut self, actions: &[f32], out: &mut VecStep) -> Result<(), EnvError> {
        let (n, d) = (self.len(), self.obs_dim());
        if actions.len() != n * 18 {
            return Err(EnvError::BatchSize { got: actions.len(), envs: n });
        }
        resize(out, n, d);
        let base = self.base_seed;
        let (envs, episodes) = (&mut self.envs, &mut self.episodes);
        self.pool.install(|| {
            envs.par_iter_mut()
                .zip(episodes.par_iter_mut())
                .zip(actions.par_chunks(18))
                .zip(out.obs.par_chunks_mut(d).zip(out.final_obs.par_chunks_mut(d)))
                .zip(out.reward.par_iter_mut().zip(out.info.par_iter_mut()))
                .zip(out.terminated.par_iter_mut().zip(out.truncated.par_iter_mut()))
                .enumerate()
                .try_for_each(|(i, (((((env, ep), a), (o, fo)), (r, info)), (term, trunc)))| {
                    let s = env.step_into(a, o)?;
                    (*r, *info, *term, *trunc) = (s.reward as f32, s.info, s.terminated, s.truncated);
                    if s.terminated || s.truncated {
                        fo.copy_from_slice(o);
                        *ep += 1;
                        env.reset_into(episode_seed(base, i, *ep), o)?;
                    }
                    Ok(())
                })
        })
    }
}

fn resize(out: &mut VecStep, n: usize, d: usize) {
    out.obs.resize(n * d, 0.0);
    out.final_obs.resize(n * d, 0.0);
    out.reward.resize(n, 0.0);
    out.terminated.resize(n, false);
    out.truncated.resize(n, false);
    out.info.resize(n, StepInfo::default());
}
