//! Guided exploration for SAC (`[guide]`): when an obstacle's edge comes within `near_m` of the
//! torso, a share of those encounters (falling linearly to 0 over `decay_steps` env steps) is
//! driven by a privileged policy instead of the learner's actor, for as long as the obstacle
//! stays that near. SAC is off-policy, so the guide's transitions teach the critics what a way
//! round is worth from the states where the blind actor stands in front of a pit; the actor's
//! loss is unchanged and the guide never acts once its share is 0. The guide reads the frame
//! alone (as a DAgger teacher: `crate::distill::load_frame_policy`).

use std::path::PathBuf;

use hexapod_rl::{Batch, ExportedPolicy, OffPolicyAgent};
use serde::{Deserialize, Serialize};

use crate::teacher::ObstacleCols;

/// `[guide]`: who steers the exploration near obstacles early in a SAC run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GuideConfig {
    /// The guide's policy file: an exported policy over the env's whole frame (privileged
    /// slices included), no window, e.g. the teacher of `docs/blind.md`. Default none: no guide.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub policy: Option<PathBuf>,
    /// Share of the encounters the guide drives at env step 0 \[0–1\]. Default 0.5.
    pub share: f64,
    /// Env steps over which that share falls linearly to 0. Default 200 000.
    pub decay_steps: u64,
    /// An encounter lasts while the obstacle's edge lies within this distance of the torso
    /// \[m\]; whether the guide drives it is drawn when it begins. Default 0.5.
    pub near_m: f64,
    /// Train the guide first, in `<run>/teacher` (`crate::staged`), instead of naming its file
    /// in `policy`: the recipe in one command. Default none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub teacher: Option<crate::staged::TeacherStage>,
}

impl Default for GuideConfig {
    fn default() -> Self {
        Self { policy: None, share: 0.5, decay_steps: 200_000, near_m: 0.5, teacher: None }
    }
}

impl GuideConfig {
    /// Check ranges; the message names the key.
    pub fn validate(&self) -> Result<(), String> {
        if !(0.0..=1.0).contains(&self.share) {
            return Err(format!("`guide.share` must lie in [0, 1], got {}", self.share));
        }
        if !(self.near_m.is_finite() && self.near_m > 0.0) {
            return Err(format!("`guide.near_m` must be a positive distance in metres, got {}", self.near_m));
        }
        if let Some(t) = &self.teacher {
            if self.policy.is_some() {
                return Err(
                    "`guide.teacher` trains the guide and `guide.policy` names one: give one of them".into(),
                );
            }
            t.validate()?;
        }
        Ok(())
    }

    /// The share of encounters guided at `env_steps` (eq.: `share · max(0, 1 − t / decay)`).
    pub fn share_at(&self, env_steps: u64) -> f64 {
        if self.decay_steps == 0 {
            return 0.0;
        }
        self.share * (1.0 - env_steps as f64 / self.decay_steps as f64).max(0.0)
    }
}

