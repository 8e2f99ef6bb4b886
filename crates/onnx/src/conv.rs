//! A branch's temporal convolution (`hexapod_nn::conv`) as ONNX operators.
//!
//! The engine's branch input is `T` frames of `C` channels, frame-major (`x[t·C + c]`), and its
//! output `W` windows of `F` filters, window-major (`y[w·F + f]`). ONNX `Conv` wants
//! `[batch, C, T]` and gives `[batch, F, W]`, so: `Gather(axis 1)` of the branch's columns in
//! channel-major order → `Reshape [0, C, T]` → `Conv(strides = [s])` with weight `[F, C, k]`
//! (`weight[f, c, j] = W_f[j·C + c]` of the engine's shared layer) and bias `[F]` → `Relu` →
//! `Transpose [0, 2, 1]` → `Reshape [0, W·F]`: the window-major row the branch MLP reads.

use crate::graph::{Attr, Graph, TensorData};
use hexapod_nn::Conv;
use std::ops::Range;

/// The convolution `c` over the columns `cols` of `x`; returns its `[batch, W·F]` output.
pub(crate) fn temporal_conv(
    g: &mut Graph,
    x: String,
    cols: &[Range<usize>],
    c: &Conv,
    params: &[f32],
    tag: &str,
) -> String {
    let s = c.spec;
    let (t, ch, k, f) = (s.frames, s.channels, s.kernel, s.filters);
    let flat: Vec<usize> = cols.iter().flat_map(|r| r.clone()).collect();
    // Column (channel c, frame t) of the [C, T] layout is engine column t·C + c.
    let idx = (0..ch).flat_map(|c| (0..t).map(move |t| (t, c))).map(|(t, c)| flat[t * ch + c] as i64);
    let xk = g.gather_cols(x, idx.collect(), format!("{tag}.conv.cols"));
    let shape =
        g.constant(format!("{tag}.conv.in_shape"), vec![3], TensorData::I64(vec![0, ch as i64, t as i64]));
    let xk = g.node("Reshape", vec![xk, shape], vec![]);
    let layer = &c.mlp.layers()[0];
    let mut w = vec![0.0; f * ch * k];
    for fi in 0..f {
        for ci in 0..ch {
            for j in 0..k {
                w[(fi * ch + ci) * k + j] = params[layer.w + fi * layer.inp + j * ch + ci];
            }
        }
    }
    let dims = vec![f as i64, ch as i64, k as i64];
    let w = g.constant(format!("{tag}.conv.weight"), dims, TensorData::F32(w));
    let b = params[layer.b..layer.b + f].to_vec();
    let b = g.constant(format!("{tag}.conv.bias"), vec![f as i64], TensorData::F32(b));
    let attrs =
        vec![("kernel_shape", Attr::Ints(vec![k as i64])), ("strides", Attr::Ints(vec![s.stride as i64]))];
    let y = g.node("Conv", vec![xk, w, b], attrs);
    let y = g.activation(y, layer.act);
    let y = g.node("Transpose", vec![y], vec![("perm", Attr::Ints(vec![0, 2, 1]))]);
    let out = s.out_dim() as i64;
    let shape = g.constant(format!("{tag}.conv.out_shape"), vec![2], TensorData::I64(vec![0, out]));
    g.node("Reshape", vec![y, shape], vec![])
}
