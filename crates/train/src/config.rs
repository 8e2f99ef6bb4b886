//! A training run's configuration: one TOML file per experiment in `configs/`, parsed with
//! `deny_unknown_fields`, written back resolved (`config.toml`) into the run folder.

use std::path::Path;

use hexapod_env::EnvConfig;
use hexapod_rl::{DaggerConfig, PpoConfig, SacConfig, Td3Config};
use serde::{Deserialize, Serialize};

use crate::TrainError;

/// The learning algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Algo {
    /// Soft Actor-Critic (paper Algorithm 1).
    Sac,
    /// Twin Delayed DDPG.
    Td3,
    /// Proximal Policy Optimisation.
    Ppo,
    /// DAgger: a blind student distilled from a privileged teacher's policy (`[dagger]`).
    Dagger,
}

impl Algo {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Algo::Sac => "sac",
            Algo::Td3 => "td3",
            Algo::Ppo => "ppo",
            Algo::Dagger => "dagger",
        }
    }
}

/// Which actor network SAC/TD3 use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ActorChoice {
    /// The paper's two-micro-network actor (Fig. 7), split on the env's observation layout.
    Paper,
    /// The algorithm config's own `actor` (e.g. the public code's plain [256, 256] MLP).
    Config,
    /// The blind actor of `blind` (sensed slices only, a history encoder), with critics over
    /// the whole frame (SAC only).
    Blind,
}

/// A trained actor SAC or the DAgger student starts from (`crate::init_actor`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitActor {
    /// The policy file: a tanh-Gaussian actor of this run's architecture and window, trained
    /// on this run's observation layout and `[env.obs]`.
    pub policy: std::path::PathBuf,
    /// Log-std (of the pre-tanh Gaussian, per action dimension) the exploration restarts from,
    /// in (−5, 2); none keeps the policy's own. SAC only: the DAgger student acts by its mean.
    /// Default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub log_std: Option<f32>,
}

/// Everything that defines a training run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrainConfig {
    /// Algorithm. Default sac.
    pub algo: Algo,
    /// Seed of everything random in the run. Default 1.
    pub seed: u64,
    /// Environment transitions to train for. Default 1 000 000.
    pub total_steps: u64,
    /// Parallel environments. Default 1 (the paper's single environment).
    pub num_envs: usize,
    /// Threads stepping the environments. Default 1.
    pub env_threads: usize,
    /// Threads of the learner's matrix products. Default 2.
    pub learner_threads: usize,
    /// Actor network for SAC/TD3. Default paper.
    pub actor: ActorChoice,
    /// The blind actor's inputs and history (used with `actor = "blind"`).
    pub blind: crate::blind::BlindActorConfig,
    /// Checkpoint every this many env steps. Default 20 000.
    pub checkpoint_every: u64,
    /// Keep the replay buffer in checkpoints (exact resume; large files). Default true.
    pub checkpoint_replay: bool,
    /// Keep every checkpoint's policy as `checkpoints/policy_<env steps>.safetensors` in the run
    /// folder (`crate::kept`). Default false.
    pub keep_checkpoint_policies: bool,
    /// At each checkpoint, average the weights of the latest this many kept policies into
    /// `policy_avg.safetensors` and `checkpoints/policy_avg_<env steps>.safetensors`, once that
    /// many exist [checkpoints]. 0 or 1: off. Needs `keep_checkpoint_policies`. Default 0.
    pub policy_average: usize,
    /// Evaluate the deterministic policy every this many env steps (0 = never). Default 20 000.
    pub eval_every: u64,
    /// Episodes per evaluation. Default 5.
    pub eval_episodes: usize,
    /// Base of the held-out evaluation seeds; training episodes use seeds derived from `seed`,
    /// which never equal these. Default 1 000 000 000.
    pub eval_seed: u64,
    /// Start the agent (networks, optimiser state, temperature) from the checkpoint of this run
    /// folder — e.g. an avoid task from a walk run; counters and replay start empty. Default none.
    pub init_from: Option<std::path::PathBuf>,
    /// Start SAC's actor from a policy file (`[init_actor]`; e.g. a DAgger student, to go on
    /// under the reward with its own observations; critics, α and counters start fresh), or the
    /// DAgger student (e.g. from a blind SAC policy). Default none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub init_actor: Option<InitActor>,
    /// The environment.
    pub env: EnvConfig,
    /// SAC settings (used when algo = sac).
    pub sac: SacConfig,
    /// TD3 settings (used when algo = td3).
    pub td3: Td3Config,
    /// PPO settings (used when algo = ppo).
    pub ppo: PpoConfig,
    /// DAgger settings (used when algo = dagger; the student is the `blind` actor).
    pub dagger: DaggerConfig,
    /// Guided exploration near obstacles (used when algo = sac; `crate::guide`). Default: no
    /// guide.
    pub guide: crate::guide::GuideConfig,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            algo: Algo::Sac,
            seed: 1,
            total_steps: 1_000_000,
            num_envs: 1,
            env_threads: 1,
            learner_threads: 2,
            actor: ActorChoice::Paper,
            blind: crate::blind::BlindActorConfig::default(),
            checkpoint_every: 20_000,
            checkpoint_replay: true,
            keep_checkpoint_policies: false,
            policy_average: 0,
            eval_every: 20_000,
            eval_episodes: 5,
            eval_seed: 1_000_000_000,
            init_from: None,
            init_actor: None,
            env: EnvConfig::default(),
            sac: SacConfig::default(),
            td3: Td3Config::default(),
            ppo: PpoConfig::default(),
            dagger: DaggerConfig::default(),
            guide: crate::guide::GuideConfig::default(),
        }
    }
}

