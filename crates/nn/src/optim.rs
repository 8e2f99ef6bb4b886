//! Fused in-place Adam, Polyak averaging and gradient-norm clipping over flat vectors.
//!
//! Adam (Kingma & Ba 2015, PyTorch form), step `t ≥ 1`:
//! `m ← β₁m + (1−β₁)g`, `v ← β₂v + (1−β₂)g²`,
//! `θ ← θ − lr/(1−β₁ᵗ) · m / (√v/√(1−β₂ᵗ) + ε)`.
//!
//! Polyak (soft target update, Algorithm 1 line 17): `θ' ← τθ + (1−τ)θ'` (the paper prints
//! `τθ − (1−τ)θ'`, a sign typo; Haarnoja et al. 2018 and every public SAC use `+`).
//!
//! Inside a multi-thread [`crate::Threads`] pool both loops are split into one chunk per thread.

use crate::simd::elementwise;

/// Adam hyperparameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdamConfig {
    /// Learning rate.
    pub lr: f32,
    /// First-moment decay β₁ (default 0.9).
    pub beta1: f32,
    /// Second-moment decay β₂ (default 0.999).
    pub beta2: f32,
    /// Denominator ε (default 1e-8).
    pub eps: f32,
}

impl AdamConfig {
    /// PyTorch defaults with learning rate `lr`.
    pub fn with_lr(lr: f32) -> Self {
        Self { lr, beta1: 0.9, beta2: 0.999, eps: 1e-8 }
    }
}

/// One chunk of (parameters, gradients, first moments, second moments).
type AdamChunk<'a> = (((&'a mut [f32], &'a [f32]), &'a mut [f32]), &'a mut [f32]);

/// Adam state for one flat parameter vector.
#[derive(Clone, Debug, PartialEq)]
pub struct Adam {
    /// Hyperparameters.
    pub cfg: AdamConfig,
    /// First moments.
    pub m: Vec<f32>,
    /// Second moments.
    pub v: Vec<f32>,
    /// Steps taken.
    pub t: u64,
}

impl Adam {
    /// Zero state for `n` parameters.
    pub fn new(n: usize, cfg: AdamConfig) -> Self {
        Self { cfg, m: vec![0.0; n], v: vec![0.0; n], t: 0 }
    }

    /// One fused step on `params` with gradient `grads` (same length).
    pub fn step(&mut self, params: &mut [f32], grads: &[f32]) {
        assert!(params.len() == self.m.len() && grads.len() == self.m.len(), "adam: length mismatch");
        self.t += 1;
        let AdamConfig { lr, beta1: b1, beta2: b2, eps } = self.cfg;
        let bc1 = 1.0 - (b1 as f64).powi(self.t as i32);
        let bc2 = 1.0 - (b2 as f64).powi(self.t as i32);
        let step = (lr as f64 / bc1) as f32;
        let inv_sqrt_bc2 = (1.0 / bc2.sqrt()) as f32;
        let coefs = [b1, b2, step, inv_sqrt_bc2, eps];
        let kernel = |(((p, g), m), v): AdamChunk<'_>| adam_chunk(p, g, m, v, coefs);
        let chunk = par_chunk(params.len());
        if chunk < params.len() {
            use rayon::prelude::*;
            let it = params.par_chunks_mut(chunk).zip(grads.par_chunks(chunk));
            it.zip(self.m.par_chunks_mut(chunk)).zip(self.v.par_chunks_mut(chunk)).for_each(kernel);
        } else {
            kernel((((params, grads), &mut self.m[..]), &mut self.v[..]));
        }
    }
}

elementwise! {
/// Adam's update on one chunk; `c` = [β₁, β₂, lr/(1−β₁ᵗ), 1/√(1−β₂ᵗ), ε].
fn adam_chunk(p: &mut [f32], g: &[f32], m: &mut [f32], v: &mut [f32], c: [f32; 5]) {
    let [b1, b2, step, inv_sqrt_bc2, eps] = c;
    for (((p, &g), m), v) in p.iter_mut().zip(g).zip(m.iter_mut()).zip(v.iter_mut()) {
        *m = b1 * *m + (1.0 - b1) * g;
        *v = b2 * *v + (1.0 - b2) * g * g;
        *p -= step * *m / (v.sqrt() * inv_sqrt_bc2 + eps);
    }
}
}

elementwise! {
/// `t ← t + τ(s − t)` on one chunk.
fn polyak_chunk(t: &mut [f32], s: &[f32], tau: f32) {
    t.iter_mut().zip(s).for_each(|(t, &s)| *t += tau * (s - *t));
}
}

/// Chunk length that splits `len` elements across the current rayon pool (`len` itself when
/// not inside a multi-thread pool or when the vector is too short to be worth it).
fn par_chunk(len: usize) -> usize {
    let threads = rayon::current_num_threads();
    if rayon::current_thread_index().is_none() || threads < 2 || len < 1 << 15 {
        len.max(1)
    } else {
        len.div_ceil(threads)
    }
}

/// Soft target update `target ← τ·source + (1−τ)·target`.
pub fn polyak(target: &mut [f32], source: &[f32], tau: f32) {
    assert_eq!(target.len(), source.len(), "polyak: length mismatch");
    let kernel = |(t, s): (&mut [f32], &[f32])| polyak_chunk(t, s, tau);
    let chunk = par_chunk(target.len());
    if chunk < target.len() {
        use rayon::prelude::*;
        target.par_chunks_mut(chunk).zip(source.par_chunks(chunk)).for_each(kernel);
    } else {
        kernel((target, source));
    }
}

/// Scales `grads` so that its L2 norm is at most `max_norm`; returns the norm before clipping.
pub fn clip_grad_norm(grads: &mut [f32], max_norm: f32) -> f32 {
    let norm = grads.iter().map(|g| (*g as f64) * (*g as f64)).sum::<f64>().sqrt() as f32;
    if norm > max_norm && norm > 0.0 {
        let s = max_norm / (norm + 1e-6);
        grads.iter_mut().for_each(|g| *g *= s);
    }
    norm
}
