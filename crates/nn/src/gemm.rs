//! SGEMM front end over `matrixmultiply`, with an optional split across the threads of the
//! current rayon pool.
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
//! C, one per thread, each computed by a single-threaded `matrixmultiply` call. Outside a pool
//! every product runs on the calling thread. `matrixmultiply`'s own threading is switched off by
//! [`Threads::new`] (it reads `MATMUL_NUM_THREADS` once) so that the two never stack.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, Once};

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

fn record(kind: GemmKind, m: usize, n: usize, k: usize) {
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

/// Products below this many floating point operations (2·m·n·k) are never split.
pub const SPLIT_MIN_FLOP: usize = 1 << 20;

/// A raw pointer that may cross to another rayon worker; each worker writes a disjoint block.
#[derive(Clone, Copy)]
struct SendPtr(*mut f32);
// SAFETY: the blocks written through copies of one SendPtr never overlap (see `split_run`).
unsafe impl Send for SendPtr {}
unsafe impl Sync for SendPtr {}

impl SendPtr {
    /// The pointer (a method call makes closures capture the whole `Send` wrapper).
    fn get(self) -> *mut f32 {
        self.0
    }
}

/// One strided operand description.
#[derive(Clone, Copy)]
struct Strides {
    rs: isize,
    cs: isize,
}

static SINGLE_THREADED_MM: Once = Once::new();

/// Forces `matrixmultiply` to use a single thread (its own pool would compete with ours).
pub fn disable_matrixmultiply_threading() {
    SINGLE_THREADED_MM.call_once(|| {
        if std::env::var_os("MATMUL_NUM_THREADS").is_none() {
            // SAFETY-free in edition 2021; called once, before the first product.
            std::env::set_var("MATMUL_NUM_THREADS", "1");
        }
    });
}

/// A thread budget for the learner: `1` runs everything on the caller, `n > 1` owns a rayon
/// pool of `n` workers in which [`Threads::install`] runs a closure.
pub struct Threads {
    pool: Option<rayon::ThreadPool>,
    n: usize,
}

impl std::fmt::Debug for Threads {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Threads({})", self.n)
    }
}

impl Threads {
    /// A budget of `n` threads (`0` is treated as `1`). Returns an error if the pool cannot start.
    pub fn new(n: usize) -> Result<Self, rayon::ThreadPoolBuildError> {
        disable_matrixmultiply_threading();
        let n = n.max(1);
        let pool = if n > 1 { Some(rayon::ThreadPoolBuilder::new().num_threads(n).build()?) } else { None };
        Ok(Self { pool, n })
    }

    /// The one-thread budget (no pool).
    pub fn single() -> Self {
        Self { pool: None, n: 1 }
    }

    /// Number of threads.
    pub fn count(&self) -> usize {
        self.n
    }

    /// Runs `f` with this budget: products inside it are split across the pool.
    pub fn install<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        match &self.pool {
            Some(pool) => pool.install(f),
            None => f(),
        }
    }
}

