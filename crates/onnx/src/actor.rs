//! The actor of an [`ExportedPolicy`] as a graph of ONNX operators.
//!
//! `obs` (a history policy: `[obs ‖ window]`, see [`crate::memory`]) → [normalise: Cast f64,
//! Sub mean, Div √(var + 1e-8), Cast f32, Clip ±clip — the same f64 arithmetic as
//! `RunningNorm::apply`] → per branch `Gather(axis 1)` of its columns (a temporal convolution
//! first where the branch has one, [`crate::conv`]) → `Gemm(transB = 1)` + `Relu` per hidden
//! layer → `Concat(axis 1)` → trunk → head → `action`. The SAC head keeps only the μ rows of the
//! last layer (the action is `tanh μ`; the log-std rows do not reach it).

use crate::graph::{Attr, ExportError, Graph, TensorData};
use crate::model::{DOUBLE, FLOAT, INPUT_NAME, MEMORY_OUT_NAME, OUTPUT_NAME};
use hexapod_nn::network::Arch;
use hexapod_rl::export::PolicyHead;
use hexapod_rl::ExportedPolicy;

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

/// The actor's output `[batch, out]` (SAC: μ only) for the full actor rows `x`.
fn network(g: &mut Graph, x: String, p: &ExportedPolicy) -> String {
    let rows = (p.meta.head == PolicyHead::TanhGaussian).then_some(p.meta.act_dim);
    let params = &p.actor.params;
    match p.actor.arch() {
        Arch::Plain(mlp) => g.mlp(x, mlp, params, "actor", rows),
        Arch::Branched { branches, trunk } => {
            let mut outs = Vec::new();
            for (k, br) in branches.iter().enumerate() {
                let tag = format!("actor.b{k}");
                let xk = match &br.conv {
                    Some(c) => crate::conv::temporal_conv(g, x.clone(), &br.cols, c, params, &tag),
                    None => {
                        let idx = br.cols.iter().flat_map(|r| r.clone()).map(|c| c as i64).collect();
                        g.gather_cols(x.clone(), idx, format!("{tag}.cols"))
                    }
                };
                outs.push(g.mlp(xk, &br.mlp, params, &tag, None));
            }
            let h = g.node("Concat", outs, vec![("axis", Attr::Int(1))]);
            g.mlp(h, trunk, params, "actor.trunk", rows)
        }
    }
}

/// The actor of `p` as a graph: input [`INPUT_NAME`] and output [`OUTPUT_NAME`], and for a
/// history policy the window's memory as one more input/output pair ([`crate::memory`]).
pub fn policy_graph(p: &ExportedPolicy) -> Result<Graph, ExportError> {
    let mut g = Graph::default();
    let (row, memory) = match &p.meta.history {
        Some(h) => crate::memory::window_row(&mut g, h, p.frame_dim()),
        None => {
            g.inputs.push((INPUT_NAME.into(), p.meta.obs_dim));
            (INPUT_NAME.to_string(), None)
        }
    };
    let x = normalise(&mut g, row, p);
    let y = network(&mut g, x, p);
    let y = match p.meta.head {
        PolicyHead::TanhGaussian => g.node("Tanh", vec![y], vec![]),
        PolicyHead::Tanh => y,
        PolicyHead::Gaussian => g.clip(y, -1.0, 1.0, "head"),
    };
    g.output(y, OUTPUT_NAME);
    g.outputs.push((OUTPUT_NAME.into(), p.meta.act_dim));
    if let Some((next, width)) = memory {
        g.output(next, MEMORY_OUT_NAME);
        g.outputs.push((MEMORY_OUT_NAME.into(), width));
    }
    Ok(g)
}
