//! Independent random streams derived from one terrain seed, so that e.g. switching the perlin base of a pit
//! on or off does not move the pit.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Stream for the perlin noise (octave seeds and offsets).
pub(crate) const NOISE_STREAM: u64 = 1;
/// Stream for obstacle placement and size.
pub(crate) const OBSTACLE_STREAM: u64 = 2;

/// A ChaCha8 generator for `(seed, stream)`; the same pair always yields the same sequence.
pub(crate) fn stream_rng(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    rng
}

/// 0 for `t ≤ 0`, 1 for `t ≥ 1`, `3t² − 2t³` between (steepest, 1.5, at t = 0.5).
pub(crate) fn smoothstep(t: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Weight rising smoothly from 0 at distance `r0` to 1 at `r0 + blend` (a step at `r0` when `blend` is 0).
pub(crate) fn radial_fade(d: f64, r0: f64, blend: f64) -> f64 {
    if blend <= 0.0 {
        if d > r0 {
            1.0
        } else {
            0.0
        }
    } else {
        smoothstep((d - r0) / blend)
    }
}
