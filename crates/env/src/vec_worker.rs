//! The vector env's partitions and the threads that step them.
//!
//! Each thread owns a contiguous slice of the envs for the env's whole life; the calling thread
//! steps the first slice itself. A worker waits for the next batched call by spinning on an epoch
//! counter for a short while and then parking, so a tight rollout loop hands work over in
//! microseconds while a caller busy elsewhere (a PPO update) costs no CPU.
//!
//! Why not a rayon pool: one env's control step is ≈ 0.33 ms, and on the 2-core VM
//! the pool's hand-over cost 40–70 µs per batched step at two threads and ≈ 0.1 ms at one
//! (a one-thread pool still runs the work on its own thread): 13–17 % of the throughput
//! (docs/experiments/env.md, EXP-env-01).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::env::HexapodEnv;
use crate::vec_env::{episode_seed, resize, VecStep};
use crate::EnvError;

/// How long a waiting thread spins before it parks (worker) or yields (caller).
const SPIN: Duration = Duration::from_micros(300);

/// A contiguous slice of the envs: env `first + k` is `envs[k]`.
pub(crate) struct Part {
    pub(crate) envs: Vec<HexapodEnv>,
    first: usize,
    episodes: Vec<u64>,
}

impl Part {
    pub(crate) fn new(envs: Vec<HexapodEnv>, first: usize) -> Self {
        Self { episodes: vec![0; envs.len()], envs, first }
    }

    /// Reset every env for base seed `base`, writing the first rows (`d` wide) of `obs`.
    pub(crate) fn reset(&mut self, base: u64, obs: &mut [f32], d: usize) -> Result<(), EnvError> {
        self.episodes.iter_mut().for_each(|e| *e = 0);
        for (k, (env, o)) in self.envs.iter_mut().zip(obs.chunks_mut(d)).enumerate() {
            env.reset_into(episode_seed(base, self.first + k, 0), o)?;
        }
        Ok(())
    }

    /// Step every env with its row of `actions`, auto-resetting ended episodes, into the first
    /// rows of `out` (observations `d` wide).
    pub(crate) fn step(
        &mut self,
        base: u64,
        actions: &[f32],
        out: &mut VecStep,
        d: usize,
    ) -> Result<(), EnvError> {
        let width = actions.len() / self.envs.len().max(1);
        for (k, (env, a)) in self.envs.iter_mut().zip(actions.chunks(width.max(1))).enumerate() {
            let o = &mut out.obs[k * d..(k + 1) * d];
            let s = env.step_into(a, o)?;
            out.reward[k] = s.reward as f32;
            (out.info[k], out.terminated[k], out.truncated[k]) = (s.info, s.terminated, s.truncated);
            if s.terminated || s.truncated {
                out.final_obs[k * d..(k + 1) * d].copy_from_slice(o);
                self.episodes[k] += 1;
                env.reset_into(episode_seed(base, self.first + k, self.episodes[k]), o)?;
            }
        }
        Ok(())
    }
}

