//! The blocked single-threaded product `C = op(A)·op(B) + βC` around a register-tile
//! micro-kernel.
//!
//! Loops, outer to inner: columns of C in blocks of [`NC`], the inner dimension in blocks of
//! [`KC`] (B's block packed into `NR`-wide panels, zero-padded), rows in blocks of [`MC`], then
//! one `MR×NR` tile per (A rows, B panel). Row-major A (forward `X·Wᵀ`, `dX = dZ·W`) is read
//! in place: a tile's `MR` rows stay in L1 while the B panels stream from L2. A stored
//! transposed (`dW = dZᵀ·X`) would touch `kc` cache lines per tile, so it is packed into
//! `MR`-row panels and the BLIS order is used (one B panel in L1, A panels from L2). Packing
//! every A was measured slower on the learner's update (`docs/speed-kernels.md`).
//!
//! Each element of C is summed over `k` by one accumulator in order `p = 0, 1, …`; the first
//! `KC` block applies β, later blocks add to C.

use super::kernels::{Tile, TileFn};
use std::cell::RefCell;

/// Inner-dimension block (floats of a packed panel row).
pub(crate) const KC: usize = 256;
/// Row block of A packed at a time (a multiple of every kernel's `MR`: 4, 6, 8, 12).
const MC: usize = 144;
/// Column block of B packed at a time (a multiple of every kernel's `NR`: 8, 16, 32).
const NC: usize = 512;

/// A micro-kernel with its register-tile shape.
#[derive(Clone, Copy)]
pub(super) struct Spec {
    /// Tile rows.
    pub mr: usize,
    /// Tile columns.
    pub nr: usize,
    /// The tile function.
    pub tile: TileFn,
}

/// Row stride and column stride of a strided operand, in elements.
#[derive(Clone, Copy)]
pub(super) struct Strides {
    pub rs: isize,
    pub cs: isize,
}

/// 64-byte aligned storage for packed panels (aligned vector loads).
#[derive(Clone, Copy)]
#[repr(C, align(64))]
struct Line([f32; 16]);

thread_local! {
    /// Packed A and B of the current product, grown once per thread and reused.
    static PACK: RefCell<(Vec<Line>, Vec<Line>)> = const { RefCell::new((Vec::new(), Vec::new())) };
}

fn lines(v: &mut Vec<Line>, floats: usize) -> *mut f32 {
    let need = floats.div_ceil(16);
    if v.len() < need {
        v.resize(need, Line([0.0; 16]));
    }
    v.as_mut_ptr().cast()
}

/// `C[m,n] = A[m,k]·B[k,n] + β·C`, C row-major with row stride `ldc`.
///
/// # Safety
/// `a` and `b` with their strides must cover `m×k` and `k×n` elements, `c` must cover rows
/// `0..m` of `n` elements at stride `ldc`, no other thread may write that block meanwhile, and
/// the CPU must support `spec.tile`'s instructions.
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn gemm(
    spec: Spec,
    (m, k, n): (usize, usize, usize),
    a: *const f32,
    sa: Strides,
    b: *const f32,
    sb: Strides,
    beta: f32,
    c: *mut f32,
    ldc: usize,
) {
    if k == 0 {
        for i in 0..m {
            // SAFETY: row i of C is inside the caller's block.
            let row = unsafe { std::slice::from_raw_parts_mut(c.add(i * ldc), n) };
            row.iter_mut().for_each(|v| *v = if beta == 0.0 { 0.0 } else { beta * *v });
        }
        return;
    }
    PACK.with(|bufs| {
        let (pa, pb) = &mut *bufs.borrow_mut();
        let pa = lines(pa, MC.div_ceil(spec.mr) * spec.mr * KC.min(k));
        let pb = lines(pb, NC.min(n).div_ceil(spec.nr) * spec.nr * KC.min(k));
        for jc in (0..n).step_by(NC) {
            let nc = NC.min(n - jc);
            for pc in (0..k).step_by(KC) {
                let kc = KC.min(k - pc);
                let beta = if pc == 0 { beta } else { 1.0 };
                let bsrc = b.wrapping_offset(pc as isize * sb.rs + jc as isize * sb.cs);
                // SAFETY: the block lies inside B; `pb` holds ⌈nc/nr⌉·nr·kc floats.
                unsafe { pack_b(kc, nc, bsrc, sb, spec.nr, pb) };
                for ic in (0..m).step_by(MC) {
                    let mc = MC.min(m - ic);
                    let asrc = a.wrapping_offset(ic as isize * sa.rs + pc as isize * sa.cs);
                    // Row-major A is read in place (MR sequential streams); A stored transposed
                    // (`dW = dZᵀ·X`) would touch kc cache lines per tile, so it is packed.
                    let pack_a_here = sa.rs == 1 && sa.cs != 1;
                    let (ablk, sab) = if pack_a_here {
                        // SAFETY: as for B.
                        unsafe { pack_a(mc, kc, asrc, sa, spec.mr, pa) };
                        (pa.cast_const(), Strides { rs: 1, cs: spec.mr as isize })
                    } else {
                        (asrc, sa)
                    };
                    let cblk = c.wrapping_add(ic * ldc + jc);
                    // SAFETY: the tiles cover rows ic..ic+mc, columns jc..jc+nc of C.
                    unsafe { tiles(spec, (mc, kc, nc), (ablk, sab, pack_a_here), pb, beta, cblk, ldc) };
                }
            }
        }
    });
}

