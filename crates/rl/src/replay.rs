//! Preallocated uniform replay buffer (ring) of transitions `(s, a, r, s', terminated, truncated)`.
//!
//! `terminated` (true terminal: no bootstrap) is stored separately from `truncated` (time
//! limit: the learner still bootstraps from `s'`, which is then the episode's final
//! observation).

use rand::Rng;

/// A sampled minibatch, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Batch {
    /// Rows in the batch.
    pub n: usize,
    /// `s`, `[n, obs_dim]`.
    pub obs: Vec<f32>,
    /// `a`, `[n, act_dim]`.
    pub act: Vec<f32>,
    /// `r`, `[n]`.
    pub rew: Vec<f32>,
    /// `s'`, `[n, obs_dim]`.
    pub next_obs: Vec<f32>,
    /// `1.0` where `s'` is terminal, `[n]`.
    pub terminated: Vec<f32>,
}

impl Batch {
    /// Zeroed batch of `n` rows.
    pub fn new(n: usize, obs_dim: usize, act_dim: usize) -> Self {
        Self {
            n,
            obs: vec![0.0; n * obs_dim],
            act: vec![0.0; n * act_dim],
            rew: vec![0.0; n],
            next_obs: vec![0.0; n * obs_dim],
            terminated: vec![0.0; n],
        }
    }
}

/// Ring buffer of transitions.
#[derive(Clone, Debug, PartialEq)]
pub struct ReplayBuffer {
    /// Capacity \[transitions\].
    pub capacity: usize,
    /// Observation width.
    pub obs_dim: usize,
    /// Action width.
    pub act_dim: usize,
    /// Next write position.
    pub pos: usize,
    /// Number of stored transitions.
    pub len: usize,
    /// `[capacity, obs_dim]`.
    pub obs: Vec<f32>,
    /// `[capacity, act_dim]`.
    pub act: Vec<f32>,
    /// `[capacity]`.
    pub rew: Vec<f32>,
    /// `[capacity, obs_dim]`.
    pub next_obs: Vec<f32>,
    /// `[capacity]`, 1.0 = terminal.
    pub terminated: Vec<f32>,
    /// `[capacity]`, 1.0 = time-limit truncation (informational; does not stop bootstrapping).
    pub truncated: Vec<f32>,
}

impl ReplayBuffer {
    /// Allocates the whole buffer up front.
    pub fn new(capacity: usize, obs_dim: usize, act_dim: usize) -> Self {
        Self {
            capacity,
            obs_dim,
            act_dim,
            pos: 0,
            len: 0,
            obs: vec![0.0; capacity * obs_dim],
            act: vec![0.0; capacity * act_dim],
            rew: vec![0.0; capacity],
            next_obs: vec![0.0; capacity * obs_dim],
            terminated: vec![0.0; capacity],
            truncated: vec![0.0; capacity],
        }
    }

    /// Stores one transition (overwrites the oldest when full).
    pub fn push(
        &mut self,
        obs: &[f32],
        act: &[f32],
        rew: f32,
        next_obs: &[f32],
        terminated: bool,
        truncated: bool,
    ) {
        let (i, o, a) = (self.pos, self.obs_dim, self.act_dim);
        self.obs[i * o..(i + 1) * o].copy_from_slice(obs);
        self.act[i * a..(i + 1) * a].copy_from_slice(act);
        self.rew[i] = rew;
        self.next_obs[i * o..(i + 1) * o].copy_from_slice(next_obs);
        self.terminated[i] = f32::from(u8::from(terminated));
        self.truncated[i] = f32::from(u8::from(truncated));
        self.pos = (self.pos + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }

    /// Fills `batch` with `batch.n` transitions drawn uniformly with replacement.
    pub fn sample(&self, rng: &mut impl Rng, batch: &mut Batch) {
        assert!(self.len > 0, "sample from an empty replay buffer");
        let (o, a) = (self.obs_dim, self.act_dim);
        for r in 0..batch.n {
            let i = rng.gen_range(0..self.len);
            batch.obs[r * o..(r + 1) * o].copy_from_slice(&self.obs[i * o..(i + 1) * o]);
            batch.act[r * a..(r + 1) * a].copy_from_slice(&self.act[i * a..(i + 1) * a]);
            batch.rew[r] = self.rew[i];
            batch.next_obs[r * o..(r + 1) * o].copy_from_slice(&self.next_obs[i * o..(i + 1) * o]);
            batch.terminated[r] = self.terminated[i];
        }
    }
}

/// Per-transition tensors of the buffer: name, width, storage.
type Columns<'a> = [(&'static str, usize, &'a [f32]); 6];

impl ReplayBuffer {
    fn columns(&self) -> Columns<'_> {
        let (o, a) = (self.obs_dim, self.act_dim);
        [
            ("replay.obs", o, &self.obs),
            ("replay.act", a, &self.act),
            ("replay.rew", 1, &self.rew),
            ("replay.next_obs", o, &self.next_obs),
            ("replay.terminated", 1, &self.terminated),
            ("replay.truncated", 1, &self.truncated),
        ]
    }
}

/// Only the `len` filled rows are saved (rows `len..` are never sampled): a 20k-step run's
/// checkpoint no longer carries a 1M-row buffer of zeros (616 MB; docs/experiments/learner.md,
/// EXP-learner-04). Checkpoints of the older layout hold all `capacity` rows and still load.
impl crate::checkpoint::Checkpoint for ReplayBuffer {
    fn save(&self, w: &mut crate::checkpoint::TensorWriter) {
        let (c, o, a, n) = (self.capacity, self.obs_dim, self.act_dim, self.len);
        w.u64("replay.state", &[c as u64, o as u64, a as u64, self.pos as u64, n as u64]);
        for (name, width, data) in self.columns() {
            let shape = if width == 1 { vec![n] } else { vec![n, width] };
            w.f32(name, shape, &data[..n * width]);
        }
    }

    fn load(
        &mut self,
        r: &crate::checkpoint::TensorReader<'_>,
    ) -> Result<(), crate::checkpoint::CheckpointError> {
        let (c, o, a) = (self.capacity, self.obs_dim, self.act_dim);
        let st = r.u64("replay.state", 5)?;
        if st[..3] != [c as u64, o as u64, a as u64] || st[3] >= c as u64 || st[4] > c as u64 {
            return Err(crate::checkpoint::CheckpointError::Mismatch {
                name: "replay.state".into(),
                expected: format!("capacity {c}, obs {o}, act {a}"),
                found: format!("{st:?}"),
            });
        }
        let n = st[4] as usize;
        let shape = |rows: usize, width: usize| if width == 1 { vec![rows] } else { vec![rows, width] };
        let widths: Vec<(&'static str, usize)> = self.columns().iter().map(|(k, w, _)| (*k, *w)).collect();
        let bufs = [
            &mut self.obs,
            &mut self.act,
            &mut self.rew,
            &mut self.next_obs,
            &mut self.terminated,
            &mut self.truncated,
        ];
        for ((name, width), buf) in widths.into_iter().zip(bufs) {
            buf.fill(0.0);
            if r.f32(name, &shape(n, width), &mut buf[..n * width]).is_err() {
                r.f32(name, &shape(c, width), buf)?;
            }
        }
        (self.pos, self.len) = (st[3] as usize, n);
        Ok(())
    }
}
