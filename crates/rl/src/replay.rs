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

impl crate::checkpoint::Checkpoint for ReplayBuffer {
    fn save(&self, w: &mut crate::checkpoint::TensorWriter) {
        let (c, o, a) = (self.capacity, self.obs_dim, self.act_dim);
        w.u64("replay.state", &[c as u64, o as u64, a as u64, self.pos as u64, self.len as u64]);
        w.f32("replay.obs", vec![c, o], &self.obs);
        w.f32("replay.act", vec![c, a], &self.act);
        w.f32("replay.rew", vec![c], &self.rew);
        w.f32("replay.next_obs", vec![c, o], &self.next_obs);
        w.f32("replay.terminated", vec![c], &self.terminated);
        w.f32("replay.truncated", vec![c], &self.truncated);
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
        r.f32("replay.obs", &[c, o], &mut self.obs)?;
        r.f32("replay.act", &[c, a], &mut self.act)?;
        r.f32("replay.rew", &[c], &mut self.rew)?;
        r.f32("replay.next_obs", &[c, o], &mut self.next_obs)?;
        r.f32("replay.terminated", &[c], &mut self.terminated)?;
        r.f32("replay.truncated", &[c], &mut self.truncated)?;
        (self.pos, self.len) = (st[3] as usize, st[4] as usize);
        Ok(())
    }
}
