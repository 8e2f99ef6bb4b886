//! Temporally correlated exploration noise: Gaussian sequences with power spectrum ∝ 1/f^β.
//!
//! SAC's actions are `tanh(μ + σ·ε)`; the paper (and CleanRL, SB3) draw ε white, independent
//! per control step. Eberhard et al. 2023 ("Pink Noise Is All You Need: Colored Noise
//! Exploration in Deep Reinforcement Learning", ICLR) draw ε from a colored-noise sequence per
//! episode instead: β = 0 is white, β = 1 pink, β = 2 red (Brownian-like, close to
//! Ornstein–Uhlenbeck). Low frequencies carry more of the variance as β grows, so a noise-driven
//! turn lasts long enough to take the robot round an obstacle rather than averaging out within
//! the steering filter's τ. The marginal of every ε stays N(0, 1); only its correlation in time
//! changes, so SAC's update (which redraws its own white ε) is untouched.
//!
//! Sequences are drawn by Timmer & König's method (1995, "On generating power law noise",
//! A&A 300), as the `colorednoise` Python package does: Fourier amplitudes N(0, 1)·f^(−β/2)
//! for f = k/T (f ≥ 1/T), inverse real DFT, scaled to unit expected variance.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// The exploration noise's colour (`[sac.exploration]`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ExplorationNoise {
    /// Spectral exponent β of ε's power spectrum ∝ 1/f^β [-]; default 0 (white: the paper's SAC,
    /// bit for bit). 1 is pink (Eberhard et al. 2023's default), 2 red. Range [0, 3].
    pub beta: f32,
    /// Length of one drawn sequence [control steps]; default 500 (a 10 s training episode at
    /// 50 Hz). Each episode starts a fresh one; a longer episode draws the next. Range [2, 10 000]
    /// (the inverse DFT is direct, O(T²) per action and sequence).
    pub sequence_steps: usize,
}

impl Default for ExplorationNoise {
    fn default() -> Self {
        Self { beta: 0.0, sequence_steps: 500 }
    }
}

impl ExplorationNoise {
    /// Whether ε is colored (β > 0).
    pub fn colored(&self) -> bool {
        self.beta > 0.0
    }

    /// Rejects out-of-range values (named in the error).
    pub fn validate(&self) -> Result<(), crate::RlError> {
        crate::check_range("exploration.beta", self.beta.into(), 0.0, 3.0)?;
        crate::check_range("exploration.sequence_steps", self.sequence_steps as f64, 2.0, 1e4)
    }
}

/// The per-frequency amplitude scale f^(−β/2) of a length-`t` sequence, k = 0..=t/2 (f = k/t,
/// floored at 1/t so that the mean is drawn like the lowest frequency).
fn amplitude_scale(t: usize, beta: f64) -> Vec<f64> {
    (0..=t / 2).map(|k| (k.max(1) as f64 / t as f64).powf(-beta / 2.0)).collect()
}

/// The standard deviation the inverse DFT of amplitudes drawn at `scale` has in expectation
/// (`colorednoise.powerlaw_psd_gaussian`'s σ), so that dividing by it gives unit variance.
fn sequence_sigma(scale: &[f64], t: usize) -> f64 {
    let mut w: Vec<f64> = scale[1..].to_vec();
    if let Some(last) = w.last_mut() {
        *last *= (1 + t % 2) as f64 / 2.0;
    }
    2.0 * w.iter().map(|v| v * v).sum::<f64>().sqrt() / t as f64
}

/// numpy's `irfft(re + i·im, n = t)`: the real length-`t` sequence whose DFT's first t/2 + 1
/// bins are (`re`, `im`) (imaginary parts of bin 0 and, for even t, bin t/2 ignored).
pub fn inverse_real_dft(re: &[f64], im: &[f64], t: usize, out: &mut [f64]) {
    let half = t / 2;
    let table: Vec<(f64, f64)> = (0..t).map(|m| (TAU * m as f64 / t as f64).sin_cos()).collect();
    for (n, y) in out.iter_mut().enumerate().take(t) {
        let mut s = re[0];
        for k in 1..=half {
            let (sin, cos) = table[(k * n) % t];
            s += if t.is_multiple_of(2) && k == half {
                re[k] * cos
            } else {
                2.0 * (re[k] * cos - im[k] * sin)
            };
        }
        *y = s / t as f64;
    }
}

