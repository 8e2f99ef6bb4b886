//! Register-tile micro-kernels: `C_tile = A_panel·B_panel + β·C_tile` over `kc` packed steps.
//!
//! A is read in place with its strides (see [`Tile`]), a B panel holds `kc` rows of `NR`
//! values (`b[p·NR + j]`, 64-byte aligned). Accumulators start at zero and take one
//! multiply-add per step in order; the tile then stores `acc` (β = 0) or `β·C + acc`.
//! The x86-64 kernels are in [`super::x86`]; the portable one here is the reference they
//! must match bit for bit when it runs with `FUSED` (see `tests.rs`).

use super::dispatch::Kernel;
use super::packed::Spec;

/// A tile's A operand (element `(i, p)` at `a + i·ars + p·acs`: a packed panel or A itself)
/// and where its result goes: `rows × cols` (≤ `MR × NR`) of C at row stride `ldc`. Rows of A
/// past `rows` are read from row 0 (their results are never stored).
pub(super) struct Tile {
    pub ars: isize,
    pub acs: isize,
    pub c: *mut f32,
    pub ldc: usize,
    pub beta: f32,
    pub rows: usize,
    pub cols: usize,
}

/// A micro-kernel: `(kc, a_panel, b_panel, tile)`.
///
/// Safety contract for callers: A with the tile's strides covers `rows × kc`, the B panel holds
/// `kc·NR` floats, the tile's valid part lies in C, and the CPU has the kernel's instructions.
pub(super) type TileFn = unsafe fn(usize, *const f32, *const f32, &Tile);

/// The tile shape and function of a packed kernel (`None` for `Matrixmultiply`).
pub(super) fn spec(k: Kernel) -> Option<Spec> {
    match k {
        #[cfg(target_arch = "x86_64")]
        Kernel::Avx512 => Some(Spec { mr: 12, nr: 32, tile: super::x86::tile_avx512 }),
        #[cfg(target_arch = "x86_64")]
        Kernel::Avx2Fma => Some(Spec { mr: 6, nr: 16, tile: super::x86::tile_avx2 }),
        Kernel::Neon | Kernel::PortableFma => Some(Spec { mr: 8, nr: 8, tile: tile_portable::<8, 8, true> }),
        Kernel::Portable => Some(Spec { mr: 4, nr: 8, tile: tile_portable::<4, 8, false> }),
        _ => None,
    }
}

/// Writes a finished accumulator tile `acc` (`MR×NR`, row stride `nr`) into C: all of it, or
/// the valid part of an edge tile. `FUSED` rounds `β·C + acc` once, as the vector stores do.
///
/// # Safety
/// The tile's valid part lies in C.
#[inline(always)]
pub(super) unsafe fn store_scalar<const FUSED: bool>(acc: &[f32], nr: usize, t: &Tile) {
    for i in 0..t.rows {
        // SAFETY: row i, columns 0..cols of the tile are inside C.
        let row = unsafe { std::slice::from_raw_parts_mut(t.c.add(i * t.ldc), t.cols) };
        let src = &acc[i * nr..i * nr + t.cols];
        if t.beta == 0.0 {
            // An element loop: `copy_from_slice` would call `memcpy` for a few floats.
            row.iter_mut().zip(src).for_each(|(c, &v)| *c = v);
        } else if FUSED {
            row.iter_mut().zip(src).for_each(|(c, &v)| *c = t.beta.mul_add(*c, v));
        } else {
            row.iter_mut().zip(src).for_each(|(c, &v)| *c = t.beta * *c + v);
        }
    }
}

/// The portable tile: arrays of `NR` accumulators that LLVM vectorises for the target's
/// baseline (SSE2 on x86-64, Advanced SIMD on aarch64). `FUSED` uses `f32::mul_add`, a
/// single instruction where the target has FMA (aarch64 always), a slow library call elsewhere.
///
/// # Safety
/// See [`TileFn`].
unsafe fn tile_portable<const MR: usize, const NR: usize, const FUSED: bool>(
    kc: usize,
    a: *const f32,
    b: *const f32,
    t: &Tile,
) {
    let mut acc = [[0.0f32; NR]; MR];
    let rows = a_rows::<MR>(a, t);
    // SAFETY: the panel holds kc·NR floats.
    let b = unsafe { std::slice::from_raw_parts(b, kc * NR) };
    for (p, bp) in b.chunks_exact(NR).enumerate() {
        for i in 0..MR {
            // SAFETY: row i (or row 0 past `rows`) has kc elements at stride acs.
            let ai = unsafe { *rows[i].offset(p as isize * t.acs) };
            for j in 0..NR {
                acc[i][j] = if FUSED { ai.mul_add(bp[j], acc[i][j]) } else { acc[i][j] + ai * bp[j] };
            }
        }
    }
    // SAFETY: forwarded.
    unsafe { store_scalar::<FUSED>(acc.as_flattened(), NR, t) }
}

/// Start of each of the `MR` rows of A a tile reads (rows past `t.rows` repeat row 0).
#[inline(always)]
pub(super) fn a_rows<const MR: usize>(a: *const f32, t: &Tile) -> [*const f32; MR] {
    std::array::from_fn(|i| a.wrapping_offset(if i < t.rows { i as isize * t.ars } else { 0 }))
}
