//! `algo = "dagger"`: the blind actor distilled from a privileged teacher (Lee et al. 2020's
//! teacher–student recipe). The teacher is an exported policy whose actor reads the env's whole
//! frame (privileged slices included) without a window; the student is the `blind` actor.

use std::path::{Path, PathBuf};

use hexapod_env::config::ObsConfig;
use hexapod_rl::{Dagger, DaggerConfig, DaggerTrainer, ExportedPolicy};

use crate::adapter::RlEnv;
use crate::blind::BlindActor;
use crate::config::TrainConfig;
use crate::TrainError;

/// The student, its loop and the teacher.
pub type Parts = (Box<Dagger>, Box<DaggerTrainer>, Box<ExportedPolicy>);

fn refused(path: &Path, reason: String) -> TrainError {
    TrainError::Config { path: path.to_path_buf(), reason: format!("dagger.teacher: {reason}") }
}

/// Loads `path` and checks that it acts on `env`'s frame: no window, the same layout and
/// `[env.obs]` (`obs`, this run's) as it was trained on, the same action width. Errors name the
/// file and `dagger.teacher`.
pub fn load_teacher(path: &Path, env: &RlEnv, obs: &ObsConfig) -> Result<ExportedPolicy, TrainError> {
    let teacher = ExportedPolicy::load(path)?;
    let (frame, act) = (env.inner().obs_dim(), env.inner().act_dim());
    if teacher.meta.history.is_some() {
        return Err(refused(
            path,
            "the teacher keeps a window of past frames; it must read the frame alone".into(),
        ));
    }
    if teacher.meta.obs_dim != frame || teacher.meta.act_dim != act {
        let (o, a) = (teacher.meta.obs_dim, teacher.meta.act_dim);
        return Err(refused(
            path,
            format!("it maps {o} observations to {a} actions, this env has {frame} and {act}"),
        ));
    }
    crate::frame_check::same_frame(&teacher.meta, env, obs)?.map_err(|why| refused(path, why))?;
    Ok(teacher)
}

/// The DAgger learner of `cfg` on `env` (reset with `seed`), with `blind` as the student.
pub fn build(
    cfg: &TrainConfig,
    env: &mut RlEnv,
    seed: u64,
    blind: Option<&BlindActor>,
) -> Result<Parts, TrainError> {
    use hexapod_rl::VecEnv as _;
    let missing = || TrainError::Config {
        path: PathBuf::from("config"),
        reason: "`algo = \"dagger\"` needs `actor = \"blind\"` and `dagger.teacher`".into(),
    };
    let (Some(b), Some(path)) = (blind, cfg.dagger.teacher.as_ref()) else { return Err(missing()) };
    let teacher = load_teacher(path, env, &cfg.env.obs)?;
    let dc = DaggerConfig { seed, ..cfg.dagger.clone() };
    let (o, a, frame) = (env.obs_dim(), env.act_dim(), env.inner().obs_dim());
    let student = Dagger::new(dc.clone(), b.arch.clone(), b.history.clone(), o, a, cfg.learner_threads)?;
    let trainer = DaggerTrainer::new(dc, env, frame, seed)?;
    Ok((Box::new(student), Box::new(trainer), Box::new(teacher)))
}
