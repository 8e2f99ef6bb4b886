//! The actor of an [`ExportedPolicy`] as a graph of ONNX operators.
//!
//! `obs` → [normalise: Cast f64, Sub mean, Div √(var + 1e-8), Cast f32, Clip ±clip — the same
//! f64 arithmetic as `RunningNorm::apply`] → per branch `Gather(axis 1)` of its columns →
//! `Gemm(transB = 1)` + `Relu` per hidden layer → `Concat(axis 1)` → trunk → head → `action`.
//! The SAC head keeps only the μ rows of the last layer (the action is `tanh μ`; the log-std
//! rows do not reach it).

use crate::model::{DOUBLE, FLOAT, INPUT_NAME, OUTPUT_NAME};
use hexapod_nn::mlp::Mlp;
use hexapod_nn::network::Arch;
use hexapod_nn::Activation;
use hexapod_rl::export::PolicyHead;
use hexapod_rl::ExportedPolicy;
use std::path::PathBuf;

/// Export failure.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The policy file did not load.
    #[error(transparent)]
    Policy(#[from] hexapod_rl::checkpoint::CheckpointError),
    /// Writing the model failed.
    #[error("{path}: {source}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
}

/// Initializer contents.
#[derive(Clone, Debug, PartialEq)]
pub enum TensorData {
    /// float.
    F32(Vec<f32>),
    /// double.
    F64(Vec<f64>),
    /// int64.
    I64(Vec<i64>),
}

/// A constant tensor of the graph.
#[derive(Clone, Debug, PartialEq)]
pub struct Initializer {
    /// Name.
    pub name: String,
    /// Shape.
    pub dims: Vec<i64>,
    /// Values.
    pub data: TensorData,
}

/// A node attribute.
#[derive(Clone, Debug, PartialEq)]
pub enum Attr {
    /// `int` attribute.
    Int(i64),
}

/// One operator.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// ONNX operator type.
    pub op: &'static str,
    /// Input value names.
    pub inputs: Vec<String>,
    /// Output value names.
    pub outputs: Vec<String>,
    /// Attributes.
    pub attrs: Vec<(&'static str, Attr)>,
}

/// A graph: inputs and outputs are `[batch, width]` float tensors. A memory (a history
/// policy's frame stack) is one more input/output pair of this kind.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Graph {
    /// Operators in execution order.
    pub nodes: Vec<Node>,
    /// Constants.
    pub initializers: Vec<Initializer>,
    /// `(name, width)` of each input.
    pub inputs: Vec<(String, usize)>,
    /// `(name, width)` of each output.
    pub outputs: Vec<(String, usize)>,
}

impl Graph {
    fn constant(&mut self, name: String, dims: Vec<i64>, data: TensorData) -> String {
        self.initializers.push(Initializer { name: name.clone(), dims, data });
        name
    }

    fn node(&mut self, op: &'static str, inputs: Vec<String>, attrs: Vec<(&'static str, Attr)>) -> String {
        let out = format!("v{}", self.nodes.len());
        self.nodes.push(Node { op, inputs, outputs: vec![out.clone()], attrs });
        out
    }

    fn clip(&mut self, x: String, lo: f32, hi: f32, tag: &str) -> String {
        let lo = self.constant(format!("{tag}.lo"), vec![], TensorData::F32(vec![lo]));
        let hi = self.constant(format!("{tag}.hi"), vec![], TensorData::F32(vec![hi]));
        self.node("Clip", vec![x, lo, hi], vec![])
    }

    /// `Gemm` + activation per layer; `rows` keeps only the first rows of the last layer.
    fn mlp(&mut self, mut x: String, mlp: &Mlp, params: &[f32], tag: &str, rows: Option<usize>) -> String {
        let n = mlp.layers().len();
        for (l, layer) in mlp.layers().iter().enumerate() {
            let out = if l + 1 == n { rows.unwrap_or(layer.out) } else { layer.out };
            let w = params[layer.w..layer.w + out * layer.inp].to_vec();
            let b = params[layer.b..layer.b + out].to_vec();
            let w = self.constant(
                format!("{tag}.l{l}.weight"),
                vec![out as i64, layer.inp as i64],
                TensorData::F32(w),
            );
            let b = self.constant(format!("{tag}.l{l}.bias"), vec![out as i64], TensorData::F32(b));
            x = self.node("Gemm", vec![x, w, b], vec![("transB", Attr::Int(1))]);
            x = match layer.act {
                Activation::Identity => x,
                Activation::Relu => self.node("Relu", vec![x], vec![]),
                Activation::Tanh => self.node("Tanh", vec![x], vec![]),
            };
        }
        x
    }
}

fn normalise(g: &mut Graph, x: String, p: &ExportedPolicy) -> String {
    let Some(n) = &p.norm else { return x };
    let d = n.mean.len() as i64;
    let std: Vec<f64> = n.var.iter().map(|v| (v + 1e-8).sqrt()).collect();
    let mean = g.constant("obs_norm.mean".into(), vec![d], TensorData::F64(n.mean.clone()));
    let std = g.constant("obs_norm.std".into(), vec![d], TensorData::F64(std));
    let x = g.node("Cast", vec![x], vec![("to", Attr::Int(DOUBLE))]);
    let x = g.node("Sub", vec![x, mean], vec![]);
    let x = g.node("Div", vec![x, std], vec![]);
    let x = g.node("Cast", vec![x], vec![("to", Attr::Int(FLOAT))]);
    g.clip(x, -n.clip, n.clip, "obs_norm")
}

/// The actor of `p` as a graph with input [`INPUT_NAME`] and output [`OUTPUT_NAME`].
pub fn policy_graph(p: &ExportedPolicy) -> Result<Graph, ExportError> {
    let (d, a) = (p.meta.obs_dim, p.meta.act_dim);
    let mut g = Graph {
        inputs: vec![(INPUT_NAME.into(), d)],
        outputs: vec![(OUTPUT_NAME.into(), a)],
        ..Graph::default()
    };
    let x = normalise(&mut g, INPUT_NAME.into(), p);
    let rows = (p.meta.head == PolicyHead::TanhGaussian).then_some(a);
    let params = &p.actor.params;
    let y = match p.actor.arch() {
        Arch::Plain(mlp) => g.mlp(x, mlp, params, "actor", rows),
        Arch::Branched { branches, trunk } => {
            let mut outs = Vec::new();
            for (k, br) in branches.iter().enumerate() {
                let idx: Vec<i64> = br.cols.iter().flat_map(|r| r.clone()).map(|c| c as i64).collect();
                let idx =
                    g.constant(format!("actor.b{k}.cols"), vec![idx.len() as i64], TensorData::I64(idx));
                let xk = g.node("Gather", vec![x.clone(), idx], vec![("axis", Attr::Int(1))]);
                outs.push(g.mlp(xk, &br.mlp, params, &format!("actor.b{k}"), None));
            }
            let h = g.node("Concat", outs, vec![("axis", Attr::Int(1))]);
            g.mlp(h, trunk, params, "actor.trunk", rows)
        }
    };
    let y = match p.meta.head {
        PolicyHead::TanhGaussian => g.node("Tanh", vec![y], vec![]),
        PolicyHead::Tanh => y,
        PolicyHead::Gaussian => g.clip(y, -1.0, 1.0, "head"),
    };
    g.nodes.push(Node { op: "Identity", inputs: vec![y], outputs: vec![OUTPUT_NAME.into()], attrs: vec![] });
    Ok(g)
}
