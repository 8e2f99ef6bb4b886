//! A network that owns its flat parameter vector: either one [`Mlp`], or a *branched* network
//! (the paper's modified actor, Fig. 7) where each branch reads a gathered subset of input
//! columns, the branch outputs are concatenated and a trunk MLP maps them to the output.
//!
//! Branched forward for input `x` `[n, d]`:
//! `x_k = x[:, cols_k]`, `h_k = f(x_k·W_kᵀ + b_k)` (branch MLP `k`), `h = [h_1 ‖ … ‖ h_K]`,
//! `y = trunk(h)`. Backward splits `∂L/∂h` by columns back into the branches and scatters the
//! branch input gradients into `∂L/∂x` (columns used by no branch get zero).

use crate::activation::Activation;
use crate::columns::{gather, gathered, scatter_add};
use crate::conv::{Conv, ConvCache, ConvSpec};
pub use crate::error::NetError;
use crate::mlp::{Mlp, MlpCache};
use rand::Rng;
use std::ops::Range;

/// One input branch: the input columns it reads (concatenated in order) and its MLP.
#[derive(Clone, Debug, PartialEq)]
pub struct Branch {
    /// Input column index ranges, gathered in this order.
    pub cols: Vec<Range<usize>>,
    /// An optional temporal convolution between the gathered columns and the MLP.
    pub conv: Option<Conv>,
    /// The branch MLP (its input width is the gathered width, or the convolution's output).
    pub mlp: Mlp,
}

/// Architecture of a [`Network`].
#[derive(Clone, Debug, PartialEq)]
pub enum Arch {
    /// One MLP on the whole input.
    Plain(Mlp),
    /// Input branches, concatenated, then a trunk MLP.
    Branched {
        /// The branches.
        branches: Vec<Branch>,
        /// The trunk (input width = sum of branch output widths).
        trunk: Mlp,
    },
}

/// Shape description used to build a [`Network`].
#[derive(Clone, Debug, PartialEq)]
pub enum NetSpec {
    /// Plain MLP: `in → hidden… → out`.
    Plain {
        /// Input width.
        inp: usize,
        /// Hidden widths.
        hidden: Vec<usize>,
        /// Output width.
        out: usize,
    },
    /// Branched: each branch `(cols, widths)` maps its gathered columns through `widths`, the
    /// trunk maps the concatenation through `hidden` to `out`.
    Branched {
        /// Full input width (columns outside every branch are ignored).
        inp: usize,
        /// `(input columns, hidden widths)` per branch.
        branches: Vec<(Vec<Range<usize>>, Vec<usize>)>,
        /// Per branch, an optional temporal convolution over its gathered columns (a window of
        /// frames) ahead of its MLP; missing entries mean none.
        convs: Vec<Option<ConvSpec>>,
        /// Trunk hidden widths.
        hidden: Vec<usize>,
        /// Output width.
        out: usize,
    },
}

/// A network with its parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Network {
    arch: Arch,
    in_dim: usize,
    /// Flat parameters (all layers, see [`Mlp`] for the layout).
    pub params: Vec<f32>,
}

/// Buffers of a [`Network`] for up to `batch` rows.
#[derive(Clone, Debug)]
pub struct NetCache {
    batch: usize,
    branch_in: Vec<Vec<f32>>,
    conv_caches: Vec<Option<ConvCache>>,
    branch_caches: Vec<MlpCache>,
    concat: Vec<f32>,
    concat_grad: Vec<f32>,
    branch_dx: Vec<Vec<f32>>,
    trunk: MlpCache,
}

fn sizes(inp: usize, hidden: &[usize], out: Option<usize>) -> Vec<usize> {
    let mut s = vec![inp];
    s.extend_from_slice(hidden);
    s.extend(out);
    s
}

