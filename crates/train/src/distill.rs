//! `algo = "dagger"`: the blind actor distilled from a privileged teacher (Lee et al. 2020's
//! teacher–student recipe). The teacher is an exported policy whose actor reads the env's whole
//! frame (privileged slices included) without a window; the student is the `blind` actor.
//! With `dagger.near_teacher` a blind policy labels the states near an obstacle
//! (`crate::teacher`).

use std::path::{Path, PathBuf};

use hexapod_env::config::ObsConfig;
use hexapod_rl::{Dagger, DaggerConfig, DaggerTrainer, ExportedPolicy, HistoryConfig};

use crate::adapter::RlEnv;
use crate::blind::BlindActor;
use crate::config::TrainConfig;
use crate::teacher::{ObstacleCols, Teacher};
use crate::TrainError;

/// The student, its loop and the teacher.
pub type Parts = (Box<Dagger>, Box<DaggerTrainer>, Box<Teacher>);

fn refused_as(key: &str, path: &Path, reason: String) -> TrainError {
    TrainError::Config { path: path.to_path_buf(), reason: format!("{key}: {reason}") }
}

/// Why `policy` does not map `width` observations to `env`'s actions on `env`'s frame under
/// `obs` (`None` if it does).
fn misfit(
    policy: &ExportedPolicy,
    width: usize,
    env: &RlEnv,
    obs: &ObsConfig,
) -> Result<Option<String>, TrainError> {
    let act = env.inner().act_dim();
    if policy.meta.obs_dim != width || policy.meta.act_dim != act {
        let (o, a) = (policy.meta.obs_dim, policy.meta.act_dim);
        return Ok(Some(format!("it maps {o} observations to {a} actions, this run has {width} and {act}")));
    }
    Ok(crate::frame_check::same_frame(&policy.meta, env, obs)?.err())
}

/// Loads `path` and checks that it acts on `env`'s frame: no window, the same layout and
/// `[env.obs]` (`obs`, this run's) as it was trained on, the same action width. Errors name the
/// file and `dagger.teacher`.
pub fn load_teacher(path: &Path, env: &RlEnv, obs: &ObsConfig) -> Result<ExportedPolicy, TrainError> {
    load_frame_policy("dagger.teacher", path, env, obs)
}

/// [`load_teacher`]'s checks for any policy that reads the frame alone; errors name the file
/// and `key`.
pub fn load_frame_policy(
    key: &str,
    path: &Path,
    env: &RlEnv,
    obs: &ObsConfig,
) -> Result<ExportedPolicy, TrainError> {
    let policy = ExportedPolicy::load(path)?;
    if policy.meta.history.is_some() {
        return Err(refused_as(
            key,
            path,
            "it keeps a window of past frames; it must read the frame alone".into(),
        ));
    }
    match misfit(&policy, env.inner().obs_dim(), env, obs)? {
        Some(why) => Err(refused_as(key, path, why)),
        None => Ok(policy),
    }
}

/// Loads the blind teacher `path` and checks that it reads the student's rows: the same
/// window (`history`), width, frame and `[env.obs]`, an env whose frame has the obstacle slice
/// the split is made on. Errors name the file and `dagger.near_teacher`.
pub fn load_near_teacher(
    path: &Path,
    env: &RlEnv,
    obs: &ObsConfig,
    history: Option<&HistoryConfig>,
) -> Result<(ExportedPolicy, ObstacleCols), TrainError> {
    use hexapod_rl::VecEnv as _;
    let no = |why: String| refused_as("dagger.near_teacher", path, why);
    let policy = ExportedPolicy::load(path)?;
    if policy.meta.history.as_ref() != history {
        return Err(no("it keeps another window of past frames than the student's".into()));
    }
    if let Some(why) = misfit(&policy, env.obs_dim(), env, obs)? {
        return Err(no(why));
    }
    let Some(cols) = ObstacleCols::of(env.inner().first().layout()) else {
        return Err(no("the split needs the frame's obstacle slice: set `env.obs.privileged`".into()));
    };
    Ok((policy, cols))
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
    let far = load_teacher(path, env, &cfg.env.obs)?;
    let teacher = match &cfg.dagger.near_teacher {
        None => Teacher::single(far),
        Some(p) => {
            let (near, cols) = load_near_teacher(p, env, &cfg.env.obs, b.history.as_ref())?;
            Teacher::split(far, near, cols, cfg.dagger.near_m as f32)
                .with_unlabelled_to(cfg.dagger.unlabelled_to_m as f32)
        }
    };
    let dc = DaggerConfig { seed, ..cfg.dagger.clone() };
    let (o, a) = (env.obs_dim(), env.act_dim());
    let student = Dagger::new(dc.clone(), b.arch.clone(), b.history.clone(), o, a, cfg.learner_threads)?;
    let trainer = DaggerTrainer::new(dc, env, teacher.row_width(), seed)?;
    Ok((Box::new(student), Box::new(trainer), Box::new(teacher)))
}
