//! The robot's vector env seen through the learners' [`hexapod_rl::VecEnv`] trait, keeping
//! per-episode measurements (speed, reward terms) for the logs.

use hexapod_env::vec_env::VecStep;
use hexapod_env::{EnvConfig, EnvError, VecEnv};
use hexapod_rl::StepBatch;

/// Per-episode averages of what the training env measured.
#[derive(Debug, Clone, Default)]
pub struct EpisodeStats {
    /// Episode length [control steps].
    pub len: u32,
    /// Undiscounted return.
    pub ret: f64,
    /// Mean forward speed [m/s].
    pub mean_speed: f64,
    /// Ended by a fall or divergence.
    pub terminated: bool,
    /// Sum of each weighted reward term over the episode, by name.
    pub terms: Vec<(&'static str, f64)>,
}

#[derive(Debug, Clone, Default)]
struct Running {
    len: u32,
    ret: f64,
    speed: f64,
    terms: [f64; hexapod_env::reward::RewardTerms::N],
}

/// Adapter over [`VecEnv`].
pub struct RlEnv {
    inner: VecEnv,
    out: VecStep,
    running: Vec<Running>,
    finished: Vec<EpisodeStats>,
}

impl RlEnv {
    /// `n` envs on `threads` threads.
    pub fn new(cfg: &EnvConfig, n: usize, threads: usize) -> Result<Self, EnvError> {
        let inner = VecEnv::new(cfg, n, threads)?;
        Ok(Self {
            running: vec![Running::default(); inner.len()],
            inner,
            out: VecStep::default(),
            finished: vec![],
        })
    }

    /// The wrapped vector env.
    pub fn inner(&self) -> &VecEnv {
        &self.inner
    }

    /// Episodes finished since the last call.
    pub fn drain_finished(&mut self) -> Vec<EpisodeStats> {
        std::mem::take(&mut self.finished)
    }

    fn account(&mut self) {
        for i in 0..self.inner.len() {
            let (info, r) = (&self.out.info[i], &mut self.running[i]);
            r.len += 1;
            r.ret += f64::from(self.out.reward[i]);
            r.speed += info.forward_speed;
            for (acc, (_, v)) in r.terms.iter_mut().zip(info.terms.named()) {
                *acc += v;
            }
            if self.out.terminated[i] || self.out.truncated[i] {
                let names = info.terms.named().map(|(n, _)| n);
                self.finished.push(EpisodeStats {
                    len: r.len,
                    ret: r.ret,
                    mean_speed: r.speed / f64::from(r.len.max(1)),
                    terminated: self.out.terminated[i],
                    terms: names.into_iter().zip(r.terms).collect(),
                });
                *r = Running::default();
            }
        }
    }
}

impl hexapod_rl::VecEnv for RlEnv {
    type Error = EnvError;

    fn num_envs(&self) -> usize {
        self.inner.len()
    }

    fn obs_dim(&self) -> usize {
        self.inner.obs_dim()
    }

    fn act_dim(&self) -> usize {
        18
    }

    fn mirror(&self) -> Option<hexapod_rl::MirrorMap> {
        use hexapod_env::mirror::{joint_mirror, obs_mirror};
        Some(hexapod_rl::MirrorMap {
            obs: obs_mirror(self.inner.first().layout()),
            act: joint_mirror().to_vec(),
        })
    }

    fn reset(&mut self, seed: u64, obs_out: &mut [f32]) -> Result<(), EnvError> {
        self.running.iter_mut().for_each(|r| *r = Running::default());
        self.inner.reset(seed, obs_out)
    }

    fn step(&mut self, actions: &[f32], out: &mut StepBatch) -> Result<(), EnvError> {
        self.inner.step(actions, &mut self.out)?;
        out.obs.copy_from_slice(&self.out.obs);
        out.final_obs.copy_from_slice(&self.out.final_obs);
        out.reward.copy_from_slice(&self.out.reward);
        out.terminated.copy_from_slice(&self.out.terminated);
        out.truncated.copy_from_slice(&self.out.truncated);
        self.account();
        Ok(())
    }
}
