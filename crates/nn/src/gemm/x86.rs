//! x86-64 micro-kernels: two vectors of C per tile row, one broadcast of A per row and step.
//!
//! | kernel | vector | tile | accumulators | registers used |
//! |---|---|---|---|---|
//! | [`tile_avx2`] | `__m256` (8 floats) | 6×16 | 12 ymm | 15 of 16 |
//! | [`tile_avx512`] | `__m512` (16 floats) | 12×32 | 24 zmm | 27 of 32 (broadcasts fold into the FMA) |
//!
//! Both come from one macro body, so the AVX-512 kernel is the AVX2 kernel with wider vectors
//! and more rows; the tests run each kernel the CPU has against the portable reference.

use super::kernels::{a_rows, store_scalar, Tile};
use std::arch::x86_64::*;

macro_rules! tile_kernel {
    ($(#[$doc:meta])* $name:ident, $feat:literal, $mr:literal, $w:literal, $v:ty,
     $zero:ident, $load:ident, $loadu:ident, $storeu:ident, $set1:ident, $fmadd:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// See [`super::kernels::TileFn`]; the CPU must have the enabled features.
        #[target_feature(enable = $feat)]
        pub(super) unsafe fn $name(kc: usize, a: *const f32, b: *const f32, t: &Tile) {
            const MR: usize = $mr;
            const NR: usize = 2 * $w;
            let mut acc: [[$v; 2]; MR] = [[$zero(); 2]; MR];
            let rows = a_rows::<MR>(a, t);
            for p in 0..kc {
                // SAFETY: B panels are 64-byte aligned with NR floats per step; every row of
                // A has kc elements at stride acs.
                unsafe {
                    let b0 = $load(b.add(p * NR));
                    let b1 = $load(b.add(p * NR + $w));
                    for (i, row) in acc.iter_mut().enumerate() {
                        let ai = $set1(*rows[i].offset(p as isize * t.acs));
                        row[0] = $fmadd(ai, b0, row[0]);
                        row[1] = $fmadd(ai, b1, row[1]);
                    }
                }
            }
            if t.rows == MR && t.cols == NR {
                let beta = $set1(t.beta);
                for (i, row) in acc.iter().enumerate() {
                    // SAFETY: a full tile lies inside C.
                    unsafe {
                        let c = t.c.add(i * t.ldc);
                        if t.beta == 0.0 {
                            $storeu(c, row[0]);
                            $storeu(c.add($w), row[1]);
                        } else {
                            $storeu(c, $fmadd(beta, $loadu(c), row[0]));
                            $storeu(c.add($w), $fmadd(beta, $loadu(c.add($w)), row[1]));
                        }
                    }
                }
            } else {
                let mut tmp = [0.0f32; MR * NR];
                for (i, row) in acc.iter().enumerate() {
                    // SAFETY: tmp holds MR rows of NR floats.
                    unsafe {
                        $storeu(tmp.as_mut_ptr().add(i * NR), row[0]);
                        $storeu(tmp.as_mut_ptr().add(i * NR + $w), row[1]);
                    }
                }
                // SAFETY: the tile's valid part lies in C.
                unsafe { store_scalar::<true>(&tmp, NR, t) }
            }
        }
    };
}

tile_kernel!(
    /// AVX2 + FMA 6×16 tile.
    tile_avx2, "avx2,fma", 6, 8, __m256,
    _mm256_setzero_ps, _mm256_load_ps, _mm256_loadu_ps, _mm256_storeu_ps, _mm256_set1_ps, _mm256_fmadd_ps
);

tile_kernel!(
    /// AVX-512F 12×32 tile.
    tile_avx512, "avx512f", 12, 16, __m512,
    _mm512_setzero_ps, _mm512_load_ps, _mm512_loadu_ps, _mm512_storeu_ps, _mm512_set1_ps, _mm512_fmadd_ps
);