impl Network {
    /// Builds a network with ReLU hidden layers and `output` activation, PyTorch default init.
    pub fn new(spec: &NetSpec, output: Activation, rng: &mut impl Rng) -> Result<Self, NetError> {
        // The products split across the engine's own pool; matrixmultiply's must stay single-threaded.
        crate::gemm::disable_matrixmultiply_threading();
        let mut off = 0;
        let relu = Activation::Relu;
        let (arch, in_dim) = match spec {
            NetSpec::Plain { inp, hidden, out } => {
                if *inp == 0 || *out == 0 || hidden.contains(&0) {
                    return Err(NetError::Empty);
                }
                (Arch::Plain(Mlp::layout(&sizes(*inp, hidden, Some(*out)), relu, output, &mut off)), *inp)
            }
            NetSpec::Branched { inp, branches, convs, hidden, out } => {
                let mut bs = Vec::new();
                for (k, (cols, widths)) in branches.iter().enumerate() {
                    if let Some(r) = cols.iter().find(|r| r.end > *inp || r.start > r.end) {
                        return Err(NetError::ColumnOutOfRange {
                            branch: k,
                            start: r.start,
                            end: r.end,
                            inp: *inp,
                        });
                    }
                    let width: usize = cols.iter().map(|r| r.len()).sum();
                    if width == 0 || widths.is_empty() || widths.contains(&0) {
                        return Err(NetError::Empty);
                    }
                    let conv = match convs.get(k).copied().flatten() {
                        Some(c) if c.windows().is_none() || c.in_dim() != width => {
                            let (frames, channels, kernel) = (c.frames, c.channels, c.kernel);
                            return Err(NetError::ConvShape { branch: k, frames, channels, kernel, width });
                        }
                        Some(c) => Some(Conv::layout(c, &mut off)),
                        None => None,
                    };
                    let mlp_in = conv.as_ref().map_or(width, |c| c.spec.out_dim());
                    let mlp = Mlp::layout(&sizes(mlp_in, widths, None), relu, relu, &mut off);
                    bs.push(Branch { cols: cols.clone(), conv, mlp });
                }
                let cat: usize = bs.iter().map(|b| b.mlp.out_dim()).sum();
                if bs.is_empty() || *out == 0 || hidden.contains(&0) {
                    return Err(NetError::Empty);
                }
                let trunk = Mlp::layout(&sizes(cat, hidden, Some(*out)), relu, output, &mut off);
                (Arch::Branched { branches: bs, trunk }, *inp)
            }
        };
        let mut net = Self { arch, in_dim, params: vec![0.0; off] };
        net.for_each_mlp(|m, p| m.init(p, rng));
        Ok(net)
    }

    fn for_each_mlp(&mut self, mut f: impl FnMut(&Mlp, &mut [f32])) {
        match &self.arch {
            Arch::Plain(m) => f(m, &mut self.params),
            Arch::Branched { branches, trunk } => {
                for b in branches {
                    if let Some(c) = &b.conv {
                        f(&c.mlp, &mut self.params);
                    }
                    f(&b.mlp, &mut self.params);
                }
                f(trunk, &mut self.params);
            }
        }
    }

    /// Every MLP in forward order (branches first, a branch's convolution layer before it).
    pub fn mlps(&self) -> Vec<&Mlp> {
        match &self.arch {
            Arch::Plain(m) => vec![m],
            Arch::Branched { branches, trunk } => branches
                .iter()
                .flat_map(|b| b.conv.as_ref().map(|c| &c.mlp).into_iter().chain([&b.mlp]))
                .chain([trunk])
                .collect(),
        }
    }

