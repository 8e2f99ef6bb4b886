//! The three products, their one-wide fast paths and the block split.

use super::dispatch::{active_kernel, Kernel, KernelError};
use super::kernels::spec;
use super::packed::{self, Strides};
use super::record::{record, GemmKind};
use super::threads::split_count;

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
        let a = (ap as *const f32).wrapping_offset(i0 as isize * sa.rs);
        let b = (bp as *const f32).wrapping_offset(j0 as isize * sb.cs);
        let c = cp.get().wrapping_offset(i0 as isize * sc.rs + j0 as isize * sc.cs);
        // SAFETY: bounds were asserted by the public callers (slice lengths cover m,k,n with
        // the given strides); blocks [i0,i1)x[j0,j1) of C are disjoint between calls.
        unsafe { block((i1 - i0, k, j1 - j0), (a, sa), (b, sb), beta, (c, sc)) }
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

/// One single-threaded product on raw strided operands with the [`active_kernel`].
///
/// # Safety
/// The pointers with their strides must cover an `m×k`, `k×n` and `m×n` block, and no other
/// thread may write the C block meanwhile.
unsafe fn block(
    (m, k, n): (usize, usize, usize),
    (a, sa): (*const f32, Strides),
    (b, sb): (*const f32, Strides),
    beta: f32,
    (c, sc): (*mut f32, Strides),
) {
    // SAFETY: forwarded from the caller's contract.
    unsafe { block_with(active_kernel(), (m, k, n), (a, sa), (b, sb), beta, (c, sc)) }
}

/// [`block`] with a given kernel.
///
/// # Safety
/// As [`block`]; the CPU must run `kernel` ([`Kernel::runs_here`]).
pub(super) unsafe fn block_with(
    kernel: Kernel,
    (m, k, n): (usize, usize, usize),
    (a, sa): (*const f32, Strides),
    (b, sb): (*const f32, Strides),
    beta: f32,
    (c, sc): (*mut f32, Strides),
) {
    match spec(kernel) {
        // SAFETY: forwarded; the packed kernels need unit column stride in C.
        Some(s) if sc.cs == 1 => unsafe { packed::gemm(s, (m, k, n), a, sa, b, sb, beta, c, sc.rs as usize) },
        // SAFETY: forwarded from the caller's contract.
        _ => unsafe {
            matrixmultiply::sgemm(m, k, n, 1.0, a, sa.rs, sa.cs, b, sb.rs, sb.cs, beta, c, sc.rs, sc.cs)
        },
    }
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
    let (sa, sb, sc) = strides(GemmKind::Nt, m, n, k);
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
    let (sa, sb, sc) = strides(GemmKind::Nn, m, n, k);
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
    let (sa, sb, sc) = strides(GemmKind::Tn, m, n, k);
    sgemm((m, k, n), a, sa, b, sb, beta, c, sc, None);
}

/// Operand strides of a product of `kind` on contiguous row-major buffers.
fn strides(kind: GemmKind, m: usize, n: usize, k: usize) -> (Strides, Strides, Strides) {
    let row_major = |cols: usize| Strides { rs: cols as isize, cs: 1 };
    let sc = row_major(n);
    match kind {
        GemmKind::Nt => (row_major(k), Strides { rs: 1, cs: k as isize }, sc),
        GemmKind::Nn => (row_major(k), row_major(n), sc),
        GemmKind::Tn => (Strides { rs: 1, cs: m as isize }, row_major(n), sc),
    }
}

/// One product of `kind` (shapes as in [`gemm_nt`], [`gemm_nn`], [`gemm_tn`]) on the calling
/// thread with a given kernel, bypassing the one-wide fast paths: for comparing kernels.
#[allow(clippy::too_many_arguments)]
pub fn product_with(
    kernel: Kernel,
    kind: GemmKind,
    (m, n, k): (usize, usize, usize),
    a: &[f32],
    b: &[f32],
    beta: f32,
    c: &mut [f32],
) -> Result<(), KernelError> {
    if !kernel.runs_here() {
        return Kernel::from_name(kernel.name()).map(|_| ());
    }
    assert!(a.len() >= m * k && b.len() >= k * n && c.len() >= m * n, "product_with shape");
    let (sa, sb, sc) = strides(kind, m, n, k);
    // SAFETY: the slices cover the operands (asserted); the CPU runs the kernel (checked).
    unsafe { block_with(kernel, (m, k, n), (a.as_ptr(), sa), (b.as_ptr(), sb), beta, (c.as_mut_ptr(), sc)) };
    Ok(())
}
