//! The ONNX messages (`onnx.proto`, IR version 8, default opset [`OPSET`]) and their encoding.
//!
//! Field numbers, from `onnx.proto`: ModelProto {ir_version 1, producer_name 2, graph 7,
//! opset_import 8, metadata_props 14}; OperatorSetIdProto {domain 1, version 2}; GraphProto
//! {node 1, name 2, initializer 5, input 11, output 12}; NodeProto {input 1, output 2, name 3,
//! op_type 4, attribute 5}; AttributeProto {name 1, f 2, i 3, ints 8, type 20 (FLOAT 1, INT 2,
//! INTS 7)};
//! TensorProto {dims 1, data_type 2 (FLOAT 1, INT64 7, DOUBLE 11), name 8, raw_data 9};
//! ValueInfoProto {name 1, type 2}; TypeProto {tensor_type 1}; TypeProto.Tensor {elem_type 1,
//! shape 2}; TensorShapeProto {dim 1}; Dimension {dim_value 1, dim_param 2};
//! StringStringEntryProto {key 1, value 2}.

use crate::graph::{Attr, Graph, TensorData};
use crate::proto::{put_bytes, put_int, put_packed_ints, put_str};
use std::io::Write;
use std::path::Path;

/// Operator set the graph is written against.
pub const OPSET: i64 = 17;
/// ONNX IR version (8: ONNX 1.13 and later).
const IR_VERSION: i64 = 8;
/// Name of the observation input.
pub const INPUT_NAME: &str = "obs";
/// Name of the action output.
pub const OUTPUT_NAME: &str = "action";
/// Name of a history policy's memory input ([`crate::memory`]).
pub const MEMORY_IN_NAME: &str = "history";
/// Name of a history policy's updated memory output.
pub const MEMORY_OUT_NAME: &str = "history_out";

/// `TensorProto.DataType` codes.
pub(crate) const FLOAT: i64 = 1;
pub(crate) const INT64: i64 = 7;
pub(crate) const DOUBLE: i64 = 11;

fn tensor(name: &str, dims: &[i64], data: &TensorData) -> Vec<u8> {
    let mut b = Vec::new();
    put_packed_ints(&mut b, 1, dims);
    let (ty, raw): (i64, Vec<u8>) = match data {
        TensorData::F32(v) => (FLOAT, v.iter().flat_map(|x| x.to_le_bytes()).collect()),
        TensorData::F64(v) => (DOUBLE, v.iter().flat_map(|x| x.to_le_bytes()).collect()),
        TensorData::I64(v) => (INT64, v.iter().flat_map(|x| x.to_le_bytes()).collect()),
    };
    put_int(&mut b, 2, ty);
    put_str(&mut b, 8, name);
    put_bytes(&mut b, 9, &raw);
    b
}

fn value_info(name: &str, width: usize) -> Vec<u8> {
    let mut batch = Vec::new();
    put_str(&mut batch, 2, "batch");
    let mut cols = Vec::new();
    put_int(&mut cols, 1, width as i64);
    let mut shape = Vec::new();
    put_bytes(&mut shape, 1, &batch);
    put_bytes(&mut shape, 1, &cols);
    let mut tt = Vec::new();
    put_int(&mut tt, 1, FLOAT);
    put_bytes(&mut tt, 2, &shape);
    let mut ty = Vec::new();
    put_bytes(&mut ty, 1, &tt);
    let mut b = Vec::new();
    put_str(&mut b, 1, name);
    put_bytes(&mut b, 2, &ty);
    b
}

fn attribute(name: &str, a: &Attr) -> Vec<u8> {
    let mut b = Vec::new();
    put_str(&mut b, 1, name);
    match a {
        Attr::Int(i) => {
            put_int(&mut b, 3, *i);
            put_int(&mut b, 20, 2);
        }
        Attr::Ints(v) => {
            put_packed_ints(&mut b, 8, v);
            put_int(&mut b, 20, 7);
        }
    }
    b
}

fn graph(g: &Graph) -> Vec<u8> {
    let mut b = Vec::new();
    for (i, n) in g.nodes.iter().enumerate() {
        let mut nb = Vec::new();
        n.inputs.iter().for_each(|s| put_str(&mut nb, 1, s));
        n.outputs.iter().for_each(|s| put_str(&mut nb, 2, s));
        put_str(&mut nb, 3, &format!("{}_{i}", n.op));
        put_str(&mut nb, 4, n.op);
        n.attrs.iter().for_each(|(k, a)| put_bytes(&mut nb, 5, &attribute(k, a)));
        put_bytes(&mut b, 1, &nb);
    }
    put_str(&mut b, 2, "hexapod_actor");
    for t in &g.initializers {
        put_bytes(&mut b, 5, &tensor(&t.name, &t.dims, &t.data));
    }
    g.inputs.iter().for_each(|(n, w)| put_bytes(&mut b, 11, &value_info(n, *w)));
    g.outputs.iter().for_each(|(n, w)| put_bytes(&mut b, 12, &value_info(n, *w)));
    b
}

/// The serialised `ModelProto` of `g`, with `metadata` as `metadata_props`.
pub fn model_bytes(g: &Graph, metadata: &[(&str, String)]) -> Vec<u8> {
    let mut b = Vec::new();
    put_int(&mut b, 1, IR_VERSION);
    put_str(&mut b, 2, "hexapod");
    put_bytes(&mut b, 7, &graph(g));
    let mut opset = Vec::new();
    put_str(&mut opset, 1, "");
    put_int(&mut opset, 2, OPSET);
    put_bytes(&mut b, 8, &opset);
    for (k, v) in metadata {
        let mut e = Vec::new();
        put_str(&mut e, 1, k);
        put_str(&mut e, 2, v);
        put_bytes(&mut b, 14, &e);
    }
    b
}

/// Writes the policy file at `policy` as an ONNX model at `out` (via a temporary file, then a
/// rename). Returns the number of bytes written.
pub fn export_onnx(policy: &Path, out: &Path) -> Result<usize, crate::ExportError> {
    let p = hexapod_rl::ExportedPolicy::load(policy)?;
    let g = crate::policy_graph(&p)?;
    let meta = serde_json_meta(&p);
    let bytes = model_bytes(&g, &[("hexapod_policy", meta), ("source", policy.display().to_string())]);
    let io = |e: std::io::Error| crate::ExportError::Io { path: out.to_path_buf(), source: e };
    let mut tmp = out.as_os_str().to_owned();
    tmp.push(".tmp");
    let mut f = std::fs::File::create(&tmp).map_err(io)?;
    f.write_all(&bytes).and_then(|_| f.sync_all()).map_err(io)?;
    std::fs::rename(&tmp, out).map_err(io)?;
    Ok(bytes.len())
}

fn serde_json_meta(p: &hexapod_rl::ExportedPolicy) -> String {
    let history = match &p.meta.history {
        Some(h) => format!(
            "{{\"frames\":{},\"stride\":{},\"channels\":{},\"memory_width\":{}}}",
            h.frames,
            h.stride,
            h.channels(),
            crate::memory::memory_width(h)
        ),
        None => "null".into(),
    };
    format!(
        "{{\"algo\":\"{}\",\"obs_dim\":{},\"frame_dim\":{},\"act_dim\":{},\"head\":\"{:?}\",\"history\":{history}}}",
        p.meta.algo,
        p.meta.obs_dim,
        p.frame_dim(),
        p.meta.act_dim,
        p.meta.head
    )
}
