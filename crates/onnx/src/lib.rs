//! `hexapod-onnx`: an exported policy's actor as an ONNX graph, for inference on the robot with
//! any ONNX runtime.
//!
//! The graph has one input `obs` `[batch, obs_dim]` (float) and one output `action`
//! `[batch, act_dim]` (float): the deterministic action in `[-1, 1]` exactly as `hexapod eval`
//! hands it to the environment (SAC: `tanh μ`; TD3: the tanh output; PPO: `clip(μ, −1, 1)`),
//! observation normalisation included. A branched actor (paper Fig. 7) gathers its columns
//! with `Gather`, runs each branch as `Gemm`/`Relu`, and joins them with `Concat`; a branch's
//! temporal convolution is a `Conv` ([`conv`]).
//!
//! A history policy (`PolicyMeta::history`) takes one frame per step as `obs`
//! `[batch, frame_dim]` and carries its window of past frames as state: input `history`,
//! output `history_out`, both `[batch, memory_width]`, zeros at episode start ([`memory`]).
//!
//! The encoder ([`proto`]) writes the few protobuf messages of `onnx.proto` that the graph
//! needs; no Python or code generator is involved in an export.

pub mod actor;
mod conv;
pub mod graph;
pub mod memory;
pub mod model;
pub mod proto;

pub use actor::policy_graph;
pub use graph::ExportError;
pub use model::{export_onnx, INPUT_NAME, MEMORY_IN_NAME, MEMORY_OUT_NAME, OPSET, OUTPUT_NAME};
