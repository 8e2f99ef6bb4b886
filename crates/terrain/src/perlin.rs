//! Rough but walkable ground: fractal (multi-octave) Perlin noise from the `noise` crate, like the paper's
//! Fig. 5b.
//!
//! h(x, y) = A · w(x, y) · n(x, y) / max|w·n|, with n = Σᵢ pⁱ·perlinᵢ(f·lⁱ·(x, y) + oᵢ) / Σᵢ pⁱ over the octaves
//! i = 0..octaves (p persistence, l lacunarity, f base frequency, oᵢ a seeded offset, each octave its own seed),
//! and w a weight that is 0 within `spawn_flat_radius_m` of the origin and blends to 1 (so the robot spawns on
//! level ground). The peak |h| is therefore exactly A = `amplitude_m`. The map is then measured: if its steepest
//! walkable cell is steeper than `max_slope_deg`, all heights are scaled down until it is not, so the ground is
//! walkable by construction and the peak may end up below A.

use noise::{NoiseFn, Perlin};
use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::error::{check_range, Result, TerrainError};
use crate::grid::GridParams;
use crate::heightmap::Heightmap;
use crate::seeds::{radial_fade, stream_rng, NOISE_STREAM};

/// Fractal-noise parameters (for the perlin terrain and for the base under a hill or pit).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NoiseParams {
    /// Peak |height| [m]; default 0.03 (a ±3 cm field was walked 5/5 by the prototype gait). Range [0, 0.3]
    /// (the paper's maps span ±0.3 m); 0 gives flat ground.
    pub amplitude_m: f64,
    /// Spatial frequency of the first octave [1/m]; default 1.0 (1 m bumps). Range [0.05, 20].
    pub base_frequency_per_m: f64,
    /// Number of octaves; default 4 (finest wavelength 12.5 cm, 6 cells at 2 cm). Range 1..=8.
    pub octaves: u32,
    /// Amplitude ratio between successive octaves; default 0.5. Range (0, 1].
    pub persistence: f64,
    /// Frequency ratio between successive octaves; default 2.0. Range [1, 4].
    pub lacunarity: f64,
    /// Steepest slope allowed outside obstacles [deg]; default 15 (well below the ≥ 30° flank of an impassable
    /// hill). Range [1, 45]. Heights are scaled down if needed.
    pub max_slope_deg: f64,
    /// Radius around the origin (the spawn) kept level [m]; default 0.3 (the body is 0.40 × 0.43 m, the feet
    /// stand within ~0.2 m of its centre). Range [0, 2].
    pub spawn_flat_radius_m: f64,
    /// Width of the blend from level to full noise outside that radius [m]; default 0.3. Range [0, 2].
    pub spawn_blend_m: f64,
}

impl Default for NoiseParams {
    fn default() -> Self {
        Self {
            amplitude_m: 0.03,
            base_frequency_per_m: 1.0,
            octaves: 4,
            persistence: 0.5,
            lacunarity: 2.0,
            max_slope_deg: 15.0,
            spawn_flat_radius_m: 0.3,
            spawn_blend_m: 0.3,
        }
    }
}

impl NoiseParams {
    /// Checks every field; `prefix` is the dotted key of this table (`noise` or `base`).
    pub fn validate(&self, prefix: &str) -> Result<()> {
        let key = |f: &str| format!("{prefix}.{f}");
        check_range(&key("amplitude_m"), self.amplitude_m, 0.0, 0.3)?;
        check_range(&key("base_frequency_per_m"), self.base_frequency_per_m, 0.05, 20.0)?;
        if !(1..=8).contains(&self.octaves) {
            return Err(TerrainError::param(&key("octaves"), self.octaves, "must be in 1..=8"));
        }
        check_range(&key("persistence"), self.persistence, 1e-3, 1.0)?;
        check_range(&key("lacunarity"), self.lacunarity, 1.0, 4.0)?;
        check_range(&key("max_slope_deg"), self.max_slope_deg, 1.0, 45.0)?;
        check_range(&key("spawn_flat_radius_m"), self.spawn_flat_radius_m, 0.0, 2.0)?;
        check_range(&key("spawn_blend_m"), self.spawn_blend_m, 0.0, 2.0)
    }
}

/// Parameters of the `perlin` terrain.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PerlinParams {
    /// Map extent and resolution.
    pub grid: GridParams,
    /// The noise.
    pub noise: NoiseParams,
}

impl PerlinParams {
    /// Checks every field, naming it by its dotted key.
    pub fn validate(&self) -> Result<()> {
        self.grid.validate("grid")?;
        self.noise.validate("noise")
    }
}

/// The `perlin` terrain: noise over the whole map, level around the spawn.
pub fn generate_perlin(params: &PerlinParams, seed: u64) -> Result<Heightmap> {
    params.validate()?;
    noise_map(&params.grid, &params.noise, seed, |_, _| 1.0, |_, _| true)
}

