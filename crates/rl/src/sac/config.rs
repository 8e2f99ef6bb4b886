//! SAC hyperparameters.

use crate::nets::{paper_critic_hidden, ActorArch};
use crate::offpolicy::ReplayConfig;
use serde::{Deserialize, Serialize};

/// SAC configuration. Defaults follow Haarnoja et al. 2018 ("Soft Actor-Critic Algorithms and
/// Applications", Table 1: lr 3·10⁻⁴, batch 256, buffer 10⁶, γ 0.99, τ 0.005, target entropy
/// −|A|) with the learning-starts of CleanRL/SB3 MuJoCo runs (10⁴ steps) and the paper's
/// networks (Fig. 7).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SacConfig {
    /// Replay and update schedule.
    pub replay: ReplayConfig,
    /// Adam learning rate λ of actor, critics and temperature (default 3e-4).
    pub lr: f32,
    /// The actor's own Adam learning rate; none (default) → `lr`. A smaller one keeps an actor
    /// that starts trained (`init_actor`) near its start while fresh critics are still rough.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub actor_lr: Option<f32>,
    /// Discount γ (default 0.99).
    pub gamma: f32,
    /// Polyak coefficient τ of the target critics (default 0.005).
    pub tau: f32,
    /// Tune α automatically (eq. 11; default true).
    pub autotune: bool,
    /// Initial (or fixed, if `autotune` is false) temperature α (default 1.0, as SB3/CleanRL).
    pub init_alpha: f32,
    /// Target entropy H₀ \[nats\]; `None` → −|A| (default).
    pub target_entropy: Option<f32>,
    /// Gradient steps at the start in which only the critics learn; the actor and α stay as
    /// they are (default 0). Fresh critics under an actor that starts trained (`init_actor`)
    /// then learn its values before its gradient follows them.
    pub actor_delay: u64,
    /// Weight of a behaviour-cloning pull of the actor's mean action towards the minibatch's
    /// stored actions, relative to the batch's mean |ŷ| (TD3+BC's 1/λ: 0.4 is their λ 2.5;
    /// `update::bc_weight`). Keeps an actor that starts trained near what the critics have
    /// seen. Default 0 (off, the paper's SAC).
    pub bc: f32,
    /// Actor steps over which `bc` falls linearly to 0; 0 keeps it constant. Default 0.
    pub bc_decay: u64,
    /// Actor architecture (default plain `[256, 256]`; the paper's split needs the env layout).
    pub actor: ActorArch,
    /// Critic hidden widths (default `[64, 256, 256]`, paper Fig. 7).
    pub critic_hidden: Vec<usize>,
    /// Observation column ranges `[start, end)` the critics read; `None` (default) → all. An
    /// asymmetric critic reads privileged columns; a history actor's window can stay out.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub critic_cols: Option<Vec<std::ops::Range<usize>>>,
    /// The window of past frames the observation rows end with (`crate::history`), recorded in
    /// the exported policy so that it keeps the window itself. Default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub history: Option<crate::history::HistoryConfig>,
    /// The colour of the exploration noise ε in time (default white, the paper's SAC).
    pub exploration: crate::colored_noise::ExplorationNoise,
    /// Seed of network init, exploration noise and minibatch sampling.
    pub seed: u64,
}

impl Default for SacConfig {
    fn default() -> Self {
        Self {
            replay: ReplayConfig::default(),
            lr: 3e-4,
            actor_lr: None,
            gamma: 0.99,
            tau: 0.005,
            autotune: true,
            init_alpha: 1.0,
            target_entropy: None,
            actor_delay: 0,
            bc: 0.0,
            bc_decay: 0,
            actor: ActorArch::default(),
            critic_hidden: paper_critic_hidden(),
            critic_cols: None,
            history: None,
            exploration: Default::default(),
            seed: 1,
        }
    }
}

impl SacConfig {
    /// Rejects out-of-range values (named in the error).
    pub fn validate(&self) -> Result<(), crate::RlError> {
        self.replay.validate()?;
        self.exploration.validate()?;
        crate::check_range("lr", self.lr.into(), 0.0, 1.0)?;
        crate::check_range("bc", self.bc.into(), 0.0, 1e6)?;
        crate::check_range("actor_lr", self.actor_lr.unwrap_or(self.lr).into(), 0.0, 1.0)?;
        crate::check_range("gamma", self.gamma.into(), 0.0, 1.0)?;
        crate::check_range("tau", self.tau.into(), 0.0, 1.0)?;
        crate::check_range("init_alpha", self.init_alpha.into(), 1e-8, 1e6)
    }
}