/// Every tile of one packed (row block × column block).
///
/// # Safety
/// As [`gemm`], for the packed panels `pa`, `pb` and the C block.
unsafe fn tiles(
    spec: Spec,
    (mc, kc, nc): (usize, usize, usize),
    (a, sa, packed_a): (*const f32, Strides, bool),
    pb: *const f32,
    beta: f32,
    c: *mut f32,
    ldc: usize,
) {
    let tile = |ir: usize, jr: usize| {
        // A packed into panels: panel ir/mr starts at ir·kc; in place: at row ir.
        let ap = if packed_a { a.wrapping_add(ir * kc) } else { a.wrapping_offset(ir as isize * sa.rs) };
        let t = Tile {
            ars: sa.rs,
            acs: sa.cs,
            c: c.wrapping_add(ir * ldc + jr),
            ldc,
            beta,
            rows: spec.mr.min(mc - ir),
            cols: spec.nr.min(nc - jr),
        };
        // SAFETY: panels hold kc·mr and kc·nr floats; the tile's valid part lies in C.
        unsafe { (spec.tile)(kc, ap, pb.wrapping_add(jr * kc), &t) };
    };
    if packed_a {
        // One B panel stays in L1 while the packed A panels stream from L2 (BLIS order).
        for jr in (0..nc).step_by(spec.nr) {
            (0..mc).step_by(spec.mr).for_each(|ir| tile(ir, jr));
        }
    } else {
        // In-place A: its MR rows stay in L1 while the packed B panels stream from L2.
        for ir in (0..mc).step_by(spec.mr) {
            (0..nc).step_by(spec.nr).for_each(|jr| tile(ir, jr));
        }
    }
}

/// Packs the `mc×kc` block of A (stored with unit row stride, `A[i, p] = a[i + p·cs]`) into
/// `mr`-row panels: `out[q·mr·kc + p·mr + i] = A[q·mr + i, p]`, rows past `mc` zero.
///
/// # Safety
/// `a` with `s` covers the block; `out` holds ⌈mc/mr⌉·mr·kc floats; `s.rs == 1`.
unsafe fn pack_a(mc: usize, kc: usize, a: *const f32, s: Strides, mr: usize, out: *mut f32) {
    debug_assert_eq!(s.rs, 1);
    for q in 0..mc.div_ceil(mr) {
        let rows = mr.min(mc - q * mr);
        // SAFETY: panel q lies inside `out`; every read is inside the block.
        unsafe {
            let (dst, src) = (out.add(q * mr * kc), a.add(q * mr));
            match (rows == mr, mr) {
                (true, 6) => copy_columns::<6>(kc, src, s.cs, dst),
                (true, 12) => copy_columns::<12>(kc, src, s.cs, dst),
                (true, 8) => copy_columns::<8>(kc, src, s.cs, dst),
                (true, 4) => copy_columns::<4>(kc, src, s.cs, dst),
                _ => {
                    for p in 0..kc {
                        let col = src.offset(p as isize * s.cs);
                        std::ptr::copy_nonoverlapping(col, dst.add(p * mr), rows);
                        std::ptr::write_bytes(dst.add(p * mr + rows), 0, mr - rows);
                    }
                }
            }
        }
    }
}

/// `dst[p·MR .. p·MR + MR] = src[p·cs .. p·cs + MR]` for `p < kc` (one full panel of A or B).
///
/// # Safety
/// Both ranges are valid for every `p`.
#[inline(always)]
unsafe fn copy_columns<const MR: usize>(kc: usize, src: *const f32, cs: isize, dst: *mut f32) {
    for p in 0..kc {
        // SAFETY: forwarded from the caller.
        unsafe {
            let v = src.offset(p as isize * cs).cast::<[f32; MR]>().read_unaligned();
            dst.add(p * MR).cast::<[f32; MR]>().write_unaligned(v);
        }
    }
}

/// Packs the `kc×nc` block of B into `nr`-column panels: `out[q·nr·kc + p·nr + j] = B[p, q·nr + j]`,
/// columns past `nc` zero.
///
/// # Safety
/// `b` with `s` covers the block; `out` holds ⌈nc/nr⌉·nr·kc floats.
unsafe fn pack_b(kc: usize, nc: usize, b: *const f32, s: Strides, nr: usize, out: *mut f32) {
    for q in 0..nc.div_ceil(nr) {
        let cols = nr.min(nc - q * nr);
        // SAFETY: as in `pack_a`.
        unsafe {
            let dst = out.add(q * nr * kc);
            let src = b.offset((q * nr) as isize * s.cs);
            if s.cs == 1 {
                match (cols == nr, nr) {
                    (true, 16) => copy_columns::<16>(kc, src, s.rs, dst),
                    (true, 32) => copy_columns::<32>(kc, src, s.rs, dst),
                    (true, 8) => copy_columns::<8>(kc, src, s.rs, dst),
                    _ => {
                        for p in 0..kc {
                            let row = src.offset(p as isize * s.rs);
                            for j in 0..nr {
                                *dst.add(p * nr + j) = if j < cols { *row.add(j) } else { 0.0 };
                            }
                        }
                    }
                }
            } else {
                for j in 0..cols {
                    let col = src.offset(j as isize * s.cs);
                    for p in 0..kc {
                        *dst.add(p * nr + j) = *col.offset(p as isize * s.rs);
                    }
                }
                for p in 0..kc {
                    std::ptr::write_bytes(dst.add(p * nr + cols), 0, nr - cols);
                }
            }
        }
    }
}
