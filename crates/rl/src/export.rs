//! Policy export: the actor alone, with observation normalisation and metadata, for evaluation
//! and deployment. A safetensors file holding `actor.*` tensors (per layer, `[out, in]`
//! weights), optional `obs_norm.*`, and a `policy` metadata entry with [`PolicyMeta`] as JSON.

use crate::checkpoint::{read_file, Checkpoint, CheckpointError, TensorReader, TensorWriter};
use crate::history::{FrameStack, HistoryConfig};
use crate::nets::ActorArch;
use crate::normalize::RunningNorm;
use crate::offpolicy::Policy;
use hexapod_nn::tanh_gaussian::mean_action_row;
use hexapod_nn::{Activation, NetCache, Network};
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Format tag of exported policies.
pub const POLICY_FORMAT: &str = "hexapod-policy/1";

/// How the actor output becomes an action in `[-1, 1]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PolicyHead {
    /// SAC: output `[μ ‖ h]` (2A), action `tanh μ`.
    TanhGaussian,
    /// TD3: output A with tanh activation, action = output.
    Tanh,
    /// PPO: output μ (A), action `clip(μ, −1, 1)`.
    Gaussian,
}

/// Metadata stored with an exported policy.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolicyMeta {
    /// [`POLICY_FORMAT`].
    pub format: String,
    /// Algorithm that trained it (`sac`, `td3`, `ppo`).
    pub algo: String,
    /// Output head.
    pub head: PolicyHead,
    /// Observation width.
    pub obs_dim: usize,
    /// Action width.
    pub act_dim: usize,
    /// Actor architecture.
    pub actor: ActorArch,
    /// Whether `obs_norm.*` tensors are present and applied.
    pub obs_norm: bool,
    /// Action mapping and anything else the environment adapter records (joint order, scales).
    pub extra: serde_json::Value,
    /// The window of past frames the actor's rows end with (`crate::history`); the policy then
    /// takes one frame per call and keeps the window itself. Default none (memoryless).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub history: Option<HistoryConfig>,
}

impl PolicyHead {
    fn out_dim(self, act_dim: usize) -> usize {
        if self == Self::TanhGaussian {
            2 * act_dim
        } else {
            act_dim
        }
    }

    fn activation(self) -> Activation {
        if self == Self::Tanh {
            Activation::Tanh
        } else {
            Activation::Identity
        }
    }
}

/// Writes the policy file atomically.
pub fn export_policy(
    path: &Path,
    meta: &PolicyMeta,
    actor: &Network,
    norm: Option<&RunningNorm>,
) -> Result<(), CheckpointError> {
    let mut w = TensorWriter::default();
    w.network("actor", actor);
    if let Some(n) = norm {
        n.save(&mut w);
    }
    let json = serde_json::to_string(meta).map_err(|e| CheckpointError::Metadata(e.to_string()))?;
    w.metadata.insert("policy".into(), json);
    w.write_atomic(path)
}

/// Builds an actor's metadata and writes it: the one export path of every algorithm.
#[allow(clippy::too_many_arguments)]
pub fn export_actor(
    path: &Path,
    algo: &str,
    head: PolicyHead,
    actor: &Network,
    act_dim: usize,
    arch: &ActorArch,
    norm: Option<&RunningNorm>,
    extra: serde_json::Value,
    history: Option<HistoryConfig>,
) -> Result<(), CheckpointError> {
    let meta = PolicyMeta {
        history,
        format: POLICY_FORMAT.into(),
        algo: algo.into(),
        head,
        obs_dim: actor.in_dim(),
        act_dim,
        actor: arch.clone(),
        obs_norm: norm.is_some(),
        extra,
    };
    export_policy(path, &meta, actor, norm)
}

/// A loaded policy, ready to act.
#[derive(Debug)]
pub struct ExportedPolicy {
    /// Metadata.
    pub meta: PolicyMeta,
    /// Actor.
    pub actor: Network,
    /// Observation statistics, if any.
    pub norm: Option<RunningNorm>,
    cache: NetCache,
    buf: Vec<f32>,
    /// One window per row of the last call (with `meta.history`).
    stacks: Vec<FrameStack>,
    rows: Vec<f32>,
}

