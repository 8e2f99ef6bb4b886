//! The guided recipe as one command. With `[guide.teacher]`, [`train_staged`] first trains the
//! privileged teacher in `<run>/teacher` — the run's own config with the whole-frame actor and
//! the teacher's settings of [`TeacherStage`] — and then the guided SAC run in `<run>`, its
//! `guide.policy` that teacher's final or averaged policy ([`Handover`]). Each stage is an ordinary run folder, so a stopped
//! run goes on with `--resume <run>` from whichever stage it was in, and the two stages give the
//! same bits as the two commands of `docs/blind.md` (`crates/train/tests/staged.rs`).

use std::path::Path;
use std::sync::atomic::AtomicBool;

use hexapod_rl::colored_noise::ExplorationNoise;
use serde::{Deserialize, Serialize};

use crate::config::{ActorChoice, TrainConfig};
use crate::driver::{read_state, refuse_checkpoint, train, RunFiles, RunSummary};
use crate::guide::GuideConfig;
use crate::TrainError;

/// `[guide.teacher]`: train the guide first. The defaults are the teacher command of
/// `docs/blind.md` (EXP-blind-24), whose run `t1` guides EXP-blind-39.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TeacherStage {
    /// Env steps of the teacher's run. Default 200 000.
    pub total_steps: u64,
    /// The teacher run's `learner_threads`. Default 2.
    pub learner_threads: usize,
    /// The teacher run's `sac.replay.overlap_env_step`. Default true.
    pub overlap_env_step: bool,
    /// The teacher run's `sac.replay.mirror`. Default false.
    pub mirror: bool,
    /// The teacher run's `sac.replay.buffer_size` \[transitions\]. Default 300 000.
    pub buffer_size: usize,
    /// The teacher run's `sac.exploration` (`[guide.teacher.exploration]`). Default white
    /// noise, as the teacher command of `docs/blind.md`, whatever colour the guided stage's
    /// `sac.exploration` gives its own acting (EXP-blind-48: pink student, white teacher).
    pub exploration: ExplorationNoise,
    /// Which of the teacher's policies guides the guided stage. Default `"last"`.
    #[serde(skip_serializing_if = "Handover::is_last")]
    pub handover: Handover,
}

/// `guide.teacher.handover`: the teacher stage's policy file that becomes the guide.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Handover {
    /// `policy_last.safetensors`, the policy at the teacher's last env step (the recipe of
    /// EXP-blind-54 to -56).
    #[default]
    Last,
    /// `policy_avg.safetensors`, the mean of the teacher's latest `policy_average` kept
    /// policies (needs `policy_average` ≥ 2). A single snapshot can be a poor one: EXP-blind-57
    /// measured last against average on four teachers.
    Average,
}

impl Handover {
    fn is_last(&self) -> bool {
        *self == Handover::Last
    }

    /// The handed-over file of the teacher run in `teacher`.
    pub fn file(self, teacher: &Path) -> std::path::PathBuf {
        let files = RunFiles::new(teacher);
        match self {
            Handover::Last => files.policy_last,
            Handover::Average => files.policy_avg,
        }
    }
}

impl Default for TeacherStage {
    fn default() -> Self {
        Self {
            total_steps: 200_000,
            learner_threads: 2,
            overlap_env_step: true,
            mirror: false,
            buffer_size: 300_000,
            exploration: ExplorationNoise::default(),
            handover: Handover::Last,
        }
    }
}

impl TeacherStage {
    /// Check ranges; the message names the key.
    pub fn validate(&self) -> Result<(), String> {
        for (key, v) in [
            ("total_steps", self.total_steps),
            ("learner_threads", self.learner_threads as u64),
            ("buffer_size", self.buffer_size as u64),
        ] {
            if v == 0 {
                return Err(format!("`guide.teacher.{key}` must be positive"));
            }
        }
        self.exploration.validate().map_err(|e| format!("`guide.teacher`: {e}"))
    }
}

/// The folder of `run`'s teacher stage.
pub fn teacher_dir(run: &Path) -> std::path::PathBuf {
    run.join("teacher")
}

/// The teacher stage's config: `cfg` with the whole-frame actor, `stage`'s settings (its own
/// exploration noise among them) and no guide.
pub fn teacher_config(cfg: &TrainConfig, stage: &TeacherStage) -> TrainConfig {
    let mut sac = cfg.sac.clone();
    sac.replay.overlap_env_step = stage.overlap_env_step;
    sac.replay.mirror = stage.mirror;
    sac.replay.buffer_size = stage.buffer_size;
    sac.exploration = stage.exploration.clone();
    TrainConfig {
        actor: ActorChoice::Config,
        total_steps: stage.total_steps,
        learner_threads: stage.learner_threads,
        sac,
        guide: GuideConfig::default(),
        ..cfg.clone()
    }
}

/// The guided stage's config: `cfg` guided by the policy of the teacher in `teacher` that
/// `guide.teacher.handover` names (its last without a stage).
pub fn student_config(cfg: &TrainConfig, teacher: &Path) -> TrainConfig {
    let handover = cfg.guide.teacher.as_ref().map(|t| t.handover).unwrap_or_default();
    let guide = GuideConfig { policy: Some(handover.file(teacher)), teacher: None, ..cfg.guide.clone() };
    TrainConfig { guide, ..cfg.clone() }
}

/// Train per `cfg` into `dir` (with `resume`, go on from what is there): the teacher stage
/// first where `cfg` has `[guide.teacher]`, otherwise [`train`] alone. The summary is the last
/// stage's; a stop during the teacher stage returns the teacher's, `stopped` set.
pub fn train_staged(
    cfg: &TrainConfig,
    dir: &Path,
    resume: bool,
    stop: &AtomicBool,
) -> Result<RunSummary, TrainError> {
    let Some(stage) = cfg.guide.teacher.as_ref() else {
        return train(cfg, dir, resume, stop);
    };
    let (files, tdir) = (RunFiles::new(dir), teacher_dir(dir));
    let tfiles = RunFiles::new(&tdir);
    if !resume {
        // Both stages, before the first trains: the guided stage's own check comes too late.
        refuse_checkpoint(&files.checkpoint)?;
        refuse_checkpoint(&tfiles.checkpoint)?;
    }
    std::fs::create_dir_all(dir).map_err(|e| TrainError::io(dir, e))?;
    // Until the guided stage writes its own, `--resume` finds the staged config here.
    hexapod_eval::io::write_atomic(&files.config, cfg.to_toml()?.as_bytes())?;
    let tcfg = teacher_config(cfg, stage);
    let done = tfiles.state.is_file() && read_state(&tfiles.state)?.env_steps >= tcfg.total_steps;
    if !done {
        let summary = train(&tcfg, &tdir, tfiles.checkpoint.is_file(), stop)?;
        if summary.stopped {
            return Ok(summary);
        }
    }
    train(&student_config(cfg, &tdir), dir, false, stop)
}
