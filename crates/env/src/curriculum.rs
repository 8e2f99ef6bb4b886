//! One policy for every terrain: each training episode draws its task — and so its terrain
//! generator — from fixed weights, from the episode's seed. With every weight at zero (the
//! default) the env runs its configured `task` alone and draws nothing, so configs without a
//! curriculum keep their episode streams.

use rand::Rng;
use serde::{Deserialize, Serialize};

use crate::task::TaskKind;

/// Relative weights of the tasks a training episode is drawn from [-].
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Curriculum {
    /// Bare perlin ground (the walk task). Default 0.
    pub walk: f64,
    /// A pit on perlin ground. Default 0.
    #[serde(rename = "avoid-pit")]
    pub avoid_pit: f64,
    /// An impassable hill on perlin ground. Default 0.
    #[serde(rename = "avoid-slope")]
    pub avoid_slope: f64,
    /// A course of 2–3 pits and hills (the mixed task). Default 0.
    pub mixed: f64,
}

impl Curriculum {
    fn weights(&self) -> [(TaskKind, f64); 4] {
        [
            (TaskKind::Walk, self.walk),
            (TaskKind::AvoidPit, self.avoid_pit),
            (TaskKind::AvoidSlope, self.avoid_slope),
            (TaskKind::Mixed, self.mixed),
        ]
    }

    /// Whether any weight is set.
    pub fn active(&self) -> bool {
        self.weights().iter().any(|(_, w)| *w > 0.0)
    }

    /// Every weight finite and ≥ 0; the error names the field.
    pub fn validate(&self) -> Result<(), crate::EnvError> {
        for (task, w) in self.weights() {
            if !(w.is_finite() && w >= 0.0) {
                let field = match task {
                    TaskKind::Walk => "curriculum.walk",
                    TaskKind::AvoidPit => "curriculum.avoid-pit",
                    TaskKind::AvoidSlope => "curriculum.avoid-slope",
                    TaskKind::Mixed => "curriculum.mixed",
                };
                return Err(crate::EnvError::Config { field, value: w, lo: 0.0, hi: f64::INFINITY });
            }
        }
        Ok(())
    }

    /// Draw a task by weight (only call when [`Self::active`]).
    pub fn draw(&self, rng: &mut impl Rng) -> TaskKind {
        let ws = self.weights();
        let total: f64 = ws.iter().map(|(_, w)| w).sum();
        let mut u = rng.gen::<f64>() * total;
        for (task, w) in ws {
            if u < w {
                return task;
            }
            u -= w;
        }
        ws.iter().rev().find(|(_, w)| *w > 0.0).map_or(TaskKind::Walk, |(t, _)| *t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn draws_follow_the_weights() {
        let c = Curriculum { walk: 1.0, avoid_pit: 2.0, ..Default::default() };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut n = [0usize; 3];
        for _ in 0..3000 {
            match c.draw(&mut rng) {
                TaskKind::Walk => n[0] += 1,
                TaskKind::AvoidPit => n[1] += 1,
                _ => n[2] += 1,
            }
        }
        assert_eq!(n[2], 0, "a zero weight is never drawn");
        let frac = n[1] as f64 / 3000.0;
        assert!((frac - 2.0 / 3.0).abs() < 0.03, "pit fraction {frac}");
    }

    #[test]
    fn default_is_inactive_and_negative_weight_is_refused() {
        assert!(!Curriculum::default().active());
        let bad = Curriculum { avoid_slope: -1.0, ..Default::default() };
        let e = bad.validate().expect_err("negative").to_string();
        assert!(e.contains("curriculum.avoid-slope"), "{e}");
    }
}