thread_local! {
    static SERIAL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` with product splitting switched off on the calling thread (for callers that
/// already run independent work on every thread, e.g. the two critics side by side).
pub fn serial<R>(f: impl FnOnce() -> R) -> R {
    let old = SERIAL.with(|s| s.replace(true));
    let r = f();
    SERIAL.with(|s| s.set(old));
    r
}

/// Number of blocks to cut a product of `flop` operations into.
fn split_count(flop: usize) -> usize {
    if flop < SPLIT_MIN_FLOP || rayon::current_thread_index().is_none() || SERIAL.with(|s| s.get()) {
        1
    } else {
        rayon::current_num_threads()
    }
}

/// A fused element-wise pass over finished rows of C: `epi(first_row, rows)`, where `rows`
/// holds whole rows (`[r, n]`) starting at row `first_row`. It runs on the thread that
/// computed those rows, while they are still in its cache.
pub type Epilogue<'a> = dyn Fn(usize, &mut [f32]) + Sync + 'a;

/// `C[m,n] = A[m,k]·B[k,n] + beta·C` for arbitrary strides, split by blocks of C, then the
/// epilogue (C must then be contiguous row-major, `sc = (n, 1)`).
#[allow(clippy::too_many_arguments)]
fn sgemm(
    (m, k, n): (usize, usize, usize),
    a: &[f32],
    sa: Strides,
    b: &[f32],
    sb: Strides,
    beta: f32,
    c: &mut [f32],
    sc: Strides,
    epi: Option<&Epilogue<'_>>,
) {
    if m == 0 || n == 0 {
        return;
    }
    assert!(epi.is_none() || (sc.rs == n as isize && sc.cs == 1), "epilogue needs row-major C");
    let parts = split_count(2 * m * n * k).min(m.max(n));
    let cp = SendPtr(c.as_mut_ptr());
    let (ap, bp) = (a.as_ptr() as usize, b.as_ptr() as usize);
    let run = |i0: usize, i1: usize, j0: usize, j1: usize| {
        // SAFETY: bounds were asserted by the public callers (slice lengths cover m,k,n with
        // the given strides); blocks [i0,i1)x[j0,j1) of C are disjoint between calls.
        unsafe {
            matrixmultiply::sgemm(
                i1 - i0,
                k,
                j1 - j0,
                1.0,
                (ap as *const f32).offset(i0 as isize * sa.rs),
                sa.rs,
                sa.cs,
                (bp as *const f32).offset(j0 as isize * sb.cs),
                sb.rs,
                sb.cs,
                beta,
                cp.get().offset(i0 as isize * sc.rs + j0 as isize * sc.cs),
                sc.rs,
                sc.cs,
            )
        }
    };
    let by_rows = m >= n;
    if parts <= 1 || !by_rows {
        if parts <= 1 {
            run(0, m, 0, n);
        } else {
            split_run(0, n, parts, &|lo, hi| run(0, m, lo, hi));
        }
        if let Some(epi) = epi {
            epi(0, &mut c[..m * n]);
        }
        return;
    }
    split_run(0, m, parts, &|lo, hi| {
        run(lo, hi, 0, n);
        if let Some(epi) = epi {
            // SAFETY: rows [lo, hi) of the contiguous C were written by this block only and
            // no other block touches them.
            let rows = unsafe { std::slice::from_raw_parts_mut(cp.get().add(lo * n), (hi - lo) * n) };
            epi(lo, rows);
        }
    });
}

/// Calls `f(lo, hi)` on `parts` near-equal sub-ranges of `[lo, hi)` in parallel (rayon::join).
fn split_run(lo: usize, hi: usize, parts: usize, f: &(dyn Fn(usize, usize) + Sync)) {
    if parts <= 1 || hi - lo < 2 {
        f(lo, hi);
        return;
    }
    let left = parts / 2;
    // Keep block edges on multiples of 8 rows where possible (kernel tile height).
    let mut mid = lo + (hi - lo) * left / parts;
    if mid - lo > 8 {
        mid -= (mid - lo) % 8;
    }
    rayon::join(|| split_run(lo, mid, left, f), || split_run(mid, hi, parts - left, f));
}

/// Dot product with 16 independent accumulators (vectorises).
fn dot(x: &[f32], y: &[f32]) -> f32 {
    let mut acc = [0.0f32; 16];
    let (xc, yc) = (x.chunks_exact(16), y.chunks_exact(16));
    let tail: f32 = xc.remainder().iter().zip(yc.remainder()).map(|(a, b)| a * b).sum();
    for (xs, ys) in xc.zip(yc) {
        for j in 0..16 {
            acc[j] += xs[j] * ys[j];
        }
    }
    acc.iter().sum::<f32>() + tail
}

/// `C[m,n] = A[m,k]·B[n,k]ᵀ + beta·C` (forward of a dense layer with `W` stored `[out,in]`).
pub fn gemm_nt(m: usize, n: usize, k: usize, a: &[f32], b: &[f32], beta: f32, c: &mut [f32]) {
    gemm_nt_epi(m, n, k, a, b, beta, c, None);
}

/// [`gemm_nt`] followed by a fused [`Epilogue`] on the rows of C.
#[allow(clippy::too_many_arguments)]
pub fn gemm_nt_epi(
    m: usize,
    n: usize,
    k: usize,
    a: &[f32],
    b: &[f32],
    beta: f32,
    c: &mut [f32],
    epi: Option<&Epilogue<'_>>,
) {
    assert!(a.len() >= m * k && b.len() >= n * k && c.len() >= m * n, "gemm_nt shape");
    record(GemmKind::Nt, m, n, k);
    if n == 1 {
        // Matrix-vector (a layer with one output): c[i] = β·c[i] + a[i,:]·b.
        for (i, ci) in c[..m].iter_mut().enumerate() {
            *ci = dot(&a[i * k..(i + 1) * k], &b[..k]) + if beta == 0.0 { 0.0 } else { beta * *ci };
        }
        if let Some(epi) = epi {
            epi(0, &mut c[..m]);
        }
        return;
    }
    let sa = Strides { rs: k as isize, cs: 1 };
    let sb = Strides { rs: 1, cs: k as isize };
    let sc = Strides { rs: n as isize, cs: 1 };
    sgemm((m, k, n), a, sa, b, sb, beta, c, sc, epi);
}

/// `C[m,n] = A[m,k]·B[k,n] + beta·C`.
pub fn gemm_nn(m: usize, n: usize, k: usize, a: &[f32], b: &[f32], beta: f32, c: &mut [f32]) {
    gemm_nn_epi(m, n, k, a, b, beta, c, None);
}

/// [`gemm_nn`] followed by a fused [`Epilogue`] on the rows of C.
#[allow(clippy::too_many_arguments)]
pub fn gemm_nn_epi(
    m: usize,
    n: usize,
    k: usize,
    a: &[f32],
    b: &[f32],
    beta: f32,
    c: &mut [f32],
    epi: Option<&Epilogue<'_>>,
) {
    assert!(a.len() >= m * k && b.len() >= k * n && c.len() >= m * n, "gemm_nn shape");
    record(GemmKind::Nn, m, n, k);
    if k == 1 {
        // Outer product (backward through a one-output layer): c[i,j] = β·c[i,j] + a[i]·b[j].
        for (i, row) in c[..m * n].chunks_exact_mut(n).enumerate() {
            let ai = a[i];
            if beta == 0.0 {
                row.iter_mut().zip(&b[..n]).for_each(|(c, &bj)| *c = ai * bj);
            } else {
                row.iter_mut().zip(&b[..n]).for_each(|(c, &bj)| *c = beta * *c + ai * bj);
            }
        }
        if let Some(epi) = epi {
            epi(0, &mut c[..m * n]);
        }
        return;
    }
    let sa = Strides { rs: k as isize, cs: 1 };
    let sb = Strides { rs: n as isize, cs: 1 };
    let sc = Strides { rs: n as isize, cs: 1 };
    sgemm((m, k, n), a, sa, b, sb, beta, c, sc, epi);
}

/// `C[m,n] = A[k,m]ᵀ·B[k,n] + beta·C` (weight gradient `dW = dZᵀ·X`).
pub fn gemm_tn(m: usize, n: usize, k: usize, a: &[f32], b: &[f32], beta: f32, c: &mut [f32]) {
    assert!(a.len() >= k * m && b.len() >= k * n && c.len() >= m * n, "gemm_tn shape");
    record(GemmKind::Tn, m, n, k);
    if m == 1 {
        // Vector-matrix (weight gradient of a one-output layer): c = β·c + Σ_p a[p]·b[p,:].
        let c = &mut c[..n];
        if beta == 0.0 {
            c.iter_mut().for_each(|v| *v = 0.0);
        } else {
            c.iter_mut().for_each(|v| *v *= beta);
        }
        for (p, row) in b[..k * n].chunks_exact(n).enumerate() {
            let ap = a[p];
            c.iter_mut().zip(row).for_each(|(c, &r)| *c += ap * r);
        }
        return;
    }
    let sa = Strides { rs: 1, cs: m as isize };
    let sb = Strides { rs: n as isize, cs: 1 };
    let sc = Strides { rs: n as isize, cs: 1 };
    sgemm((m, k, n), a, sa, b, sb, beta, c, sc, None);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn naive(
        m: usize,
        n: usize,
        k: usize,
        a: impl Fn(usize, usize) -> f32,
        b: impl Fn(usize, usize) -> f32,
    ) -> Vec<f32> {
        let mut c = vec![0.0; m * n];
        for i in 0..m {
            for j in 0..n {
                c[i * n + j] = (0..k).map(|p| a(i, p) * b(p, j)).sum();
            }
        }
        c
    }

    fn close(x: &[f32], y: &[f32]) {
        for (a, b) in x.iter().zip(y) {
            assert!((a - b).abs() < 1e-3 * (1.0 + b.abs()), "{a} vs {b}");
        }
    }

    #[test]
    fn one_wide_fast_paths_match_naive() {
        for (m, n, k) in [(37, 1, 45), (1, 29, 33), (31, 17, 1)] {
            check_all(m, n, k);
        }
    }

    #[test]
    fn three_products_match_naive_serial_and_split() {
        check_all(130, 67, 129);
    }

    fn check_all(m: usize, n: usize, k: usize) {
        let a: Vec<f32> = (0..m * k).map(|i| ((i * 7) % 13) as f32 / 13.0 - 0.5).collect();
        let bt: Vec<f32> = (0..n * k).map(|i| ((i * 5) % 11) as f32 / 11.0 - 0.5).collect();
        let want = naive(m, n, k, |i, p| a[i * k + p], |p, j| bt[j * k + p]);
        let threads = Threads::new(2).expect("pool");
        for split in [false, true] {
            let mut c = vec![0.0; m * n];
            if split {
                threads.install(|| gemm_nt(m, n, k, &a, &bt, 0.0, &mut c))
            } else {
                gemm_nt(m, n, k, &a, &bt, 0.0, &mut c)
            }
            close(&c, &want);
        }
        // nn: B = bt transposed explicitly
        let mut b = vec![0.0; k * n];
        for p in 0..k {
            for j in 0..n {
                b[p * n + j] = bt[j * k + p];
            }
        }
        let mut c = vec![0.0; m * n];
        threads.install(|| gemm_nn(m, n, k, &a, &b, 0.0, &mut c));
        close(&c, &want);
        // tn: A given as [k,m]
        let mut at = vec![0.0; k * m];
        for i in 0..m {
            for p in 0..k {
                at[p * m + i] = a[i * k + p];
            }
        }
        let mut c = vec![1.0; m * n];
        threads.install(|| gemm_tn(m, n, k, &at, &b, 1.0, &mut c));
        let want1: Vec<f32> = want.iter().map(|x| x + 1.0).collect();
        close(&c, &want1);
    }
}
