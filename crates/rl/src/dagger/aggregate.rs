//! DAgger's aggregate dataset: every visited state with the teacher's action, in a ring that
//! overwrites the oldest once full.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// States (student rows), the teacher's actions for them and whether a near teacher gave them.
#[derive(Clone, Debug)]
pub struct Aggregate {
    rows: Vec<f32>,
    labels: Vec<f32>,
    near: Vec<bool>,
    obs_dim: usize,
    act_dim: usize,
    capacity: usize,
    /// Stored states (≤ capacity).
    pub len: usize,
    next: usize,
}

impl Aggregate {
    /// Room for `capacity` states of `obs_dim` values and `act_dim` labels. The storage grows
    /// as states arrive, so a short run does not hold the full capacity.
    pub fn new(capacity: usize, obs_dim: usize, act_dim: usize) -> Self {
        let capacity = capacity.max(1);
        Self { rows: vec![], labels: vec![], near: vec![], obs_dim, act_dim, capacity, len: 0, next: 0 }
    }

    /// Stores one state, its label and whether the near teacher gave the label.
    pub fn push(&mut self, row: &[f32], label: &[f32], near: bool) {
        let (o, a, k) = (self.obs_dim, self.act_dim, self.next);
        if self.len < self.capacity {
            self.rows.extend_from_slice(&row[..o]);
            self.labels.extend_from_slice(&label[..a]);
            self.near.push(near);
            self.len += 1;
        } else {
            self.rows[k * o..(k + 1) * o].copy_from_slice(&row[..o]);
            self.labels[k * a..(k + 1) * a].copy_from_slice(&label[..a]);
            self.near[k] = near;
        }
        self.next = (k + 1) % self.capacity;
    }

    /// `n` states drawn uniformly with replacement into `out`.
    pub fn sample(&self, n: usize, rng: &mut ChaCha8Rng, out: &mut Batch) {
        let (o, a) = (self.obs_dim, self.act_dim);
        out.rows.resize(n * o, 0.0);
        out.labels.resize(n * a, 0.0);
        out.near.resize(n, false);
        for i in 0..n {
            let k = rng.gen_range(0..self.len);
            out.rows[i * o..(i + 1) * o].copy_from_slice(&self.rows[k * o..(k + 1) * o]);
            out.labels[i * a..(i + 1) * a].copy_from_slice(&self.labels[k * a..(k + 1) * a]);
            out.near[i] = self.near[k];
        }
    }
}

/// A minibatch drawn from the aggregate.
#[derive(Clone, Debug, Default)]
pub struct Batch {
    /// `[n, obs_dim]` student rows.
    pub rows: Vec<f32>,
    /// `[n, act_dim]` teacher actions.
    pub labels: Vec<f32>,
    /// Whether the near teacher labelled each row.
    pub near: Vec<bool>,
}