    /// Per-layer tensors as `(name, shape, range in params)`: `l{i}.weight` `[out, in]`,
    /// `l{i}.bias` `[out]` (plain), prefixed `branch{k}.` / `trunk.` when branched.
    pub fn named_tensors(&self) -> Vec<(String, Vec<usize>, Range<usize>)> {
        let named: Vec<(String, &Mlp)> = match &self.arch {
            Arch::Plain(m) => vec![(String::new(), m)],
            Arch::Branched { branches, trunk } => branches
                .iter()
                .enumerate()
                .flat_map(|(k, b)| {
                    let conv = b.conv.as_ref().map(|c| (format!("branch{k}.conv."), &c.mlp));
                    conv.into_iter().chain([(format!("branch{k}."), &b.mlp)])
                })
                .chain([("trunk.".to_string(), trunk)])
                .collect(),
        };
        let mut out = Vec::new();
        for (prefix, m) in named {
            for (i, l) in m.layers().iter().enumerate() {
                // A convolution's single layer is named `conv.weight` `[filters, kernel·channels]`.
                let name = |t: &str| match prefix.ends_with("conv.") {
                    true => format!("{prefix}{t}"),
                    false => format!("{prefix}l{i}.{t}"),
                };
                out.push((name("weight"), vec![l.out, l.inp], l.w..l.b));
                out.push((name("bias"), vec![l.out], l.b..l.b + l.out));
            }
        }
        out
    }

    /// The architecture.
    pub fn arch(&self) -> &Arch {
        &self.arch
    }

    /// Multiplies the output layer's parameters by `s`.
    pub fn scale_output_layer(&mut self, s: f32) {
        let head = match &self.arch {
            Arch::Plain(m) => m.clone(),
            Arch::Branched { trunk, .. } => trunk.clone(),
        };
        head.scale_last(&mut self.params, s);
    }

    /// Input width.
    pub fn in_dim(&self) -> usize {
        self.in_dim
    }

    /// Output width.
    pub fn out_dim(&self) -> usize {
        self.head().out_dim()
    }

    fn head(&self) -> &Mlp {
        match &self.arch {
            Arch::Plain(m) => m,
            Arch::Branched { trunk, .. } => trunk,
        }
    }

    /// Number of parameters.
    pub fn num_params(&self) -> usize {
        self.params.len()
    }

    /// Multiply-add count of one forward row (FLOP per row = 2× this).
    pub fn macs_per_row(&self) -> usize {
        let dense = |m: &Mlp| m.layers().iter().map(|l| l.inp * l.out).sum::<usize>();
        match &self.arch {
            Arch::Plain(m) => dense(m),
            Arch::Branched { branches, trunk } => {
                let conv = |b: &Branch| b.conv.as_ref().map_or(0, Conv::macs_per_row);
                branches.iter().map(|b| conv(b) + dense(&b.mlp)).sum::<usize>() + dense(trunk)
            }
        }
    }

    /// Allocates buffers for up to `batch` rows.
    pub fn cache(&self, batch: usize) -> NetCache {
        let (branches, trunk) = match &self.arch {
            Arch::Plain(m) => (&[][..], m),
            Arch::Branched { branches, trunk } => (branches.as_slice(), trunk),
        };
        NetCache {
            batch,
            branch_in: branches.iter().map(|b| vec![0.0; batch * gathered(&b.cols)]).collect(),
            conv_caches: branches.iter().map(|b| b.conv.as_ref().map(|c| c.cache(batch))).collect(),
            branch_caches: branches.iter().map(|b| b.mlp.cache(batch)).collect(),
            concat: vec![0.0; batch * if branches.is_empty() { 0 } else { trunk.in_dim() }],
            concat_grad: vec![0.0; batch * if branches.is_empty() { 0 } else { trunk.in_dim() }],
            branch_dx: branches
                .iter()
                .map(|b| vec![0.0; batch * gathered(&b.cols).max(b.mlp.in_dim())])
                .collect(),
            trunk: trunk.cache(batch),
        }
    }

