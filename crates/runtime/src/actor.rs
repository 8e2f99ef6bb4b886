//! The actor of a policy for one observation at a time, with every buffer allocated at load.
//!
//! [`FlatActor`] runs the exported network through the per-row layers of [`crate::layers`]
//! (dense layers and a branch's temporal convolution), so its actions equal the engine's up to
//! float rounding, and [`Actor`] lets the loop run either (the engine's, for bit-exact
//! comparisons with `hexapod eval`).
//!
//! A history policy (`PolicyMeta::history`) reads one frame per step and remembers a window of
//! past frames: its actor row is `[frame ‖ window]`, the window built by the same
//! [`FrameStack`] training and evaluation use (its push and write copy into the ring allocated
//! at construction, so they allocate nothing).

use crate::layers::{Stack, TemporalConv};
use hexapod_nn::Arch;
use hexapod_rl::export::PolicyHead;
use hexapod_rl::normalize::RunningNorm;
use hexapod_rl::{ExportedPolicy, FrameStack, Policy};

/// A deterministic policy for one observation at a time, with whatever memory it keeps.
pub trait Actor {
    /// Observation width per step (the frame, for a history policy).
    fn obs_dim(&self) -> usize;
    /// Action width: the joint residuals, then any steering entries.
    fn act_dim(&self) -> usize;
    /// Writes the action in `[-1, 1]` for `obs` into `out` (`act_dim` values).
    fn act(&mut self, obs: &[f32], out: &mut [f32]);
    /// Forgets the memory (episode start); nothing to do for a memoryless policy.
    fn reset(&mut self);
}

impl Actor for ExportedPolicy {
    fn obs_dim(&self) -> usize {
        self.frame_dim()
    }

    fn act_dim(&self) -> usize {
        self.meta.act_dim
    }

    fn act(&mut self, obs: &[f32], out: &mut [f32]) {
        self.act_deterministic(obs, 1, out);
    }

    fn reset(&mut self) {
        self.reset_memory();
    }
}

/// One input branch: the columns it gathers, their buffer, an optional temporal convolution and
/// its MLP.
struct FlatBranch {
    cols: Vec<usize>,
    gathered: Vec<f32>,
    conv: Option<TemporalConv>,
    mlp: Stack,
}

impl FlatBranch {
    fn forward(&mut self, x: &[f32]) -> &[f32] {
        self.gathered.iter_mut().zip(&self.cols).for_each(|(g, &c)| *g = x[c]);
        match &mut self.conv {
            Some(conv) => self.mlp.forward(conv.forward(&self.gathered)),
            None => self.mlp.forward(&self.gathered),
        }
    }
}

/// The allocation-free actor of an exported policy.
pub struct FlatActor {
    norm: Option<RunningNorm>,
    head: PolicyHead,
    act_dim: usize,
    /// The window of a history policy.
    memory: Option<FrameStack>,
    /// The actor's row before normalisation: the observation, then the window.
    row: Vec<f32>,
    /// The row the network reads.
    x: Vec<f32>,
    branches: Vec<FlatBranch>,
    concat: Vec<f32>,
    trunk: Stack,
}

impl FlatActor {
    /// Copies the weights of `p` into per-row form; the memory starts empty.
    pub fn new(p: &ExportedPolicy) -> Self {
        let rows = (p.meta.head == PolicyHead::TanhGaussian).then_some(p.meta.act_dim);
        let params = &p.actor.params;
        let (branches, trunk) = match p.actor.arch() {
            Arch::Plain(m) => (Vec::new(), Stack::new(m, params, rows)),
            Arch::Branched { branches, trunk } => {
                let bs = branches
                    .iter()
                    .map(|b| {
                        let cols: Vec<usize> = b.cols.iter().flat_map(|r| r.clone()).collect();
                        FlatBranch {
                            gathered: vec![0.0; cols.len()],
                            cols,
                            conv: b.conv.as_ref().map(|c| TemporalConv::new(c, params)),
                            mlp: Stack::new(&b.mlp, params, None),
                        }
                    })
                    .collect();
                (bs, Stack::new(trunk, params, rows))
            }
        };
        Self {
            norm: p.norm.clone(),
            head: p.meta.head,
            act_dim: p.meta.act_dim,
            memory: p.meta.history.clone().map(FrameStack::new),
            row: vec![0.0; p.meta.obs_dim],
            x: vec![0.0; p.meta.obs_dim],
            concat: vec![0.0; trunk.in_dim()],
            branches,
            trunk,
        }
    }

    /// The network's output for the row in `self.x`.
    fn forward(&mut self) -> &[f32] {
        if self.branches.is_empty() {
            return self.trunk.forward(&self.x);
        }
        let mut col0 = 0;
        for b in &mut self.branches {
            let h = b.forward(&self.x);
            self.concat[col0..col0 + h.len()].copy_from_slice(h);
            col0 += h.len();
        }
        self.trunk.forward(&self.concat)
    }
}

impl Actor for FlatActor {
    fn obs_dim(&self) -> usize {
        let window = self.memory.as_ref().map_or(0, |m| m.config().width());
        self.row.len() - window
    }

    fn act_dim(&self) -> usize {
        self.act_dim
    }

    fn act(&mut self, obs: &[f32], out: &mut [f32]) {
        match &mut self.memory {
            Some(m) => m.push_row(obs, &mut self.row),
            None => self.row.copy_from_slice(obs),
        }
        match &self.norm {
            Some(n) => n.apply(&self.row, 1, &mut self.x),
            None => self.x.copy_from_slice(&self.row),
        }
        let head = self.head;
        let y = self.forward();
        for (o, &m) in out.iter_mut().zip(y) {
            *o = match head {
                PolicyHead::TanhGaussian => m.tanh(),
                PolicyHead::Tanh => m,
                PolicyHead::Gaussian => m.clamp(-1.0, 1.0),
            };
        }
    }

    fn reset(&mut self) {
        if let Some(m) = &mut self.memory {
            m.reset();
        }
    }
}