/// Where a worker's results go: the observations of a reset, or every output of a step.
pub(crate) enum Rows<'a> {
    Obs(&'a mut [f32]),
    Step(&'a mut VecStep),
}

/// What a worker is asked to do.
#[derive(Debug, Clone, Copy)]
enum Command {
    Reset(u64),
    Step(u64),
    Exit,
}

/// The hand-over area of one worker: written by the caller before an epoch, by the worker
/// during it.
struct Slot {
    command: Command,
    actions: Vec<f32>,
    out: VecStep,
    result: Result<(), EnvError>,
}

struct Shared {
    /// Bumped by the caller for each command.
    epoch: AtomicU64,
    /// The last epoch the worker finished.
    done: AtomicU64,
    slot: Mutex<Slot>,
}

/// A thread that owns one [`Part`].
pub(crate) struct Worker {
    shared: Arc<Shared>,
    handle: Option<JoinHandle<()>>,
    len: usize,
}

impl Worker {
    /// Start a thread owning `part`, whose observations are `obs_dim` wide.
    pub(crate) fn spawn(mut part: Part, obs_dim: usize) -> Self {
        let len = part.envs.len();
        let act_dim = part.envs.first().map_or(18, HexapodEnv::act_dim);
        let mut out = VecStep::default();
        resize(&mut out, len, obs_dim);
        let slot = Slot { command: Command::Exit, actions: vec![0.0; act_dim * len], out, result: Ok(()) };
        let shared =
            Arc::new(Shared { epoch: AtomicU64::new(0), done: AtomicU64::new(0), slot: Mutex::new(slot) });
        let s = Arc::clone(&shared);
        let handle = std::thread::spawn(move || serve(&s, &mut part, obs_dim));
        Self { shared, handle: Some(handle), len }
    }

    /// Number of envs this worker owns.
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// Hand the worker a reset (`actions` = `None`) or a step with its rows of `actions`.
    pub(crate) fn start(&self, base: u64, actions: Option<&[f32]>) -> Result<(), EnvError> {
        {
            let mut slot = self.lock()?;
            slot.command = match actions {
                Some(a) => {
                    slot.actions.copy_from_slice(a);
                    Command::Step(base)
                }
                None => Command::Reset(base),
            };
        }
        self.shared.epoch.fetch_add(1, Ordering::SeqCst);
        if let Some(h) = &self.handle {
            h.thread().unpark();
        }
        Ok(())
    }

    /// Wait for the command handed over by [`Self::start`]; copy its rows into rows
    /// `at..at + len` of `into`.
    pub(crate) fn finish(&self, at: usize, into: &mut Rows<'_>) -> Result<(), EnvError> {
        let epoch = self.shared.epoch.load(Ordering::SeqCst);
        let t0 = Instant::now();
        while self.shared.done.load(Ordering::Acquire) != epoch {
            if self.handle.as_ref().is_none_or(JoinHandle::is_finished) {
                return Err(dead());
            }
            if t0.elapsed() < SPIN {
                std::hint::spin_loop();
            } else {
                std::thread::yield_now();
            }
        }
        let mut slot = self.lock()?;
        std::mem::replace(&mut slot.result, Ok(()))?;
        let (n, o) = (self.len, &slot.out);
        let d = o.obs.len() / n;
        let (rows, flat) = (at..at + n, at * d..(at + n) * d);
        match into {
            Rows::Obs(obs) => obs[flat].copy_from_slice(&o.obs),
            Rows::Step(out) => {
                out.obs[flat.clone()].copy_from_slice(&o.obs);
                out.final_obs[flat].copy_from_slice(&o.final_obs);
                out.reward[rows.clone()].copy_from_slice(&o.reward);
                out.terminated[rows.clone()].copy_from_slice(&o.terminated);
                out.truncated[rows.clone()].copy_from_slice(&o.truncated);
                out.info[rows].clone_from_slice(&o.info);
            }
        }
        Ok(())
    }

    fn lock(&self) -> Result<std::sync::MutexGuard<'_, Slot>, EnvError> {
        self.shared.slot.lock().map_err(|_| dead())
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        if let Ok(mut slot) = self.shared.slot.lock() {
            slot.command = Command::Exit;
        }
        self.shared.epoch.fetch_add(1, Ordering::SeqCst);
        if let Some(h) = self.handle.take() {
            h.thread().unpark();
            let _ = h.join();
        }
    }
}

fn dead() -> EnvError {
    EnvError::Worker("a vector-env worker thread panicked".into())
}

/// The worker thread: wait for each epoch, run its command on `part`, report it done.
fn serve(shared: &Shared, part: &mut Part, obs_dim: usize) {
    let mut seen = 0;
    loop {
        let t0 = Instant::now();
        let epoch = loop {
            let e = shared.epoch.load(Ordering::SeqCst);
            if e != seen {
                break e;
            }
            if t0.elapsed() < SPIN {
                std::hint::spin_loop();
            } else {
                // `start` unparks after bumping the epoch, so a wake-up cannot be lost; a
                // spurious one only re-checks.
                std::thread::park();
            }
        };
        seen = epoch;
        let Ok(mut guard) = shared.slot.lock() else { return };
        let slot = &mut *guard;
        slot.result = match slot.command {
            Command::Exit => return,
            Command::Reset(base) => part.reset(base, &mut slot.out.obs, obs_dim),
            Command::Step(base) => part.step(base, &slot.actions, &mut slot.out, obs_dim),
        };
        drop(guard);
        shared.done.store(epoch, Ordering::Release);
    }
}
