//! SGEMM with micro-kernels chosen at run time (AVX-512, AVX2/FMA, aarch64 SIMD, portable;
//! `matrixmultiply` on request), with an optional split across the threads of the current
//! rayon pool. [`active_kernel`] names the kernel in use.
//!
//! All matrices are row-major `f32`. The three products a dense layer needs:
//!
//! | function  | product            | shapes                          | used for            |
//! |-----------|--------------------|---------------------------------|---------------------|
//! | [`gemm_nt`] | `C = A·Bᵀ + βC`  | A `[m,k]`, B `[n,k]`, C `[m,n]` | forward `Y = X·Wᵀ`  |
//! | [`gemm_nn`] | `C = A·B + βC`   | A `[m,k]`, B `[k,n]`, C `[m,n]` | `dX = dZ·W`         |
//! | [`gemm_tn`] | `C = Aᵀ·B + βC`  | A `[k,m]`, B `[k,n]`, C `[m,n]` | `dW = dZᵀ·X`        |
//!
//! Threading: when called from inside a rayon pool (see [`Threads::install`]) with more than one
//! thread, a product larger than [`SPLIT_MIN_FLOP`] is cut into equal row (or column) blocks of
//! C, one per thread, each computed by a single-threaded packed product. Outside a pool
//! every product runs on the calling thread. `matrixmultiply`'s own threading is switched off by
//! [`Threads::new`] (it reads `MATMUL_NUM_THREADS` once) so that the two never stack.

mod dispatch;
mod kernels;
mod packed;
mod products;
mod record;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_kernels;
mod threads;
#[cfg(target_arch = "x86_64")]
mod x86;

pub use dispatch::{active_kernel, set_kernel, Kernel, KernelError};
pub use products::{
    gemm_nn, gemm_nn_epi, gemm_nt, gemm_nt_epi, gemm_tn, product_with, Epilogue, SPLIT_MIN_FLOP,
};
pub use record::{record_shapes, GemmKind, GemmShape};
pub use threads::{disable_matrixmultiply_threading, serial, Threads};
