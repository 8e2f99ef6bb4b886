//! Element-wise activations, fused with the bias add of a dense layer.
//!
//! Forward (fused): `y = f(z + b)` row by row over a `[n, out]` buffer holding `z = x·Wᵀ`.
//! Backward needs only the stored output `y`:
//! `relu'(z) = 1[y > 0]`, `tanh'(z) = 1 − y²`, `identity' = 1`.

use crate::simd::elementwise;

/// Activation applied after the bias add.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Activation {
    /// `f(z) = z`.
    Identity,
    /// `f(z) = max(z, 0)`.
    Relu,
    /// `f(z) = tanh(z)`.
    Tanh,
}

elementwise! {
/// In place on `y` (`[n, out]`, row-major): `y[i, j] = f(y[i, j] + bias[j])`.
pub fn bias_act_forward(y: &mut [f32], bias: &[f32], act: Activation) {
    let out = bias.len();
    for row in y.chunks_exact_mut(out) {
        match act {
            Activation::Identity => row.iter_mut().zip(bias).for_each(|(v, b)| *v += b),
            Activation::Relu => row.iter_mut().zip(bias).for_each(|(v, b)| *v = (*v + b).max(0.0)),
            Activation::Tanh => row.iter_mut().zip(bias).for_each(|(v, b)| *v = (*v + b).tanh()),
        }
    }
}
}

elementwise! {
/// In place on `dy`: `dz = dy ⊙ f'(z)` written from the stored outputs `y`.
pub fn act_backward(dy: &mut [f32], y: &[f32], act: Activation) {
    match act {
        Activation::Identity => {}
        Activation::Relu => dy.iter_mut().zip(y).for_each(|(d, &v)| {
            if v <= 0.0 {
                *d = 0.0
            }
        }),
        Activation::Tanh => dy.iter_mut().zip(y).for_each(|(d, &v)| *d *= 1.0 - v * v),
    }
}
}

elementwise! {
/// `db[j] = Σ_i dz[i, j]` over a `[n, out]` buffer (overwrites `db`).
pub fn bias_grad(dz: &[f32], db: &mut [f32]) {
    db.iter_mut().for_each(|v| *v = 0.0);
    for row in dz.chunks_exact(db.len()) {
        db.iter_mut().zip(row).for_each(|(g, d)| *g += d);
    }
}
}
