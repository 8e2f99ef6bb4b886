//! The blind actor (`actor = "blind"`): it reads only what a real JetHexa senses at run time —
//! IMU orientation and gyro, joint encoders, its own past actions, the command and the gait's
//! clock — plus a window of those readings through a temporal convolution, while the critics
//! read the whole frame, privileged slices included (asymmetric actor–critic).

use std::ops::Range;

use hexapod_env::obs::ObsLayout;
use hexapod_rl::{ActorArch, BranchConfig, ConvConfig, HistoryConfig};
use serde::{Deserialize, Serialize};

/// Slices no blind actor may read: the simulator's knowledge, the paper code's world position,
/// the velocimeter the robot does not have, and the scripted reflex's state.
pub const NOT_SENSED: [&str; 6] = ["position", "lin_vel", "reflex", "contacts", "terrain_scan", "obstacle"];

/// The blind actor's inputs and memory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BlindActorConfig {
    /// Slices of the current frame for the torso branch. Default orientation, ang_vel, command.
    pub torso: Vec<String>,
    /// Slices of the current frame for the legs branch. Default joint_pos, joint_vel,
    /// prev_action, gait_phase.
    pub legs: Vec<String>,
    /// Hidden width of each of the two frame branches. Default 128 (the paper's Fig. 7).
    pub branch_width: usize,
    /// Trunk hidden widths after the concatenation. Default [256] (Fig. 7).
    pub trunk: Vec<usize>,
    /// The history encoder.
    pub history: HistorySpec,
    /// What the twin critics read. Default `frame`.
    pub critic: CriticInputs,
}

/// The critics' inputs: the asymmetric recipe or its symmetric ablation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CriticInputs {
    /// The whole current frame: privileged slices and `lin_vel` included (asymmetric, DreamWaQ).
    #[default]
    Frame,
    /// Only the current-frame slices the actor reads (`torso` and `legs`): a symmetric critic
    /// that knows no more than the robot senses now (it does not read the window).
    Sensed,
}

/// The window of past frames and its temporal convolution.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HistorySpec {
    /// Read a history at all (false: a memoryless blind actor, the ablation). Default true.
    pub enabled: bool,
    /// Slices each remembered frame keeps. Default orientation, ang_vel, joint_pos, prev_action.
    pub slices: Vec<String>,
    /// Frames in the window [-]. Default 25.
    pub frames: usize,
    /// Control steps between remembered frames [-]. Default 2: 25 frames span 0.98 s at 50 Hz,
    /// inside the 0.5–2 s that blind controllers remember (Lee et al. 2020, RMA).
    pub stride: usize,
    /// Convolution kernel [frames]. Default 5 (0.2 s).
    pub kernel: usize,
    /// Convolution stride [frames]. Default 2.
    pub conv_stride: usize,
    /// Convolution filters. Default 32.
    pub filters: usize,
    /// Hidden widths after the convolution. Default [64].
    pub widths: Vec<usize>,
}

impl Default for BlindActorConfig {
    fn default() -> Self {
        let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect();
        Self {
            torso: s(&["orientation", "ang_vel", "command"]),
            legs: s(&["joint_pos", "joint_vel", "prev_action", "gait_phase"]),
            branch_width: 128,
            trunk: vec![256],
            history: HistorySpec::default(),
            critic: CriticInputs::Frame,
        }
    }
}

impl Default for HistorySpec {
    fn default() -> Self {
        Self {
            enabled: true,
            slices: ["orientation", "ang_vel", "joint_pos", "prev_action"].map(String::from).to_vec(),
            frames: 25,
            stride: 2,
            kernel: 5,
            conv_stride: 2,
            filters: 32,
            widths: vec![64],
        }
    }
}

/// What a blind actor resolves to on an env layout.
#[derive(Debug, Clone)]
pub struct BlindActor {
    /// The actor over `[frame ‖ window]` rows.
    pub arch: ActorArch,
    /// The window, if any.
    pub history: Option<HistoryConfig>,
    /// The frame columns the critics read (`BlindActorConfig::critic`).
    pub critic_cols: Vec<Range<usize>>,
    /// Names of the slices the actor reads (frame and window), for `actor_inputs`.
    pub inputs: Vec<String>,
}

fn cols_of(layout: &ObsLayout, key: &str, names: &[String]) -> Result<Vec<Range<usize>>, String> {
    names
        .iter()
        .map(|n| {
            if NOT_SENSED.contains(&n.as_str()) {
                return Err(format!("blind.{key}: `{n}` is not sensed by the robot; a blind actor may not read it"));
            }
            layout.get(n).map(|s| s.range.clone()).ok_or_else(|| {
                format!("blind.{key}: the observation has no slice `{n}` (enable it under env.obs or env.gait_prior)")
            })
        })
        .collect()
}