    /// Forward pass of `n` rows of `x` (`[n, in_dim]`); returns the output `[n, out_dim]`.
    pub fn forward<'c>(&self, x: &[f32], n: usize, cache: &'c mut NetCache) -> &'c [f32] {
        assert!(n <= cache.batch, "network forward: batch {n} exceeds cache {}", cache.batch);
        match &self.arch {
            Arch::Plain(m) => m.forward(&self.params, x, n, &mut cache.trunk),
            Arch::Branched { branches, trunk } => {
                let cat = trunk.in_dim();
                let mut col0 = 0;
                for (k, b) in branches.iter().enumerate() {
                    gather(x, self.in_dim, n, &b.cols, &mut cache.branch_in[k]);
                    let input = match (&b.conv, &mut cache.conv_caches[k]) {
                        (Some(c), Some(cc)) => c.forward(&self.params, &cache.branch_in[k], n, cc),
                        _ => &cache.branch_in[k],
                    };
                    b.mlp.forward(&self.params, input, n, &mut cache.branch_caches[k]);
                    let w = b.mlp.out_dim();
                    let h = cache.branch_caches[k].output(n);
                    for i in 0..n {
                        cache.concat[i * cat + col0..i * cat + col0 + w]
                            .copy_from_slice(&h[i * w..(i + 1) * w]);
                    }
                    col0 += w;
                }
                trunk.forward(&self.params, &cache.concat, n, &mut cache.trunk);
            }
        }
        cache.trunk.output(n)
    }

    /// `∂L/∂y` buffer to fill before [`Network::backward`] (`[batch, out_dim]`).
    pub fn output_grad_mut<'c>(&self, cache: &'c mut NetCache) -> &'c mut [f32] {
        cache.trunk.output_grad_mut()
    }

    /// The last forward's output `[n, out_dim]` and the `∂L/∂y` buffer, borrowed together.
    pub fn output_and_grad_mut<'c>(&self, cache: &'c mut NetCache, n: usize) -> (&'c [f32], &'c mut [f32]) {
        cache.trunk.output_and_grad_mut(n)
    }

    /// Backward pass of the last forward (same `x`, `n`). Overwrites `grads` (layout of
    /// `params`) if given and writes `∂L/∂x` `[n, in_dim]` into `dx` if given.
    pub fn backward(
        &self,
        x: &[f32],
        n: usize,
        cache: &mut NetCache,
        mut grads: Option<&mut [f32]>,
        dx: Option<&mut [f32]>,
    ) {
        match &self.arch {
            Arch::Plain(m) => m.backward(&self.params, x, n, &mut cache.trunk, grads, dx),
            Arch::Branched { branches, trunk } => {
                let cat = trunk.in_dim();
                let cg = &mut cache.concat_grad[..n * cat];
                trunk.backward(
                    &self.params,
                    &cache.concat,
                    n,
                    &mut cache.trunk,
                    grads.as_deref_mut(),
                    Some(cg),
                );
                let mut dx = dx;
                if let Some(d) = dx.as_deref_mut() {
                    d[..n * self.in_dim].iter_mut().for_each(|v| *v = 0.0);
                }
                let mut col0 = 0;
                for (k, b) in branches.iter().enumerate() {
                    let w = b.mlp.out_dim();
                    let og = cache.branch_caches[k].output_grad_mut();
                    for i in 0..n {
                        og[i * w..(i + 1) * w]
                            .copy_from_slice(&cache.concat_grad[i * cat + col0..i * cat + col0 + w]);
                    }
                    col0 += w;
                    let bcache = &mut cache.branch_caches[k];
                    match (&b.conv, &mut cache.conv_caches[k]) {
                        (Some(c), Some(cc)) => {
                            let (y, dy) = c.output_and_grad_mut(cc, n);
                            b.mlp.backward(&self.params, y, n, bcache, grads.as_deref_mut(), Some(dy));
                            let bdx = dx.is_some().then_some(&mut cache.branch_dx[k][..]);
                            c.backward(&self.params, n, cc, grads.as_deref_mut(), bdx);
                        }
                        _ => {
                            let bdx = dx.is_some().then_some(&mut cache.branch_dx[k][..]);
                            let xin = &cache.branch_in[k];
                            b.mlp.backward(&self.params, xin, n, bcache, grads.as_deref_mut(), bdx);
                        }
                    }
                    if let Some(d) = dx.as_deref_mut() {
                        scatter_add(&cache.branch_dx[k], self.in_dim, n, &b.cols, d);
                    }
                }
            }
        }
    }
}

impl NetCache {
    /// Maximum batch.
    pub fn batch(&self) -> usize {
        self.batch
    }
}
