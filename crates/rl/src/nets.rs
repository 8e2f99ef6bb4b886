//! Network architectures shared by SAC, TD3 and PPO, as serde-configurable specs.
//!
//! The paper's modified actor (Fig. 7): branch A reads `[pose, v_body, ω_body]` → 128 torso
//! features, branch B reads `[θ_joint, ω_joint]` → 128 leg features, the concatenation goes
//! through 256 hidden units to the output (mean and log-std of the 18 actions for SAC). The
//! observation layout belongs to the environment, so the branches take their input columns as
//! lists of index ranges; any extra observation entries can be appended to either branch.

use hexapod_nn::{Activation, ConvSpec, NetError, NetSpec, Network};
use rand::Rng;
use serde::{Deserialize, Serialize};
use std::ops::Range;

/// One actor input branch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BranchConfig {
    /// Observation index ranges `[start, end)` read by this branch, concatenated in order.
    pub cols: Vec<Range<usize>>,
    /// Hidden widths of the branch (paper: `[128]`).
    pub widths: Vec<usize>,
    /// A temporal convolution over the gathered columns (a window of frames) ahead of the
    /// branch's MLP: the history encoder of a blind actor. Default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub conv: Option<ConvConfig>,
}

/// A branch's temporal convolution (`hexapod_nn::conv`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConvConfig {
    /// Frames in the window.
    pub frames: usize,
    /// Channels per frame (the gathered width is frames × channels).
    pub channels: usize,
    /// Kernel length [frames].
    pub kernel: usize,
    /// Stride [frames].
    pub stride: usize,
    /// Filters.
    pub filters: usize,
}

impl ConvConfig {
    fn spec(self) -> ConvSpec {
        let Self { frames, channels, kernel, stride, filters } = self;
        ConvSpec { frames, channels, kernel, stride, filters }
    }
}

/// Actor architecture.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "snake_case")]
pub enum ActorArch {
    /// Plain MLP on the whole observation (the paper's public code: `[256, 256]`).
    Mlp {
        /// Hidden widths.
        hidden: Vec<usize>,
    },
    /// Branched actor (paper Fig. 7).
    Split {
        /// Input branches.
        branches: Vec<BranchConfig>,
        /// Trunk hidden widths after the concatenation (paper: `[256]`).
        hidden: Vec<usize>,
    },
}

impl Default for ActorArch {
    /// `Mlp { hidden: [256, 256] }`: the paper's split needs the environment's layout, see
    /// [`ActorArch::paper`].
    fn default() -> Self {
        Self::Mlp { hidden: vec![256, 256] }
    }
}

impl ActorArch {
    /// The paper's Fig. 7 actor: `torso` columns → 128, `legs` columns → 128, → 256 → head.
    pub fn paper(torso: Vec<Range<usize>>, legs: Vec<Range<usize>>) -> Self {
        Self::Split {
            branches: vec![
                BranchConfig { cols: torso, widths: vec![128], conv: None },
                BranchConfig { cols: legs, widths: vec![128], conv: None },
            ],
            hidden: vec![256],
        }
    }

    /// The engine spec for `obs_dim` inputs and `out` outputs.
    pub fn spec(&self, obs_dim: usize, out: usize) -> NetSpec {
        match self {
            Self::Mlp { hidden } => NetSpec::Plain { inp: obs_dim, hidden: hidden.clone(), out },
            Self::Split { branches, hidden } => NetSpec::Branched {
                inp: obs_dim,
                branches: branches.iter().map(|b| (b.cols.clone(), b.widths.clone())).collect(),
                convs: branches.iter().map(|b| b.conv.map(ConvConfig::spec)).collect(),
                hidden: hidden.clone(),
                out,
            },
        }
    }

    /// Builds the network (ReLU hidden layers, `output` activation).
    pub fn build(
        &self,
        obs_dim: usize,
        out: usize,
        output: Activation,
        rng: &mut impl Rng,
    ) -> Result<Network, NetError> {
        Network::new(&self.spec(obs_dim, out), output, rng)
    }
}

/// The paper's critic hidden widths: `(S, A)` → 64 → 256 → 256 → Q.
pub fn paper_critic_hidden() -> Vec<usize> {
    vec![64, 256, 256]
}