impl BlindActorConfig {
    /// Resolve the slice names on `layout`; errors name the key and the slice.
    pub fn resolve(&self, layout: &ObsLayout) -> Result<BlindActor, String> {
        let torso = cols_of(layout, "torso", &self.torso)?;
        let legs = cols_of(layout, "legs", &self.legs)?;
        let frame = 0..layout.dim;
        let critic_cols = match self.critic {
            // One column range (a list, like a branch's columns).
            CriticInputs::Frame => vec![frame],
            CriticInputs::Sensed => torso.iter().chain(&legs).cloned().collect(),
        };
        let w = self.branch_width;
        let mut branches = vec![
            BranchConfig { cols: torso, widths: vec![w], conv: None },
            BranchConfig { cols: legs, widths: vec![w], conv: None },
        ];
        let mut inputs: Vec<String> = self.torso.iter().chain(&self.legs).cloned().collect();
        let h = &self.history;
        let history = if h.enabled {
            let cfg = HistoryConfig {
                cols: cols_of(layout, "history.slices", &h.slices)?,
                frames: h.frames,
                stride: h.stride,
            };
            cfg.validate(layout.dim)?;
            let conv = ConvConfig {
                frames: h.frames,
                channels: cfg.channels(),
                kernel: h.kernel,
                stride: h.conv_stride,
                filters: h.filters,
            };
            let window = layout.dim..layout.dim + cfg.width();
            branches.push(BranchConfig { cols: vec![window], widths: h.widths.clone(), conv: Some(conv) });
            inputs.extend(h.slices.iter().map(|s| format!("history/{s}")));
            Some(cfg)
        } else {
            None
        };
        let arch = ActorArch::Split { branches, hidden: self.trunk.clone() };
        Ok(BlindActor { arch, history, critic_cols, inputs })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hexapod_env::config::ObsConfig;

    fn layout() -> ObsLayout {
        let cfg = ObsConfig { prev_action: true, command: true, privileged: true, ..Default::default() };
        ObsLayout::new(&cfg, true, false, 21)
    }

    #[test]
    fn default_blind_actor_reads_no_privileged_column() {
        let l = layout();
        let b = BlindActorConfig::default().resolve(&l).expect("resolves");
        let ActorArch::Split { branches, .. } = &b.arch else { panic!("split") };
        let frame_cols: Vec<usize> =
            branches[..2].iter().flat_map(|b| b.cols.iter().cloned().flatten()).collect();
        for name in NOT_SENSED {
            if let Some(s) = l.get(name) {
                assert!(frame_cols.iter().all(|c| !s.range.contains(c)), "actor reads `{name}`");
            }
        }
        let h = b.history.expect("history on");
        assert!(h.cols.iter().all(|r| r.end <= l.get("contacts").expect("privileged").range.start));
        assert_eq!(branches[2].cols, vec![l.dim..l.dim + h.width()]);
        assert_eq!(b.critic_cols, vec![0..l.dim]);
    }

    #[test]
    fn a_sensed_critic_reads_the_actors_frame_slices_only() {
        let l = layout();
        let cfg = BlindActorConfig { critic: CriticInputs::Sensed, ..Default::default() };
        let b = cfg.resolve(&l).expect("resolves");
        let ActorArch::Split { branches, .. } = &b.arch else { panic!("split") };
        let actor: Vec<_> = branches[..2].iter().flat_map(|b| b.cols.clone()).collect();
        assert_eq!(b.critic_cols, actor);
        let cols: Vec<usize> = b.critic_cols.iter().cloned().flatten().collect();
        for name in NOT_SENSED {
            if let Some(s) = l.get(name) {
                assert!(cols.iter().all(|c| !s.range.contains(c)), "critic reads `{name}`");
            }
        }
    }

    #[test]
    fn a_privileged_or_missing_slice_is_refused_by_name() {
        let cfg = BlindActorConfig { torso: vec!["lin_vel".into()], ..Default::default() };
        let e = cfg.resolve(&layout()).expect_err("velocimeter");
        assert!(e.contains("blind.torso") && e.contains("lin_vel"), "{e}");
        let cfg = BlindActorConfig { legs: vec!["nope".into()], ..Default::default() };
        assert!(cfg.resolve(&layout()).expect_err("missing").contains("`nope`"));
    }
}
