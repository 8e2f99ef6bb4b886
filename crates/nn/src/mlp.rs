//! A dense multilayer perceptron as a *layout* over a flat parameter slice.
//!
//! Layer `l` maps `[n, in_l] → [n, out_l]`: `Y_l = f_l(X_l·W_lᵀ + b_l)` with `W_l` stored
//! row-major `[out_l, in_l]` followed by `b_l` `[out_l]` in the flat parameter vector (the
//! PyTorch `nn.Linear` convention). Offsets are absolute, so several MLPs can share one flat
//! vector (see [`crate::Network`]), which keeps Adam, Polyak averaging and checkpoints one loop.
//!
//! Backward for upstream gradient `dY_l`: `dZ = dY ⊙ f'`, `dW = dZᵀ·X`, `db = Σ_rows dZ`,
//! `dX = dZ·W`. All buffers live in an [`MlpCache`] sized for a maximum batch.

use crate::activation::{act_backward, bias_act_forward, bias_grad, Activation};
use crate::gemm::{gemm_nn, gemm_nn_epi, gemm_nt_epi, gemm_tn};
use rand::Rng;

/// One dense layer's shape and where its parameters live.
#[derive(Clone, Debug, PartialEq)]
pub struct Layer {
    /// Input width.
    pub inp: usize,
    /// Output width.
    pub out: usize,
    /// Activation after the bias.
    pub act: Activation,
    /// Offset of `W` (`out·inp` values) in the flat parameter vector.
    pub w: usize,
    /// Offset of `b` (`out` values).
    pub b: usize,
}

/// Layer layout of one MLP.
#[derive(Clone, Debug, PartialEq)]
pub struct Mlp {
    layers: Vec<Layer>,
}

/// Forward activations and backward deltas of one MLP for up to `batch` rows.
#[derive(Clone, Debug)]
pub struct MlpCache {
    batch: usize,
    /// Output of each layer, `[batch, out_l]`.
    acts: Vec<Vec<f32>>,
    /// Gradient w.r.t. each layer's output, `[batch, out_l]`.
    deltas: Vec<Vec<f32>>,
}

impl Mlp {
    /// Lays out layers `sizes[0] → sizes[1] → …`, `hidden` after every layer but the last,
    /// `output` after the last; parameters start at `*offset`, which is advanced.
    pub fn layout(sizes: &[usize], hidden: Activation, output: Activation, offset: &mut usize) -> Self {
        let n = sizes.len().saturating_sub(1);
        let layers = (0..n)
            .map(|l| {
                let (inp, out) = (sizes[l], sizes[l + 1]);
                let w = *offset;
                *offset += inp * out + out;
                let act = if l + 1 == n { output } else { hidden };
                Layer { inp, out, act, w, b: w + inp * out }
            })
            .collect();
        Self { layers }
    }

    /// The layers.
    pub fn layers(&self) -> &[Layer] {
        &self.layers
    }

    /// Input width.
    pub fn in_dim(&self) -> usize {
        self.layers.first().map_or(0, |l| l.inp)
    }

    /// Output width.
    pub fn out_dim(&self) -> usize {
        self.layers.last().map_or(0, |l| l.out)
    }

    /// PyTorch `nn.Linear` default init: `W, b ~ U(−1/√in, 1/√in)`.
    pub fn init(&self, params: &mut [f32], rng: &mut impl Rng) {
        for l in &self.layers {
            let bound = 1.0 / (l.inp as f32).sqrt();
            for v in &mut params[l.w..l.b + l.out] {
                *v = rng.gen_range(-bound..bound);
            }
        }
    }

    /// Scales the last layer's weights and bias by `s` (small output init for policy heads).
    pub fn scale_last(&self, params: &mut [f32], s: f32) {
        if let Some(l) = self.layers.last() {
            params[l.w..l.b + l.out].iter_mut().for_each(|v| *v *= s);
        }
    }

    /// Allocates the buffers for batches of up to `batch` rows.
    pub fn cache(&self, batch: usize) -> MlpCache {
        let bufs = || self.layers.iter().map(|l| vec![0.0; batch * l.out]).collect();
        MlpCache { batch, acts: bufs(), deltas: bufs() }
    }

