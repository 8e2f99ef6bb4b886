//! Recording of the products a piece of code executes (for the learner benchmark's floor).

use super::products::{gemm_nn, gemm_nt, gemm_tn};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

/// Which product a recorded call was.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GemmKind {
    /// [`gemm_nt`].
    Nt,
    /// [`gemm_nn`].
    Nn,
    /// [`gemm_tn`].
    Tn,
}

/// One recorded product `C[m,n] (+)= op(A)·op(B)` with inner dimension `k`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GemmShape {
    /// Product kind.
    pub kind: GemmKind,
    /// Rows of C.
    pub m: usize,
    /// Columns of C.
    pub n: usize,
    /// Inner dimension.
    pub k: usize,
}

impl GemmShape {
    /// Floating point operations `2mnk`.
    pub fn flop(&self) -> f64 {
        2.0 * (self.m * self.n * self.k) as f64
    }

    /// Runs this product on the given buffers (sized by the caller).
    pub fn run(&self, a: &[f32], b: &[f32], c: &mut [f32]) {
        match self.kind {
            GemmKind::Nt => gemm_nt(self.m, self.n, self.k, a, b, 0.0, c),
            GemmKind::Nn => gemm_nn(self.m, self.n, self.k, a, b, 0.0, c),
            GemmKind::Tn => gemm_tn(self.m, self.n, self.k, a, b, 0.0, c),
        }
    }
}

static RECORDING: AtomicBool = AtomicBool::new(false);
static RECORDED: Mutex<Vec<GemmShape>> = Mutex::new(Vec::new());

pub(super) fn record(kind: GemmKind, m: usize, n: usize, k: usize) {
    if RECORDING.load(Ordering::Relaxed) {
        if let Ok(mut v) = RECORDED.lock() {
            v.push(GemmShape { kind, m, n, k });
        }
    }
}

/// Runs `f` and returns the products it executed (all threads; for benchmarks, not reentrant).
pub fn record_shapes<R>(f: impl FnOnce() -> R) -> (R, Vec<GemmShape>) {
    if let Ok(mut v) = RECORDED.lock() {
        v.clear();
    }
    RECORDING.store(true, Ordering::SeqCst);
    let r = f();
    RECORDING.store(false, Ordering::SeqCst);
    let shapes = RECORDED.lock().map(|mut v| std::mem::take(&mut *v)).unwrap_or_default();
    (r, shapes)
}
