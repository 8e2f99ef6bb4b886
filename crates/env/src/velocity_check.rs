//! How far the leg-odometry estimate (`lin_vel_est`, [`crate::velocity_estimate`]) is from the
//! true torso velocity along whole episodes of the gait prior (zero residuals, no steering):
//! `hexapod bench velocity`, and the test that bounds the error.

use serde::Serialize;

use crate::{EnvConfig, EnvError, HexapodEnv};

/// Error of the estimate over every control step of the episodes, torso frame [m/s].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VelocityError {
    /// Episodes run.
    pub episodes: usize,
    /// Control steps compared (the first second of each episode, the start from rest, skipped).
    pub steps: usize,
    /// RMS of estimate − truth, forward and lateral.
    pub rmse: [f64; 2],
    /// Mean of estimate − truth, forward and lateral.
    pub bias: [f64; 2],
    /// RMS of the truth itself: the error of an estimate that always says 0.
    pub rms_truth: [f64; 2],
    /// RMS error of 1-s means (50 steps at 50 Hz): what a speed command is tracked against.
    pub rmse_1s_mean: [f64; 2],
}

/// Runs `episodes` episodes of `cfg` (its `velocity_estimate` turned on, the velocimeter's noise
/// off so that its slice is the truth) from seeds `seed, seed + 1, …`.
pub fn velocity_error(cfg: &EnvConfig, episodes: usize, seed: u64) -> Result<VelocityError, EnvError> {
    let mut cfg = cfg.clone();
    cfg.obs.velocity_estimate.enabled = true;
    cfg.obs.noise.lin_vel = 0.0;
    let mut env = HexapodEnv::new(cfg)?;
    let at = |name| env.layout().get(name).map(|s| s.range.start).expect("every layout has it now");
    let (truth, est) = (at("lin_vel"), at("lin_vel_est"));
    let skip = (1.0 / env.dt()).round() as usize;
    let action = vec![0.0f32; env.act_dim()];
    let mut obs = vec![0.0; env.obs_dim()];
    let mut acc = Acc::default();
    for e in 0..episodes {
        env.reset_into(seed + e as u64, &mut obs)?;
        let mut window = Vec::new();
        for k in 0.. {
            let s = env.step_into(&action, &mut obs)?;
            if k >= skip {
                let d = [obs[est] - obs[truth], obs[est + 1] - obs[truth + 1]].map(f64::from);
                acc.add(d, [f64::from(obs[truth]), f64::from(obs[truth + 1])]);
                window.push(d);
                if window.len() == skip {
                    acc.add_window(&window);
                    window.clear();
                }
            }
            if s.terminated || s.truncated {
                break;
            }
        }
    }
    Ok(acc.finish(episodes))
}

#[derive(Default)]
struct Acc {
    n: usize,
    sq: [f64; 2],
    sum: [f64; 2],
    truth_sq: [f64; 2],
    windows: usize,
    window_sq: [f64; 2],
}

impl Acc {
    fn add(&mut self, d: [f64; 2], truth: [f64; 2]) {
        self.n += 1;
        for k in 0..2 {
            self.sq[k] += d[k] * d[k];
            self.sum[k] += d[k];
            self.truth_sq[k] += truth[k] * truth[k];
        }
    }

    fn add_window(&mut self, w: &[[f64; 2]]) {
        self.windows += 1;
        for k in 0..2 {
            let m = w.iter().map(|d| d[k]).sum::<f64>() / w.len() as f64;
            self.window_sq[k] += m * m;
        }
    }

    fn finish(&self, episodes: usize) -> VelocityError {
        let (n, w) = (self.n.max(1) as f64, self.windows.max(1) as f64);
        VelocityError {
            episodes,
            steps: self.n,
            rmse: self.sq.map(|s| (s / n).sqrt()),
            bias: self.sum.map(|s| s / n),
            rms_truth: self.truth_sq.map(|s| (s / n).sqrt()),
            rmse_1s_mean: self.window_sq.map(|s| (s / w).sqrt()),
        }
    }
}
