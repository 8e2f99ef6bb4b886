//! Branch-free `exp`, `tanh` and `ln(1 + x)` in f32 that the compiler can vectorise (the
//! tanh-Gaussian head evaluates them for every action of every row of the batch).
//!
//! * `exp x = 2ⁿ·e^r`, `n = round(x/ln 2)`, `r = x − n·ln 2` (Cody–Waite split of ln 2),
//!   `e^r` by its degree-6 Taylor polynomial on `|r| ≤ ln2/2`; relative error < 3·10⁻⁷.
//! * `tanh x = sign(x)(1 − e)/(1 + e)` with `e = exp(−2|x|)`.
//! * `ln(1 + x)` for `x ∈ [0, 1]`: `t = x/(2 + x) ∈ [0, ⅓]`, `ln(1+x) = 2 artanh t =
//!   2(t + t³/3 + … + t¹³/13)`; absolute error < 10⁻⁸.

/// `eˣ`, clamped to the normal f32 range (x in [−87, 88]).
#[inline(always)]
pub fn exp(x: f32) -> f32 {
    let x = x.clamp(-87.0, 88.0);
    let n = round_ties_even_small(x * std::f32::consts::LOG2_E);
    let r = x - n * 0.693_145_75 - n * 1.428_606_8e-6;
    let p = 1.0
        + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0 + r * (1.0 / 720.0))))));
    p * f32::from_bits(((n as i32 + 127) as u32) << 23)
}

/// `x` rounded to the nearest integer, ties to even, for `|x| < 2²²`: adding and taking away
/// 1.5·2²³ leaves no fraction bits (the default rounding mode does the rounding). Equal to
/// `f32::round_ties_even` in that range (up to the sign of a zero result, which `exp` does
/// not see: `n` only enters as `n as i32` and through `n·ln 2`), and two additions on every target, whereas the x86-64
/// baseline has no rounding instruction (`round_ties_even` is a call to `rintf` there).
#[inline(always)]
pub fn round_ties_even_small(x: f32) -> f32 {
    const MAGIC: f32 = 12_582_912.0; // 1.5 · 2²³
    (x + MAGIC) - MAGIC
}

/// `tanh x`.
#[inline(always)]
pub fn tanh(x: f32) -> f32 {
    let e = exp(-2.0 * x.abs());
    ((1.0 - e) / (1.0 + e)).copysign(x)
}

/// `ln(1 + x)` for `x ∈ [0, 1]`.
#[inline(always)]
pub fn ln_1p_unit(x: f32) -> f32 {
    let t = x / (2.0 + x);
    let t2 = t * t;
    let s = 1.0
        + t2 * (1.0 / 3.0
            + t2 * (1.0 / 5.0 + t2 * (1.0 / 7.0 + t2 * (1.0 / 9.0 + t2 * (1.0 / 11.0 + t2 / 13.0)))));
    2.0 * t * s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magic_rounding_equals_round_ties_even() {
        let mut x = -200.0f32;
        while x <= 200.0 {
            for v in [x, x + 0.5, x - 0.5, x + 0.499_999_97, x + 0.500_000_03] {
                assert_eq!(round_ties_even_small(v), v.round_ties_even(), "at {v}");
            }
            x += 0.25;
        }
        for bits in (0..u32::MAX).step_by(4099) {
            let v = f32::from_bits(bits);
            if v.abs() < 4_194_304.0 {
                assert_eq!(round_ties_even_small(v), v.round_ties_even(), "at {v:e}");
            }
        }
    }

    #[test]
    fn match_std_on_a_grid() {
        let (mut e_exp, mut e_tanh, mut e_ln) = (0.0f64, 0.0f64, 0.0f64);
        for i in -20_000..=20_000 {
            let x = i as f32 * 1e-3 * 4.0; // [-80, 80]
            e_exp = e_exp.max(((exp(x) as f64) / (x as f64).exp() - 1.0).abs());
            let y = x / 8.0;
            e_tanh = e_tanh.max((tanh(y) as f64 - (y as f64).tanh()).abs());
            let u = (i + 20_000) as f32 / 40_000.0; // [0, 1]
            e_ln = e_ln.max((ln_1p_unit(u) as f64 - (u as f64).ln_1p()).abs());
        }
        assert!(e_exp < 5e-7, "exp relative error {e_exp}");
        assert!(e_tanh < 5e-7, "tanh absolute error {e_tanh}");
        assert!(e_ln < 2e-7, "ln_1p absolute error {e_ln}");
    }
}
