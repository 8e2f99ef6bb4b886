//! The layers of an exported actor in per-row form, each with its output buffer allocated at
//! load: dense layers as dot products over rows of `W` (`y_i = f(b_i + Σ_k W_ik x_k)`) and a
//! temporal convolution as the same shared dense layer over each window of frames.
//!
//! The learner's engine (`hexapod-nn`) multiplies through `matrixmultiply`, which allocates its
//! packing buffers on every product; a control loop must not. Each dot product accumulates in
//! f64, so the actions stay near an f64 evaluation of the weights (1.8e-6 on white-noise frames
//! of the blind actor, whose f32 engine lies 1.6e-5 away there) and agree with the engine's up
//! to the engine's rounding (within 1e-5 along evaluation episodes, asserted by the tests).

use hexapod_nn::{Activation, Conv, Mlp};

/// Lanes of [`dot`]'s partial sums.
const LANES: usize = 8;

/// `Σ_k w_k x_k`, accumulated in f64 over `LANES` interleaved partial sums (independent sums
/// the compiler keeps in vector registers).
fn dot(w: &[f32], x: &[f32]) -> f64 {
    let mut acc = [0.0f64; LANES];
    let (wc, xc) = (w.chunks_exact(LANES), x.chunks_exact(LANES));
    let tail: f64 =
        wc.remainder().iter().zip(xc.remainder()).map(|(w, x)| f64::from(*w) * f64::from(*x)).sum();
    for (w, x) in wc.zip(xc) {
        for l in 0..LANES {
            acc[l] += f64::from(w[l]) * f64::from(x[l]);
        }
    }
    acc.iter().sum::<f64>() + tail
}

/// One dense layer, weights row-major `[out, inp]`.
pub(crate) struct Dense {
    w: Vec<f32>,
    b: Vec<f32>,
    inp: usize,
    act: Activation,
}

impl Dense {
    /// Output width.
    pub(crate) fn out_dim(&self) -> usize {
        self.b.len()
    }

    /// Input width.
    pub(crate) fn in_dim(&self) -> usize {
        self.inp
    }

    pub(crate) fn forward(&self, x: &[f32], y: &mut [f32]) {
        for (i, yi) in y.iter_mut().enumerate() {
            let row = &self.w[i * self.inp..(i + 1) * self.inp];
            let z = (dot(row, x) + f64::from(self.b[i])) as f32;
            *yi = match self.act {
                Activation::Identity => z,
                Activation::Relu => z.max(0.0),
                Activation::Tanh => z.tanh(),
            };
        }
    }
}

/// Layers of one MLP with their output buffers.
pub(crate) struct Stack {
    layers: Vec<Dense>,
    bufs: Vec<Vec<f32>>,
}

impl Stack {
    /// Copies the layers of `mlp` out of `params`; `rows` keeps only the first rows of the last
    /// layer (the SAC head's μ, whose log-σ half a deterministic action never reads).
    pub(crate) fn new(mlp: &Mlp, params: &[f32], rows: Option<usize>) -> Self {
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
        let bufs = layers.iter().map(|d| vec![0.0; d.out_dim()]).collect();
        Self { layers, bufs }
    }

    /// Input width.
    pub(crate) fn in_dim(&self) -> usize {
        self.layers.first().map_or(0, Dense::in_dim)
    }

    pub(crate) fn forward(&mut self, x: &[f32]) -> &[f32] {
        for l in 0..self.layers.len() {
            let (done, rest) = self.bufs.split_at_mut(l);
            let input = if l == 0 { x } else { &done[l - 1] };
            self.layers[l].forward(input, &mut rest[0]);
        }
        self.bufs.last().map_or(&[], |b| b.as_slice())
    }
}

/// A temporal convolution (`hexapod_nn::conv`): over a frame-major window `x[t·C + c]`, output
/// window `w` is the shared layer `k·C → F` (ReLU) applied to the `k` contiguous frames from
/// frame `w·s`, written window-major (`y[w·F + f]`), the row the branch's MLP reads.
pub(crate) struct TemporalConv {
    shared: Dense,
    windows: usize,
    /// Input columns between the starts of two windows, `s·C`.
    step: usize,
    y: Vec<f32>,
}

impl TemporalConv {
    pub(crate) fn new(conv: &Conv, params: &[f32]) -> Self {
        let s = conv.spec;
        let mut shared = Stack::new(&conv.mlp, params, None).layers;
        let windows = s.windows().unwrap_or(0);
        Self {
            // `Conv::layout` gives the convolution exactly one layer.
            shared: shared.remove(0),
            windows,
            step: s.stride * s.channels,
            y: vec![0.0; windows * s.filters],
        }
    }

    pub(crate) fn forward(&mut self, x: &[f32]) -> &[f32] {
        let (kc, f) = (self.shared.in_dim(), self.shared.out_dim());
        for w in 0..self.windows {
            let frames = &x[w * self.step..w * self.step + kc];
            self.shared.forward(frames, &mut self.y[w * f..(w + 1) * f]);
        }
        &self.y
    }
}