/// A uniform draw in [0, 1) from (seed, env, step), stateless so that a resumed run draws as
/// an uninterrupted one (splitmix64's finaliser).
fn draw(seed: u64, env: usize, env_steps: u64) -> f64 {
    let mut z = seed
        ^ (env as u64).wrapping_mul(0xD1B5_4A32_D192_ED03)
        ^ env_steps.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// The guide of a run and each env's encounter state.
#[derive(Debug)]
pub struct Guide {
    policy: ExportedPolicy,
    cols: ObstacleCols,
    cfg: GuideConfig,
    seed: u64,
    near: Vec<bool>,
    driving: Vec<bool>,
    frames: Vec<f32>,
    acts: Vec<f32>,
    rows: Vec<usize>,
    guided: u64,
}

impl Guide {
    /// `policy` (reading each row's first `policy.meta.obs_dim` columns) guides under `cfg`;
    /// `cols` locate the obstacle slice; draws derive from `seed`.
    pub fn new(policy: ExportedPolicy, cols: ObstacleCols, cfg: GuideConfig, seed: u64) -> Self {
        let (frames, acts, rows) = (vec![], vec![], vec![]);
        Self { policy, cols, cfg, seed, near: vec![], driving: vec![], frames, acts, rows, guided: 0 }
    }

    /// Env steps the guide has driven so far (since this guide was built).
    pub fn guided_steps(&self) -> u64 {
        self.guided
    }

    /// Replaces the rows of `out` (`[n, act_dim]`) whose env is in a guided encounter by the
    /// guide's deterministic action on that row of `obs` (`[n, row]`); `env_steps` is the
    /// count before this step.
    pub fn overwrite(&mut self, obs: &[f32], n: usize, out: &mut [f32], env_steps: u64) {
        let (row, frame, a) = (obs.len() / n.max(1), self.policy.meta.obs_dim, self.policy.meta.act_dim);
        self.near.resize(n, false);
        self.driving.resize(n, false);
        let share = self.cfg.share_at(env_steps);
        self.frames.clear();
        self.rows.clear();
        for i in 0..n {
            let f = &obs[i * row..i * row + frame];
            let near = self.cols.is_near(f, self.cfg.near_m as f32);
            if near && !self.near[i] {
                self.driving[i] = share > 0.0 && draw(self.seed, i, env_steps) < share;
            }
            self.near[i] = near;
            self.driving[i] &= near;
            if self.driving[i] {
                self.frames.extend_from_slice(f);
                self.rows.push(i);
            }
        }
        if self.rows.is_empty() {
            return;
        }
        self.acts.resize(self.rows.len() * a, 0.0);
        self.policy.act_rows(&self.frames, self.rows.len(), &mut self.acts);
        for (k, &i) in self.rows.iter().enumerate() {
            out[i * a..(i + 1) * a].copy_from_slice(&self.acts[k * a..(k + 1) * a]);
        }
        self.guided += self.rows.len() as u64;
    }
}

/// An off-policy agent whose exploration the guide overrides near obstacles; updates and the
/// random generator are the agent's own.
pub struct Guided<'a, A> {
    /// The learner.
    pub agent: &'a mut A,
    /// The guide.
    pub guide: &'a mut Guide,
    /// Env steps taken before the next action.
    pub env_steps: u64,
}

impl<A: OffPolicyAgent> OffPolicyAgent for Guided<'_, A> {
    type Losses = A::Losses;

    fn act_explore(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        self.agent.act_explore(obs, n, out);
        self.guide.overwrite(obs, n, out, self.env_steps);
        self.env_steps += n as u64;
    }

    fn episode_start(&mut self, env: usize, env_steps: u64) {
        self.agent.episode_start(env, env_steps);
    }

    fn update(&mut self, batch: &Batch) -> Self::Losses {
        self.agent.update(batch)
    }

    fn rng(&mut self) -> &mut rand_chacha::ChaCha8Rng {
        self.agent.rng()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_share_falls_linearly_to_zero_and_stays_there() {
        let cfg = GuideConfig { share: 0.5, decay_steps: 200, ..GuideConfig::default() };
        assert_eq!(cfg.share_at(0), 0.5);
        assert!((cfg.share_at(100) - 0.25).abs() < 1e-12);
        assert_eq!(cfg.share_at(200), 0.0);
        assert_eq!(cfg.share_at(10_000), 0.0);
        assert_eq!(GuideConfig { decay_steps: 0, ..cfg }.share_at(0), 0.0);
    }

    #[test]
    fn draws_are_uniform_and_depend_on_env_and_step() {
        let n = 20_000;
        let mean = (0..n).map(|t| draw(7, 0, t)).sum::<f64>() / n as f64;
        assert!((mean - 0.5).abs() < 0.01, "mean {mean}");
        assert!((0..n).all(|t| (0.0..1.0).contains(&draw(7, 3, t))));
        assert_ne!(draw(7, 0, 5), draw(7, 1, 5));
        assert_ne!(draw(7, 0, 5), draw(8, 0, 5));
        assert_eq!(draw(7, 2, 5), draw(7, 2, 5));
    }

    #[test]
    fn out_of_range_settings_are_refused_by_name() {
        let bad = GuideConfig { share: 1.5, ..GuideConfig::default() };
        assert!(bad.validate().expect_err("refused").contains("guide.share"));
        let bad = GuideConfig { near_m: 0.0, ..GuideConfig::default() };
        assert!(bad.validate().expect_err("refused").contains("guide.near_m"));
        let stage = crate::staged::TeacherStage::default();
        let both = GuideConfig {
            policy: Some("t.safetensors".into()),
            teacher: Some(stage.clone()),
            ..GuideConfig::default()
        };
        assert!(both.validate().expect_err("refused").contains("guide.teacher"));
        let bad = crate::staged::TeacherStage { total_steps: 0, ..stage };
        let bad = GuideConfig { teacher: Some(bad), ..GuideConfig::default() };
        assert!(bad.validate().expect_err("refused").contains("guide.teacher.total_steps"));
    }
}
