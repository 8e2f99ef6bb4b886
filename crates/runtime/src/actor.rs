//! The actor of a policy for one observation at a time, with every buffer allocated at load.
//!
//! The learner's engine (`hexapod-nn`) multiplies through `matrixmultiply`, which allocates
//! its packing buffers on every product; a control loop must not. [`FlatActor`] runs the same
//! network as dot products over rows of `W` (`y_i = f(b_i + Σ_k W_ik x_k)`), so its actions
//! equal the engine's up to float rounding (the test bounds the difference), and
//! [`Actor`] lets the loop run either (the engine's, for bit-exact comparisons with
//! `hexapod eval`).

use hexapod_nn::{Activation, Arch, Mlp};
use hexapod_rl::export::PolicyHead;
use hexapod_rl::normalize::RunningNorm;
use hexapod_rl::{ExportedPolicy, Policy};

/// A deterministic policy for one observation.
pub trait Actor {
    /// Observation width.
    fn obs_dim(&self) -> usize;
    /// Writes the action in `[-1, 1]` for `obs` into `out`.
    fn act(&mut self, obs: &[f32], out: &mut [f32]);
}

impl Actor for ExportedPolicy {
    fn obs_dim(&self) -> usize {
        self.meta.obs_dim
    }

    fn act(&mut self, obs: &[f32], out: &mut [f32]) {
        self.act_deterministic(obs, 1, out);
    }
}

struct Dense {
    w: Vec<f32>,
    b: Vec<f32>,
    inp: usize,
    act: Activation,
}

impl Dense {
    fn forward(&self, x: &[f32], y: &mut [f32]) {
        for (i, yi) in y.iter_mut().enumerate() {
            let row = &self.w[i * self.inp..(i + 1) * self.inp];
            let z = self.b[i] + row.iter().zip(x).map(|(w, x)| w * x).sum::<f32>();
            *yi = match self.act {
                Activation::Identity => z,
                Activation::Relu => z.max(0.0),
                Activation::Tanh => z.tanh(),
            };
        }
    }
}

/// Layers with their output buffers.
struct Stack {
    layers: Vec<Dense>,
    bufs: Vec<Vec<f32>>,
}

impl Stack {
    /// `rows` keeps only the first rows of the last layer (the SAC head's μ).
    fn new(mlp: &Mlp, params: &[f32], rows: Option<usize>) -> Self {
        let n = mlp.layers().len();
        let layers: Vec<Dense> = mlp
            .layers()
            .iter()
            .enumerate()
            .map(|(l, ly)| {
                let out = if l + 1 == n { rows.unwrap_or(ly.out) } else { ly.out };
                Dense {
                    w: params[ly.w..ly.w + out * ly.inp].to_vec(),
                    b: params[ly.b..ly.b + out].to_vec(),
                    inp: ly.inp,
                    act: ly.act,
                }
            })
            .collect();
        let bufs = layers.iter().map(|d| vec![0.0; d.b.len()]).collect();
        Self { layers, bufs }
    }

    fn forward(&mut self, x: &[f32]) -> &[f32] {
        for l in 0..self.layers.len() {
            let (done, rest) = self.bufs.split_at_mut(l);
            let input = if l == 0 { x } else { &done[l - 1] };
            self.layers[l].forward(input, &mut rest[0]);
        }
        self.bufs.last().map_or(&[], |b| b.as_slice())
    }
}

/// The allocation-free actor of an exported policy.
pub struct FlatActor {
    norm: Option<RunningNorm>,
    head: PolicyHead,
    x: Vec<f32>,
    branches: Vec<(Vec<usize>, Vec<f32>, Stack)>,
    concat: Vec<f32>,
    trunk: Stack,
}

impl FlatActor {
    /// Copies the weights of `p` into per-row form.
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
                        let buf = vec![0.0; cols.len()];
                        (cols, buf, Stack::new(&b.mlp, params, None))
                    })
                    .collect();
                (bs, Stack::new(trunk, params, rows))
            }
        };
        let concat = vec![0.0; trunk.layers.first().map_or(0, |d| d.inp)];
        Self {
            norm: p.norm.clone(),
            head: p.meta.head,
            x: vec![0.0; p.meta.obs_dim],
            branches,
            concat,
            trunk,
        }
    }
}

impl Actor for FlatActor {
    fn obs_dim(&self) -> usize {
        self.x.len()
    }

    fn act(&mut self, obs: &[f32], out: &mut [f32]) {
        match &self.norm {
            Some(n) => n.apply(obs, 1, &mut self.x),
            None => self.x.copy_from_slice(obs),
        }
        let y = if self.branches.is_empty() {
            self.trunk.forward(&self.x)
        } else {
            let mut col0 = 0;
            for (cols, buf, stack) in &mut self.branches {
                buf.iter_mut().zip(cols.iter()).for_each(|(b, &c)| *b = self.x[c]);
                let h = stack.forward(buf);
                self.concat[col0..col0 + h.len()].copy_from_slice(h);
                col0 += h.len();
            }
            self.trunk.forward(&self.concat)
        };
        for (o, &m) in out.iter_mut().zip(y) {
            *o = match self.head {
                PolicyHead::TanhGaussian => m.tanh(),
                PolicyHead::Tanh => m,
                PolicyHead::Gaussian => m.clamp(-1.0, 1.0),
            };
        }
    }
}
