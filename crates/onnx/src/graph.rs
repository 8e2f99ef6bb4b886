//! The graph type of an exported actor (operators, constants, inputs, outputs) and the
//! builders the actor's parts share: constants, index gathers, dense layers, activations.

use hexapod_nn::mlp::Mlp;
use hexapod_nn::Activation;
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
    /// `ints` attribute (a list, e.g. `Conv`'s `strides`, `Transpose`'s `perm`).
    Ints(Vec<i64>),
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
    /// Adds a constant; returns its name.
    pub(crate) fn constant(&mut self, name: String, dims: Vec<i64>, data: TensorData) -> String {
        self.initializers.push(Initializer { name: name.clone(), dims, data });
        name
    }

    /// An `int64` index vector constant.
    pub(crate) fn indices(&mut self, name: String, idx: Vec<i64>) -> String {
        self.constant(name, vec![idx.len() as i64], TensorData::I64(idx))
    }

    /// Appends an operator with one fresh output value; returns the value's name.
    pub(crate) fn node(
        &mut self,
        op: &'static str,
        inputs: Vec<String>,
        attrs: Vec<(&'static str, Attr)>,
    ) -> String {
        let out = format!("v{}", self.nodes.len());
        self.nodes.push(Node { op, inputs, outputs: vec![out.clone()], attrs });
        out
    }

    /// `Gather(axis 1)` of the columns `idx` of `x`.
    pub(crate) fn gather_cols(&mut self, x: String, idx: Vec<i64>, name: String) -> String {
        let idx = self.indices(name, idx);
        self.node("Gather", vec![x, idx], vec![("axis", Attr::Int(1))])
    }

    /// Appends `Identity` from `x` to the graph output `name`.
    pub(crate) fn output(&mut self, x: String, name: &str) {
        self.nodes.push(Node { op: "Identity", inputs: vec![x], outputs: vec![name.into()], attrs: vec![] });
    }

    /// `Clip` of `x` to `[lo, hi]` (constants named after `tag`).
    pub(crate) fn clip(&mut self, x: String, lo: f32, hi: f32, tag: &str) -> String {
        let lo = self.constant(format!("{tag}.lo"), vec![], TensorData::F32(vec![lo]));
        let hi = self.constant(format!("{tag}.hi"), vec![], TensorData::F32(vec![hi]));
        self.node("Clip", vec![x, lo, hi], vec![])
    }

    /// `Gemm` + activation per layer; `rows` keeps only the first rows of the last layer.
    pub(crate) fn mlp(
        &mut self,
        mut x: String,
        mlp: &Mlp,
        params: &[f32],
        tag: &str,
        rows: Option<usize>,
    ) -> String {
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
            x = self.activation(x, layer.act);
        }
        x
    }

    /// The operator of `act` on `x` (none for the identity).
    pub(crate) fn activation(&mut self, x: String, act: Activation) -> String {
        match act {
            Activation::Identity => x,
            Activation::Relu => self.node("Relu", vec![x], vec![]),
            Activation::Tanh => self.node("Tanh", vec![x], vec![]),
        }
    }
}