impl ExportedPolicy {
    /// Loads and validates a policy file; refuses one without a checksum or whose checksum
    /// does not match, naming the file.
    pub fn load(path: &Path) -> Result<Self, CheckpointError> {
        Self::from_bytes(&read_file(path)?).map_err(|e| e.in_file(path))
    }

    /// Validates and builds a policy from a file's bytes (see [`Self::load`]).
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, CheckpointError> {
        let r = TensorReader::new(bytes)?;
        if !r.is_sealed() {
            return Err(CheckpointError::Unsealed);
        }
        let json = r
            .metadata()
            .get("policy")
            .ok_or_else(|| CheckpointError::Metadata("no `policy` entry".into()))?;
        let meta: PolicyMeta =
            serde_json::from_str(json).map_err(|e| CheckpointError::Metadata(e.to_string()))?;
        if meta.format != POLICY_FORMAT {
            return Err(CheckpointError::Metadata(format!(
                "format `{}`, expected `{POLICY_FORMAT}`",
                meta.format
            )));
        }
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
        let out = meta.head.out_dim(meta.act_dim);
        let mut actor = meta
            .actor
            .build(meta.obs_dim, out, meta.head.activation(), &mut rng)
            .map_err(|e| CheckpointError::Metadata(e.to_string()))?;
        r.network("actor", &mut actor)?;
        let norm = if meta.obs_norm {
            let mut n = RunningNorm::new(meta.obs_dim, 10.0);
            n.load(&r)?;
            Some(n)
        } else {
            None
        };
        if let Some(h) = &meta.history {
            let frame = meta.obs_dim.saturating_sub(h.width());
            h.validate(frame).map_err(CheckpointError::Metadata)?;
        }
        Ok(Self { cache: actor.cache(1), buf: Vec::new(), actor, norm, meta, stacks: vec![], rows: vec![] })
    }

    /// Width of the observation one call takes per row: a frame for a history policy, the
    /// actor's full input otherwise.
    pub fn frame_dim(&self) -> usize {
        self.meta.obs_dim - self.meta.history.as_ref().map_or(0, HistoryConfig::width)
    }

    /// Deterministic actions for `n` full actor rows (`[frame ‖ window]` for a history policy),
    /// bypassing the policy's own memory: what training stored.
    pub fn act_rows(&mut self, rows: &[f32], n: usize, out: &mut [f32]) {
        let (d, a) = (self.meta.obs_dim, self.meta.act_dim);
        if self.cache.batch() < n {
            self.cache = self.actor.cache(n);
        }
        self.buf.resize(n * d, 0.0);
        match &self.norm {
            Some(norm) => norm.apply(rows, n, &mut self.buf),
            None => self.buf.copy_from_slice(&rows[..n * d]),
        }
        let y = self.actor.forward(&self.buf, n, &mut self.cache);
        let w = self.meta.head.out_dim(a);
        for i in 0..n {
            let (row, o) = (&y[i * w..(i + 1) * w], &mut out[i * a..(i + 1) * a]);
            match self.meta.head {
                PolicyHead::TanhGaussian => mean_action_row(row, o),
                PolicyHead::Tanh => o.copy_from_slice(row),
                PolicyHead::Gaussian => o.iter_mut().zip(row).for_each(|(o, m)| *o = m.clamp(-1.0, 1.0)),
            }
        }
    }
}

impl Policy for ExportedPolicy {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        let Some(h) = self.meta.history.clone() else { return self.act_rows(obs, n, out) };
        let (frame, row) = (self.frame_dim(), self.meta.obs_dim);
        if self.stacks.len() < n {
            self.stacks.resize(n, FrameStack::new(h));
        }
        let mut rows = std::mem::take(&mut self.rows);
        rows.resize(n * row, 0.0);
        for (i, s) in self.stacks.iter_mut().take(n).enumerate() {
            s.push_row(&obs[i * frame..(i + 1) * frame], &mut rows[i * row..(i + 1) * row]);
        }
        self.act_rows(&rows, n, out);
        self.rows = rows;
    }

    fn reset_memory(&mut self) {
        self.stacks.iter_mut().for_each(FrameStack::reset);
    }
}
