//! A 1-D temporal convolution over a window of frames, the history encoder of a blind actor
//! (Lee et al. 2020 encode proprioceptive history with a temporal convolution; RMA's adaptation
//! module is a 1-D CNN over ≈ 50 steps).
//!
//! Input row: `T` frames of `C` channels, frame-major (`x[t·C + c]`, oldest frame first).
//! Output row: `W = (T − k)/s + 1` windows of `F` filters, window-major (`y[w·F + f]`):
//! `y[w, f] = relu(b_f + Σ_{j<k, c<C} W_f[j·C + c] · x[(w·s + j)·C + c])`.
//! A window's `k` frames are contiguous in the row, so the product is one dense layer over
//! `n·W` gathered rows (im2col without a copy per channel), and its output is already the
//! flattened `[n, W·F]` the branch MLP reads.

use crate::activation::Activation;
use crate::mlp::{Mlp, MlpCache};

/// Shape of a temporal convolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ConvSpec {
    /// Frames in the window `T`.
    pub frames: usize,
    /// Channels per frame `C`.
    pub channels: usize,
    /// Kernel length `k` [frames].
    pub kernel: usize,
    /// Stride `s` [frames].
    pub stride: usize,
    /// Filters `F`.
    pub filters: usize,
}

impl ConvSpec {
    /// Number of output windows `W`, or `None` when the shape is empty or the kernel is longer
    /// than the window.
    pub fn windows(&self) -> Option<usize> {
        let ok = self.channels > 0 && self.filters > 0 && self.stride > 0 && self.kernel > 0;
        (ok && self.kernel <= self.frames).then(|| (self.frames - self.kernel) / self.stride + 1)
    }

    /// Input width `T·C`.
    pub fn in_dim(&self) -> usize {
        self.frames * self.channels
    }

    /// Output width `W·F`.
    pub fn out_dim(&self) -> usize {
        self.windows().unwrap_or(0) * self.filters
    }
}

/// A temporal convolution: its shape and the one dense layer `k·C → F` (ReLU) it shares over
/// windows.
#[derive(Clone, Debug, PartialEq)]
pub struct Conv {
    /// Shape.
    pub spec: ConvSpec,
    /// The shared layer.
    pub mlp: Mlp,
}

/// Buffers of a [`Conv`] for up to `batch` rows.
#[derive(Clone, Debug)]
pub struct ConvCache {
    cols: Vec<f32>,
    mlp: MlpCache,
    dcols: Vec<f32>,
}

impl Conv {
    /// Lays out the shared layer's parameters at `offset` (advanced past them).
    pub fn layout(spec: ConvSpec, offset: &mut usize) -> Self {
        let relu = Activation::Relu;
        Self { spec, mlp: Mlp::layout(&[spec.kernel * spec.channels, spec.filters], relu, relu, offset) }
    }

    fn windows(&self) -> usize {
        self.spec.windows().unwrap_or(0)
    }

    /// Buffers for `batch` rows.
    pub fn cache(&self, batch: usize) -> ConvCache {
        let rows = batch * self.windows();
        let kc = self.spec.kernel * self.spec.channels;
        ConvCache { cols: vec![0.0; rows * kc], mlp: self.mlp.cache(rows), dcols: vec![0.0; rows * kc] }
    }

    /// Forward of `n` rows of `x` (`[n, T·C]`); returns `[n, W·F]`.
    pub fn forward<'c>(&self, params: &[f32], x: &[f32], n: usize, cache: &'c mut ConvCache) -> &'c [f32] {
        let (w, s) = (self.windows(), &self.spec);
        let (kc, step, t) = (s.kernel * s.channels, s.stride * s.channels, s.in_dim());
        for i in 0..n {
            for o in 0..w {
                let src = &x[i * t + o * step..i * t + o * step + kc];
                cache.cols[(i * w + o) * kc..(i * w + o + 1) * kc].copy_from_slice(src);
            }
        }
        self.mlp.forward(params, &cache.cols, n * w, &mut cache.mlp);
        cache.mlp.output(n * w)
    }

    /// The last forward's output `[n, W·F]` and the `∂L/∂y` buffer to fill before
    /// [`Conv::backward`], borrowed together.
    pub fn output_and_grad_mut<'c>(&self, cache: &'c mut ConvCache, n: usize) -> (&'c [f32], &'c mut [f32]) {
        cache.mlp.output_and_grad_mut(n * self.windows())
    }

    /// Backward of the last forward: accumulates nothing, overwrites the shared layer's slice
    /// of `grads` if given, and writes `∂L/∂x` (`[n, T·C]`) into `dx` if given.
    pub fn backward(
        &self,
        params: &[f32],
        n: usize,
        cache: &mut ConvCache,
        grads: Option<&mut [f32]>,
        dx: Option<&mut [f32]>,
    ) {
        let (w, s) = (self.windows(), &self.spec);
        let want_dx = dx.is_some();
        let dcols = want_dx.then_some(&mut cache.dcols[..]);
        self.mlp.backward(params, &cache.cols, n * w, &mut cache.mlp, grads, dcols);
        let Some(dx) = dx else { return };
        let (kc, step, t) = (s.kernel * s.channels, s.stride * s.channels, s.in_dim());
        dx[..n * t].iter_mut().for_each(|v| *v = 0.0);
        for i in 0..n {
            for o in 0..w {
                let src = &cache.dcols[(i * w + o) * kc..(i * w + o + 1) * kc];
                let dst = &mut dx[i * t + o * step..i * t + o * step + kc];
                dst.iter_mut().zip(src).for_each(|(d, g)| *d += g);
            }
        }
    }

    /// Multiply-adds of one input row.
    pub fn macs_per_row(&self) -> usize {
        self.windows() * self.spec.kernel * self.spec.channels * self.spec.filters
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn matches_a_direct_convolution() {
        // Direct formula of the module doc, as numpy would write it:
        //   y[w, f] = relu(b[f] + sum(W[f].reshape(k, C) * x.reshape(T, C)[w*s : w*s + k]))
        let spec = ConvSpec { frames: 7, channels: 3, kernel: 3, stride: 2, filters: 4 };
        let mut off = 0;
        let conv = Conv::layout(spec, &mut off);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let mut params = vec![0.0; off];
        conv.mlp.init(&mut params, &mut rng);
        let x: Vec<f32> = (0..2 * spec.in_dim()).map(|i| ((i * 37 % 11) as f32 - 5.0) / 7.0).collect();
        let mut cache = conv.cache(2);
        let y = conv.forward(&params, &x, 2, &mut cache).to_vec();
        let l = &conv.mlp.layers()[0];
        let w = spec.windows().expect("valid");
        assert_eq!(w, 3);
        for i in 0..2 {
            for o in 0..w {
                for f in 0..spec.filters {
                    let mut z = params[l.b + f];
                    for j in 0..spec.kernel * spec.channels {
                        z += params[l.w + f * l.inp + j] * x[i * spec.in_dim() + o * 2 * 3 + j];
                    }
                    let got = y[(i * w + o) * spec.filters + f];
                    assert!((got - z.max(0.0)).abs() < 1e-5, "row {i} window {o} filter {f}: {got} vs {z}");
                }
            }
        }
    }

    #[test]
    fn shape_checks() {
        let s = ConvSpec { frames: 4, channels: 2, kernel: 5, stride: 1, filters: 3 };
        assert_eq!(s.windows(), None, "kernel longer than the window");
        let s = ConvSpec { frames: 25, channels: 46, kernel: 5, stride: 2, filters: 32 };
        assert_eq!(s.windows(), Some(11));
        assert_eq!(s.out_dim(), 352);
    }
}