    /// Forward pass of `n` rows of `x` (`[n, in]`); the output is `cache.output(n)`.
    pub fn forward(&self, params: &[f32], x: &[f32], n: usize, cache: &mut MlpCache) {
        assert!(n <= cache.batch && x.len() >= n * self.in_dim(), "mlp forward: batch or input too small");
        for (l, layer) in self.layers.iter().enumerate() {
            let (done, rest) = cache.acts.split_at_mut(l);
            let input: &[f32] = if l == 0 { x } else { &done[l - 1] };
            let y = &mut rest[0][..n * layer.out];
            let (w, bias) = (&params[layer.w..layer.b], &params[layer.b..layer.b + layer.out]);
            let epi = |_: usize, rows: &mut [f32]| bias_act_forward(rows, bias, layer.act);
            gemm_nt_epi(n, layer.out, layer.inp, input, w, 0.0, y, Some(&epi));
        }
    }

    /// Backward pass for the last forward of `n` rows of `x`. The caller first writes
    /// `∂L/∂Y` into [`MlpCache::output_grad_mut`]. Writes (overwrites) parameter gradients into
    /// `grads` (same layout as `params`) if given, and `∂L/∂X` (`[n, in]`) into `dx` if given.
    pub fn backward(
        &self,
        params: &[f32],
        x: &[f32],
        n: usize,
        cache: &mut MlpCache,
        mut grads: Option<&mut [f32]>,
        dx: Option<&mut [f32]>,
    ) {
        if let Some(top) = self.layers.last() {
            let l = self.layers.len() - 1;
            act_backward(&mut cache.deltas[l][..n * top.out], &cache.acts[l][..n * top.out], top.act);
        }
        // Invariant: deltas[l] holds dZ_l = ∂L/∂Y_l ⊙ f_l' (fused into the dX product below).
        for l in (0..self.layers.len()).rev() {
            let layer = &self.layers[l];
            let (lo, hi) = cache.deltas.split_at_mut(l);
            let dz = &mut hi[0][..n * layer.out];
            let input: &[f32] = if l == 0 { x } else { &cache.acts[l - 1][..n * layer.inp] };
            if let Some(g) = grads.as_deref_mut() {
                let (gw, gb) = g[layer.w..layer.b + layer.out].split_at_mut(layer.out * layer.inp);
                gemm_tn(layer.out, layer.inp, n, dz, input, 0.0, gw);
                bias_grad(dz, gb);
            }
            let w = &params[layer.w..layer.b];
            if l > 0 {
                let (y_prev, act_prev) = (&cache.acts[l - 1], self.layers[l - 1].act);
                let d = layer.inp;
                let epi = |r0: usize, rows: &mut [f32]| {
                    act_backward(rows, &y_prev[r0 * d..r0 * d + rows.len()], act_prev)
                };
                gemm_nn_epi(n, layer.inp, layer.out, dz, w, 0.0, &mut lo[l - 1][..n * layer.inp], Some(&epi));
            }
        }
        if let (Some(dx), Some(first)) = (dx, self.layers.first()) {
            gemm_nn(
                n,
                first.inp,
                first.out,
                &cache.deltas[0][..n * first.out],
                &params[first.w..first.b],
                0.0,
                dx,
            );
        }
    }
}

impl MlpCache {
    /// Maximum batch.
    pub fn batch(&self) -> usize {
        self.batch
    }

    /// Output of the last forward, `[n, out]`.
    pub fn output(&self, n: usize) -> &[f32] {
        let last = self.acts.last().map_or(&[][..], |v| v.as_slice());
        &last[..n * last.len() / self.batch.max(1)]
    }

    /// The last forward's output `[n, out]` together with the `∂L/∂Y` buffer `[batch, out]`.
    pub fn output_and_grad_mut(&mut self, n: usize) -> (&[f32], &mut [f32]) {
        let out = self.acts.last().map_or(0, |v| v.len() / self.batch.max(1));
        match (self.acts.last(), self.deltas.last_mut()) {
            (Some(y), Some(d)) => (&y[..n * out], d.as_mut_slice()),
            _ => (&[], &mut []),
        }
    }

    /// Buffer for `∂L/∂Y` of the output layer, `[batch, out]` (use the first `n` rows).
    pub fn output_grad_mut(&mut self) -> &mut [f32] {
        self.deltas.last_mut().map_or(&mut [][..], |v| v.as_mut_slice())
    }
}