impl TrainConfig {
    /// Parse TOML text (`origin` names the file in errors).
    pub fn from_toml(text: &str, origin: &Path) -> Result<Self, TrainError> {
        let cfg: Self = toml::from_str(text)
            .map_err(|e| TrainError::Config { path: origin.to_path_buf(), reason: e.to_string() })?;
        cfg.validate().map_err(|reason| TrainError::Config { path: origin.to_path_buf(), reason })?;
        Ok(cfg)
    }

    /// Read and parse a config file.
    pub fn load(path: &Path) -> Result<Self, TrainError> {
        let text = std::fs::read_to_string(path).map_err(|e| TrainError::io(path, e))?;
        Self::from_toml(&text, path)
    }

    /// Check ranges; the message names the key.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("total_steps", self.total_steps),
            ("num_envs", self.num_envs as u64),
            ("env_threads", self.env_threads as u64),
            ("learner_threads", self.learner_threads as u64),
            ("checkpoint_every", self.checkpoint_every),
        ];
        for (key, v) in positive {
            if v == 0 {
                return Err(format!("`{key}` must be positive"));
            }
        }
        if self.init_actor.is_some()
            && (!matches!(self.algo, Algo::Sac | Algo::Dagger) || self.init_from.is_some())
        {
            return Err("`init_actor` starts the actor from a policy: it needs `algo = \"sac\"` or \
                        `\"dagger\"` and no `init_from`"
                .into());
        }
        if self.actor == ActorChoice::Blind && !matches!(self.algo, Algo::Sac | Algo::Dagger) {
            return Err("`actor = \"blind\"` needs `algo = \"sac\"` or `\"dagger\"`".into());
        }
        if self.algo == Algo::Dagger {
            if self.actor != ActorChoice::Blind {
                return Err(
                    "`algo = \"dagger\"` distils into the blind actor: set `actor = \"blind\"`".into()
                );
            }
            if self.dagger.teacher.is_none() {
                return Err("`algo = \"dagger\"` needs `dagger.teacher`, the teacher's policy file".into());
            }
        }
        self.guide.validate()?;
        if (self.guide.policy.is_some() || self.guide.teacher.is_some()) && self.algo != Algo::Sac {
            return Err(
                "`guide.policy` and `guide.teacher` steer SAC's exploration: they need `algo = \"sac\"`"
                    .into(),
            );
        }
        let average = crate::staged::Handover::Average;
        if self.guide.teacher.as_ref().is_some_and(|t| t.handover == average) && self.policy_average < 2 {
            return Err(
                "`guide.teacher.handover = \"average\"` hands over the teacher's policy_avg.safetensors: set `policy_average` ≥ 2"
                    .into(),
            );
        }
        if self.policy_average >= 2 && !self.keep_checkpoint_policies {
            return Err("`policy_average` averages the kept checkpoint policies: set `keep_checkpoint_policies = true`".into());
        }
        if self.eval_every > 0 && self.eval_episodes == 0 {
            return Err("`eval_episodes` must be positive when `eval_every` > 0".into());
        }
        self.env.validate().map_err(|e| format!("env: {e}"))
    }

    /// The resolved config as TOML.
    pub fn to_toml(&self) -> Result<String, TrainError> {
        toml::to_string_pretty(self).map_err(|e| TrainError::Serialize(e.to_string()))
    }
}
