//! A reference interpreter for the few ONNX operators the exporter writes, straight from the
//! operator definitions of the ONNX spec (opset 17), in f64 with `Cast to FLOAT` rounding to
//! f32. It lets the tests run an exported graph without an ONNX runtime; scripts/onnx_check.py
//! checks the same graphs with onnxruntime.

use hexapod_onnx::graph::{Attr, Graph, Node, TensorData};
use std::collections::HashMap;

/// A dense tensor, row-major.
#[derive(Clone, Debug)]
pub struct Tensor {
    pub shape: Vec<usize>,
    pub data: Vec<f64>,
}

impl Tensor {
    pub fn new(shape: Vec<usize>, data: Vec<f64>) -> Self {
        assert_eq!(shape.iter().product::<usize>(), data.len(), "shape {shape:?}");
        Self { shape, data }
    }
}

fn attr_int(n: &Node, name: &str) -> Option<i64> {
    n.attrs.iter().find(|(k, _)| *k == name).and_then(|(_, a)| match a {
        Attr::Int(i) => Some(*i),
        _ => None,
    })
}

fn attr_ints(n: &Node, name: &str) -> Option<Vec<i64>> {
    n.attrs.iter().find(|(k, _)| *k == name).and_then(|(_, a)| match a {
        Attr::Ints(v) => Some(v.clone()),
        _ => None,
    })
}

/// `data[:, idx]` of a 2-D tensor (`Gather`, axis 1, 1-D indices).
fn gather(x: &Tensor, idx: &Tensor) -> Tensor {
    let (n, d) = (x.shape[0], x.shape[1]);
    let cols: Vec<usize> = idx.data.iter().map(|&v| v as usize).collect();
    let data = (0..n).flat_map(|i| cols.iter().map(move |&c| (i, c))).map(|(i, c)| {
        assert!(c < d, "Gather index {c} out of {d}");
        x.data[i * d + c]
    });
    Tensor::new(vec![n, cols.len()], data.collect())
}

fn concat(xs: &[&Tensor]) -> Tensor {
    let n = xs[0].shape[0];
    let w: usize = xs.iter().map(|t| t.shape[1]).sum();
    let mut data = Vec::with_capacity(n * w);
    for i in 0..n {
        for t in xs {
            assert_eq!(t.shape[0], n, "Concat batch");
            data.extend_from_slice(&t.data[i * t.shape[1]..(i + 1) * t.shape[1]]);
        }
    }
    Tensor::new(vec![n, w], data)
}

/// `A·Bᵀ + C` (`Gemm`, transB = 1).
fn gemm(a: &Tensor, b: &Tensor, c: &Tensor) -> Tensor {
    let (n, k, m) = (a.shape[0], a.shape[1], b.shape[0]);
    assert_eq!(b.shape[1], k, "Gemm inner width");
    let data = (0..n * m).map(|o| {
        let (i, j) = (o / m, o % m);
        c.data[j] + (0..k).map(|q| a.data[i * k + q] * b.data[j * k + q]).sum::<f64>()
    });
    Tensor::new(vec![n, m], data.collect())
}

/// `Conv` over one spatial axis: `y[n, f, w] = B[f] + Σ_{c, j} W[f, c, j] · x[n, c, w·s + j]`.
fn conv1d(x: &Tensor, w: &Tensor, b: &Tensor, stride: usize) -> Tensor {
    let (n, c, t) = (x.shape[0], x.shape[1], x.shape[2]);
    let (f, k) = (w.shape[0], w.shape[2]);
    assert_eq!(w.shape[1], c, "Conv channels");
    let out = (t - k) / stride + 1;
    let mut y = vec![0.0; n * f * out];
    for i in 0..n {
        for fi in 0..f {
            for o in 0..out {
                let mut z = b.data[fi];
                for ci in 0..c {
                    for j in 0..k {
                        z += w.data[(fi * c + ci) * k + j] * x.data[(i * c + ci) * t + o * stride + j];
                    }
                }
                y[(i * f + fi) * out + o] = z;
            }
        }
    }
    Tensor::new(vec![n, f, out], y)
}

