//! Running mean/variance observation normalisation (Welford/Chan parallel update, f64).
//!
//! `x̂ = clip((x − μ) / √(σ² + ε), −c, c)` with ε = 1e-8 and `c` = [`RunningNorm::clip`].

/// Per-dimension running statistics.
#[derive(Clone, Debug, PartialEq)]
pub struct RunningNorm {
    /// Mean per dimension.
    pub mean: Vec<f64>,
    /// Variance per dimension.
    pub var: Vec<f64>,
    /// Samples seen (starts at 1e-4 as in Gymnasium's `RunningMeanStd`).
    pub count: f64,
    /// Clip bound of the normalised value.
    pub clip: f32,
}

impl RunningNorm {
    /// Identity statistics for `dim` inputs.
    pub fn new(dim: usize, clip: f32) -> Self {
        Self { mean: vec![0.0; dim], var: vec![1.0; dim], count: 1e-4, clip }
    }

    /// Folds `n` rows of `x` (`[n, dim]`) into the statistics.
    pub fn update(&mut self, x: &[f32], n: usize) {
        let d = self.mean.len();
        if n == 0 {
            return;
        }
        for j in 0..d {
            let col = (0..n).map(|i| x[i * d + j] as f64);
            let bm = col.clone().sum::<f64>() / n as f64;
            let bv = col.map(|v| (v - bm) * (v - bm)).sum::<f64>() / n as f64;
            let tot = self.count + n as f64;
            let delta = bm - self.mean[j];
            let m2 = self.var[j] * self.count + bv * n as f64 + delta * delta * self.count * n as f64 / tot;
            self.mean[j] += delta * n as f64 / tot;
            self.var[j] = m2 / tot;
        }
        self.count += n as f64;
    }

    /// Normalises `n` rows of `x` into `out`.
    pub fn apply(&self, x: &[f32], n: usize, out: &mut [f32]) {
        let d = self.mean.len();
        for i in 0..n {
            for j in 0..d {
                let v = (x[i * d + j] as f64 - self.mean[j]) / (self.var[j] + 1e-8).sqrt();
                out[i * d + j] = (v as f32).clamp(-self.clip, self.clip);
            }
        }
    }
}

impl crate::checkpoint::Checkpoint for RunningNorm {
    fn save(&self, w: &mut crate::checkpoint::TensorWriter) {
        let f = |v: &[f64]| v.iter().map(|x| *x as f32).collect::<Vec<f32>>();
        w.f32("obs_norm.mean", vec![self.mean.len()], &f(&self.mean));
        w.f32("obs_norm.var", vec![self.var.len()], &f(&self.var));
        w.f32("obs_norm.count_clip", vec![2], &[self.count as f32, self.clip]);
    }

    fn load(
        &mut self,
        r: &crate::checkpoint::TensorReader<'_>,
    ) -> Result<(), crate::checkpoint::CheckpointError> {
        let d = self.mean.len();
        let (mut m, mut v, mut c) = (vec![0.0; d], vec![0.0; d], [0.0; 2]);
        r.f32("obs_norm.mean", &[d], &mut m)?;
        r.f32("obs_norm.var", &[d], &mut v)?;
        r.f32("obs_norm.count_clip", &[2], &mut c)?;
        self.mean = m.iter().map(|x| *x as f64).collect();
        self.var = v.iter().map(|x| *x as f64).collect();
        (self.count, self.clip) = (c[0] as f64, c[1]);
        Ok(())
    }
}
