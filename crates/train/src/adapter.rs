//! The robot's vector env seen through the learners' [`hexapod_rl::VecEnv`] trait, keeping
//! per-episode measurements (speed, reward terms) for the logs. With a history actor each env
//! gets a [`FrameStack`], and the learner's rows are `[frame ‖ window]`.

use hexapod_env::vec_env::VecStep;
use hexapod_env::{EnvConfig, EnvError, VecEnv};
use hexapod_rl::{FrameStack, HistoryConfig, StepBatch};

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
    /// One window per env (with a history actor).
    stacks: Vec<FrameStack>,
    frames: Vec<f32>,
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
            stacks: vec![],
            frames: vec![],
        })
    }

    /// End every row with a window of past frames (`history`, validated on the frame width).
    pub fn with_history(mut self, history: HistoryConfig) -> Self {
        self.stacks = vec![FrameStack::new(history); self.inner.len()];
        self
    }

    /// Width of the window each row ends with (0 without history).
    fn window(&self) -> usize {
        self.stacks.first().map_or(0, |s| s.config().width())
    }

    /// Rows `[frame ‖ window]` of `frames` into `rows`, pushing each frame into its env's stack;
    /// `fresh[i]` forgets env i's window first.
    fn stack_rows(&mut self, frames: &[f32], rows: &mut [f32], fresh: impl Fn(usize) -> bool) {
        let (d, w) = (self.inner.obs_dim(), self.window());
        for (i, s) in self.stacks.iter_mut().enumerate() {
            if fresh(i) {
                s.reset();
            }
            s.push_row(&frames[i * d..(i + 1) * d], &mut rows[i * (d + w)..(i + 1) * (d + w)]);
        }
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
        self.inner.obs_dim() + self.window()
    }

    fn act_dim(&self) -> usize {
        self.inner.act_dim()
    }

    fn mirror(&self) -> Option<hexapod_rl::MirrorMap> {
        use hexapod_env::mirror::{action_mirror, obs_mirror};
        let mut obs = obs_mirror(self.inner.first().layout())?;
        if let Some(stack) = self.stacks.first() {
            let d = obs.len();
            let window = stack.config().mirror(&obs).ok()?;
            obs.extend(window.into_iter().map(|(i, g)| (d + i, g)));
        }
        Some(hexapod_rl::MirrorMap { obs, act: action_mirror(self.inner.act_dim())? })
    }

    fn reset(&mut self, seed: u64, obs_out: &mut [f32]) -> Result<(), EnvError> {
        self.running.iter_mut().for_each(|r| *r = Running::default());
        if self.stacks.is_empty() {
            return self.inner.reset(seed, obs_out);
        }
        let mut frames = std::mem::take(&mut self.frames);
        frames.resize(self.inner.len() * self.inner.obs_dim(), 0.0);
        self.inner.reset(seed, &mut frames)?;
        self.stack_rows(&frames, obs_out, |_| true);
        self.frames = frames;
        Ok(())
    }

    fn step(&mut self, actions: &[f32], out: &mut StepBatch) -> Result<(), EnvError> {
        self.inner.step(actions, &mut self.out)?;
        if self.stacks.is_empty() {
            out.obs.copy_from_slice(&self.out.obs);
            out.final_obs.copy_from_slice(&self.out.final_obs);
        } else {
            let (step, n, d) = (std::mem::take(&mut self.out), self.inner.len(), self.inner.obs_dim());
            let done: Vec<bool> = (0..n).map(|i| step.terminated[i] || step.truncated[i]).collect();
            // An ended episode's last frame closes its window; the new episode's first frame
            // starts a fresh one.
            let mut finals = std::mem::take(&mut self.frames);
            finals.resize(n * d, 0.0);
            for i in 0..n {
                let src = if done[i] { &step.final_obs } else { &step.obs };
                finals[i * d..(i + 1) * d].copy_from_slice(&src[i * d..(i + 1) * d]);
            }
            self.stack_rows(&finals, &mut out.final_obs, |_| false);
            for (i, s) in self.stacks.iter_mut().enumerate().filter(|(i, _)| done[*i]) {
                let w = s.config().width();
                s.reset();
                s.push_row(&step.obs[i * d..(i + 1) * d], &mut out.obs[i * (d + w)..(i + 1) * (d + w)]);
            }
            for i in (0..n).filter(|i| !done[*i]) {
                let w = d + self.window();
                out.obs[i * w..(i + 1) * w].copy_from_slice(&out.final_obs[i * w..(i + 1) * w]);
            }
            self.frames = finals;
            self.out = step;
        }
        out.reward.copy_from_slice(&self.out.reward);
        out.terminated.copy_from_slice(&self.out.terminated);
        out.truncated.copy_from_slice(&self.out.truncated);
        self.account();
        Ok(())
    }
}