fn transpose3(x: &Tensor, perm: &[i64]) -> Tensor {
    let s = &x.shape;
    let shape: Vec<usize> = perm.iter().map(|&p| s[p as usize]).collect();
    let mut data = vec![0.0; x.data.len()];
    for a in 0..s[0] {
        for b in 0..s[1] {
            for c in 0..s[2] {
                let src = [a, b, c];
                let d: Vec<usize> = perm.iter().map(|&p| src[p as usize]).collect();
                data[(d[0] * shape[1] + d[1]) * shape[2] + d[2]] = x.data[(a * s[1] + b) * s[2] + c];
            }
        }
    }
    Tensor::new(shape, data)
}

fn reshape(x: &Tensor, to: &Tensor) -> Tensor {
    let shape: Vec<usize> =
        to.data.iter().enumerate().map(|(i, &v)| if v == 0.0 { x.shape[i] } else { v as usize }).collect();
    Tensor::new(shape, x.data.clone())
}

/// `x op y` with `y` of shape `[D]` broadcast over the rows of `x`.
fn rowwise(x: &Tensor, y: &Tensor, op: fn(f64, f64) -> f64) -> Tensor {
    let d = y.data.len();
    Tensor::new(x.shape.clone(), x.data.iter().enumerate().map(|(i, &v)| op(v, y.data[i % d])).collect())
}

fn map(x: &Tensor, f: impl Fn(f64) -> f64) -> Tensor {
    Tensor::new(x.shape.clone(), x.data.iter().map(|&v| f(v)).collect())
}

fn apply(n: &Node, i: &[&Tensor]) -> Tensor {
    match n.op {
        "Gather" => {
            assert_eq!(attr_int(n, "axis"), Some(1));
            gather(i[0], i[1])
        }
        "Concat" => concat(i),
        "Gemm" => gemm(i[0], i[1], i[2]),
        "Conv" => conv1d(i[0], i[1], i[2], attr_ints(n, "strides").expect("strides")[0] as usize),
        "Transpose" => transpose3(i[0], &attr_ints(n, "perm").expect("perm")),
        "Reshape" => reshape(i[0], i[1]),
        "Relu" => map(i[0], |v| v.max(0.0)),
        "Tanh" => map(i[0], f64::tanh),
        "Identity" => i[0].clone(),
        "Clip" => map(i[0], |v| v.clamp(i[1].data[0], i[2].data[0])),
        "Cast" if attr_int(n, "to") == Some(1) => map(i[0], |v| v as f32 as f64),
        "Cast" => i[0].clone(),
        "Sub" => rowwise(i[0], i[1], |a, b| a - b),
        "Div" => rowwise(i[0], i[1], |a, b| a / b),
        op => panic!("operator {op} is not interpreted"),
    }
}

/// Runs `g` on named inputs; returns every graph output by name.
pub fn run(g: &Graph, inputs: &[(&str, Tensor)]) -> HashMap<String, Tensor> {
    let mut vals: HashMap<String, Tensor> = inputs.iter().map(|(k, v)| (k.to_string(), v.clone())).collect();
    for t in &g.initializers {
        let data = match &t.data {
            TensorData::F32(v) => v.iter().map(|&x| x as f64).collect(),
            TensorData::F64(v) => v.clone(),
            TensorData::I64(v) => v.iter().map(|&x| x as f64).collect(),
        };
        vals.insert(t.name.clone(), Tensor::new(t.dims.iter().map(|&d| d as usize).collect(), data));
    }
    for n in &g.nodes {
        let ins: Vec<&Tensor> =
            n.inputs.iter().map(|s| vals.get(s).unwrap_or_else(|| panic!("no value {s}"))).collect();
        let y = apply(n, &ins);
        vals.insert(n.outputs[0].clone(), y);
    }
    g.outputs.iter().map(|(name, _)| (name.clone(), vals[name].clone())).collect()
}
