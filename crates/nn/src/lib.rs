//! `hexapod-nn`: an allocation-free engine for small dense networks on the CPU.
//!
//! * [`gemm`]: row-major SGEMM over `matrixmultiply`, optionally split across a rayon pool
//!   ([`Threads`]).
//! * [`activation`]: fused bias + activation and its derivative.
//! * [`mlp`]: an MLP as a layout over a flat parameter slice; forward and explicit backward.
//! * [`network`]: a network owning its parameters, plain or branched (the paper's Fig. 7 actor).
//! * [`optim`]: fused Adam, Polyak averaging, gradient-norm clipping.
//! * [`fastmath`]: vectorisable `exp`, `tanh`, `ln(1 + x)` for the policy head.
//! * [`simd`]: the element-wise loops built for the baseline and for AVX2, chosen at run time.
//! * [`tanh_gaussian`]: the reparameterised tanh-squashed Gaussian with its log-prob.
//!
//! All buffers are allocated once per maximum batch size ([`Network::cache`]); forward and
//! backward passes do not allocate.

// Index loops over several parallel row-major buffers read clearer than zipped iterators.
#![allow(clippy::needless_range_loop)]

pub mod activation;
mod columns;
pub mod conv;
mod error;
pub mod fastmath;
pub mod gemm;
pub mod mlp;
pub mod network;
pub mod optim;
pub mod simd;
pub mod tanh_gaussian;

pub use activation::Activation;
pub use conv::{Conv, ConvSpec};
pub use gemm::Threads;
pub use mlp::{Layer, Mlp, MlpCache};
pub use network::{Arch, Branch, NetCache, NetError, NetSpec, Network};
pub use optim::{clip_grad_norm, polyak, Adam, AdamConfig};