/// Noise on `grid`, additionally weighted by `fade(x, y)` ∈ [0, 1], normalised to peak `amplitude_m`, then
/// scaled down until the cells whose corners all satisfy `walkable` are no steeper than `max_slope_deg`.
pub(crate) fn noise_map(
    grid: &GridParams,
    params: &NoiseParams,
    seed: u64,
    fade: impl Fn(f64, f64) -> f64,
    walkable: impl Fn(f64, f64) -> bool,
) -> Result<Heightmap> {
    let fractal = Fractal::new(params, seed);
    let spawn = |x: f64, y: f64| radial_fade(x.hypot(y), params.spawn_flat_radius_m, params.spawn_blend_m);
    let mut map = grid.build(|x, y| fractal.value(x, y) * spawn(x, y) * fade(x, y))?;
    let peak = map.heights().iter().fold(0.0f64, |m, h| m.max(h.abs()));
    let mut scale = if peak > 1e-12 { params.amplitude_m / peak } else { 0.0 };
    scale_heights(&mut map, scale);
    let gradient = map.max_gradient_where(&walkable);
    let limit = params.max_slope_deg.to_radians().tan();
    if gradient > limit {
        scale = limit / gradient * (1.0 - 1e-9);
        scale_heights(&mut map, scale);
    }
    Ok(map)
}

fn scale_heights(map: &mut Heightmap, scale: f64) {
    map.heights_mut().iter_mut().for_each(|h| *h *= scale);
}

/// One Perlin generator per octave, with its frequency, weight and offset.
struct Fractal {
    octaves: Vec<Octave>,
    norm: f64,
}

struct Octave {
    perlin: Perlin,
    frequency: f64,
    weight: f64,
    offset: [f64; 2],
}

impl Fractal {
    fn new(params: &NoiseParams, seed: u64) -> Self {
        let mut rng = stream_rng(seed, NOISE_STREAM);
        let mut octaves = Vec::new();
        let (mut frequency, mut weight) = (params.base_frequency_per_m, 1.0);
        for _ in 0..params.octaves {
            let perlin = Perlin::new(rng.gen());
            // Offsets keep the origin off the integer lattice, where every Perlin octave is exactly 0.
            let offset = [rng.gen_range(0.0..256.0), rng.gen_range(0.0..256.0)];
            octaves.push(Octave { perlin, frequency, weight, offset });
            frequency *= params.lacunarity;
            weight *= params.persistence;
        }
        let norm = octaves.iter().map(|o| o.weight).sum();
        Self { octaves, norm }
    }

    /// Noise in [−1, 1] at world `(x, y)`.
    fn value(&self, x: f64, y: f64) -> f64 {
        let sum: f64 = self
            .octaves
            .iter()
            .map(|o| o.weight * o.perlin.get([o.frequency * x + o.offset[0], o.frequency * y + o.offset[1]]))
            .sum();
        (sum / self.norm).clamp(-1.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn peak(m: &Heightmap) -> f64 {
        m.heights().iter().fold(0.0f64, |a, h| a.max(h.abs()))
    }

    #[test]
    fn amplitude_is_the_peak_when_the_slope_limit_does_not_bind() {
        let p = PerlinParams::default();
        for seed in 0..5 {
            let m = generate_perlin(&p, seed).expect("generates");
            let slope = m.max_slope_deg();
            assert!(slope < p.noise.max_slope_deg, "seed {seed}: slope {slope}");
            assert!((peak(&m) - p.noise.amplitude_m).abs() < 1e-12, "seed {seed}: peak {}", peak(&m));
        }
    }

    #[test]
    fn slope_limit_binds_on_steep_noise() {
        let mut p = PerlinParams::default();
        p.noise.amplitude_m = 0.2;
        p.noise.base_frequency_per_m = 4.0;
        p.noise.max_slope_deg = 10.0;
        let m = generate_perlin(&p, 7).expect("generates");
        let slope = m.max_slope_deg();
        assert!(slope <= 10.0 && slope > 9.99, "slope {slope}");
        assert!(peak(&m) < 0.2, "rescaled below the amplitude");
    }

    #[test]
    fn spawn_region_is_level() {
        let m = generate_perlin(&PerlinParams::default(), 3).expect("generates");
        for &(x, y) in &[(0.0, 0.0), (0.27, 0.0), (0.0, -0.27), (0.18, 0.18)] {
            assert_eq!(m.height_at(x, y), 0.0, "at ({x}, {y})");
        }
        assert!(m.heights().iter().any(|h| h.abs() > 0.01));
    }

    #[test]
    fn out_of_range_parameters_name_the_field() {
        let mut p = PerlinParams::default();
        p.noise.octaves = 0;
        assert!(p.validate().expect_err("0 octaves").to_string().contains("noise.octaves"));
        p.noise.octaves = 4;
        p.noise.amplitude_m = -0.1;
        assert!(generate_perlin(&p, 0).expect_err("negative").to_string().contains("noise.amplitude_m"));
    }
}