/// One unit-variance 1/f^β sequence of length `t` from `rng` (Timmer & König 1995).
pub fn powerlaw_sequence(beta: f64, t: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let scale = amplitude_scale(t, beta);
    let mut draw = |s: &f64| -> f64 {
        let e: f64 = StandardNormal.sample(&mut *rng);
        s * e
    };
    let mut re: Vec<f64> = scale.iter().map(&mut draw).collect();
    let mut im: Vec<f64> = scale.iter().map(&mut draw).collect();
    // Bin 0 (and t/2 for even t) is real; √2 keeps its variance that of the complex bins.
    im[0] = 0.0;
    re[0] *= std::f64::consts::SQRT_2;
    if t.is_multiple_of(2) {
        im[t / 2] = 0.0;
        re[t / 2] *= std::f64::consts::SQRT_2;
    }
    let mut out = vec![0.0; t];
    inverse_real_dft(&re, &im, t, &mut out);
    let sigma = sequence_sigma(&scale, t);
    out.iter_mut().for_each(|v| *v /= sigma);
    out
}

/// One env row's noise: `sequence_steps × act_dim` values, column j the sequence of action j.
#[derive(Clone, Debug, Default)]
struct Row {
    values: Vec<f32>,
    pos: usize,
    key: u64,
    chunk: u64,
}

/// Colored ε for every env row, each row's sequences drawn from its own stream keyed by the
/// run's seed, the row and the env step its episode began at (so a resumed run draws what its
/// episodes' starts determine, not a replay of the run's first episode).
#[derive(Clone, Debug)]
pub struct ColoredNoise {
    cfg: ExplorationNoise,
    act_dim: usize,
    seed: u64,
    rows: Vec<Row>,
}

impl ColoredNoise {
    /// Noise for `act_dim` actions; rows are added as envs appear.
    pub fn new(cfg: ExplorationNoise, act_dim: usize, seed: u64) -> Self {
        Self { cfg, act_dim, seed, rows: Vec::new() }
    }

    fn row_mut(&mut self, env: usize) -> &mut Row {
        if self.rows.len() <= env {
            self.rows.resize(env + 1, Row::default());
        }
        &mut self.rows[env]
    }

    /// Env `env` starts an episode after `env_steps` transitions: its next ε begin a fresh sequence.
    pub fn episode_start(&mut self, env: usize, env_steps: u64) {
        let row = self.row_mut(env);
        (row.key, row.chunk) = (env_steps, 0);
        row.values.clear();
    }

    /// Writes env `env`'s ε for this control step into `out` (`act_dim` values).
    pub fn next(&mut self, env: usize, out: &mut [f32]) {
        let (a, t, beta, seed) = (self.act_dim, self.cfg.sequence_steps, self.cfg.beta as f64, self.seed);
        let row = self.row_mut(env);
        if row.pos >= t || row.values.is_empty() {
            let stream = [seed, env as u64, row.key, row.chunk];
            let mut rng = ChaCha8Rng::seed_from_u64(mix(stream));
            row.values = vec![0.0; t * a];
            for j in 0..a {
                for (n, v) in powerlaw_sequence(beta, t, &mut rng).into_iter().enumerate() {
                    row.values[n * a + j] = v as f32;
                }
            }
            (row.pos, row.chunk) = (0, row.chunk + 1);
        }
        out[..a].copy_from_slice(&row.values[row.pos * a..(row.pos + 1) * a]);
        row.pos += 1;
    }
}

/// One 64-bit seed from several: each word folded in through SplitMix64's step.
fn mix(words: [u64; 4]) -> u64 {
    words.iter().fold(GOLDEN, |h, &w| splitmix64(h ^ w))
}

const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64: one step of its counter and its finaliser (decorrelates nearby integers).
fn splitmix64(z: u64) -> u64 {
    let z = z.wrapping_add(GOLDEN);
    let z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    let z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
