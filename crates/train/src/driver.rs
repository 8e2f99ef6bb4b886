//! The training driver: chunks of learning between which it logs, checkpoints, evaluates on
//! held-out terrains and keeps the best policy. Stops cleanly (checkpoint first) when the
//! stop flag is raised (Ctrl-C in the CLI).

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use serde::{Deserialize, Serialize};
use serde_json::json;

use hexapod_rl::{HistoryConfig, HistoryPolicy};

use crate::adapter::RlEnv;
use crate::blind::BlindActor;
use crate::config::ActorChoice;
use crate::config::TrainConfig;
use crate::evaluate::{evaluate, PolicyController};
use crate::learner::Learner;
use crate::runlog::RunLog;
use crate::TrainError;

/// Files of a run folder.
pub struct RunFiles {
    /// The run folder.
    pub dir: PathBuf,
    /// Resolved config.
    pub config: PathBuf,
    /// Full checkpoint (safetensors).
    pub checkpoint: PathBuf,
    /// Counters and bookkeeping next to the checkpoint (JSON).
    pub state: PathBuf,
    /// Latest exported policy.
    pub policy_last: PathBuf,
    /// Best exported policy by held-out evaluation.
    pub policy_best: PathBuf,
    /// Eval JSON that qualified the best policy.
    pub eval_best: PathBuf,
    /// Mean of the latest kept checkpoint policies (with `policy_average`).
    pub policy_avg: PathBuf,
}

impl RunFiles {
    /// The files of run folder `dir`.
    pub fn new(dir: &Path) -> Self {
        Self {
            dir: dir.to_path_buf(),
            config: dir.join("config.toml"),
            checkpoint: dir.join("checkpoint.safetensors"),
            state: dir.join("checkpoint.json"),
            policy_last: dir.join("policy_last.safetensors"),
            policy_best: dir.join("policy_best.safetensors"),
            eval_best: dir.join("eval_best.json"),
            policy_avg: dir.join("policy_avg.safetensors"),
        }
    }
}

/// Bookkeeping saved beside each checkpoint, and the run's final summary.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct RunSummary {
    /// Env transitions.
    pub env_steps: u64,
    /// Gradient steps (PPO: iterations).
    pub updates: u64,
    /// Training wall-clock time over the first run and every resumption [s].
    pub wall_s: f64,
    /// Best mean held-out evaluation return.
    pub best_eval_return: Option<f64>,
    /// Env steps at the best evaluation.
    pub best_eval_step: Option<u64>,
    /// Wall-clock time at which a held-out evaluation first met the task's targets (every
    /// episode a success) [s].
    pub first_success_wall_s: Option<f64>,
    /// Env steps at that evaluation.
    pub first_success_step: Option<u64>,
    /// True when the run stopped before `total_steps` (Ctrl-C).
    pub stopped: bool,
    /// Where `wall_s` went, over the first run and every resumption (absent from summaries
    /// written before it was recorded: all zeros then).
    #[serde(default)]
    pub time: TimeSplit,
}

/// Training wall-clock time by part \[s\]. `wall_s` minus their sum is set-up, logging between
/// chunks and the final checkpoint.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TimeSplit {
    /// The off-policy loop (acting, env steps, replay, gradient steps); zeros for PPO.
    pub train_loop: hexapod_rl::LoopTime,
    /// Periodic held-out evaluations \[s\].
    pub eval_s: f64,
    /// Writing checkpoints and policy files \[s\].
    pub checkpoint_s: f64,
}

impl TimeSplit {
    /// These totals plus `since` (eval and checkpoint time of this process) and the loop time
    /// `learner` measured since it was built.
    fn plus(&self, since: &TimeSplit, learner: &Learner) -> TimeSplit {
        let lt = learner.loop_time().unwrap_or_default();
        TimeSplit {
            train_loop: self.train_loop.plus(&lt),
            eval_s: self.eval_s + since.eval_s,
            checkpoint_s: self.checkpoint_s + since.checkpoint_s,
        }
    }
}

/// A fresh start must not overwrite a run: an error naming `checkpoint` if it exists.
pub(crate) fn refuse_checkpoint(checkpoint: &Path) -> Result<(), TrainError> {
    if !checkpoint.exists() {
        return Ok(());
    }
    Err(TrainError::Config {
        path: checkpoint.to_path_buf(),
        reason: "the run folder already holds a checkpoint: pass --resume, or choose another --out".into(),
    })
}

/// The bookkeeping saved beside a run's checkpoint.
pub(crate) fn read_state(path: &Path) -> Result<RunSummary, TrainError> {
    let text = std::fs::read_to_string(path).map_err(|e| TrainError::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| TrainError::Config { path: path.into(), reason: e.to_string() })
}

fn write_json(path: &Path, v: &impl Serialize) -> Result<(), TrainError> {
    let text = serde_json::to_string_pretty(v).map_err(|e| TrainError::Serialize(e.to_string()))?;
    hexapod_eval::io::write_atomic(path, text.as_bytes())?;
    Ok(())
}

/// What the policy file records besides the weights: how to run it.
fn policy_extra(cfg: &TrainConfig, env: &RlEnv, blind: Option<&BlindActor>) -> serde_json::Value {
    let first = env.inner().first();
    let inputs: Vec<String> = match blind {
        Some(b) => b.inputs.clone(),
        None => first.layout().slices.iter().map(|s| s.name.to_string()).collect(),
    };
    json!({
        "env": cfg.env,
        "actor_inputs": inputs,
        "obs_layout": first.layout(),
        "neutral_pose_rad": first.action_map().neutral().to_vec(),
        "control_hz": cfg.env.control_hz,
    })
}

/// Train per `cfg` into `dir`; with `resume`, continue from the checkpoint there.
pub fn train(
    cfg: &TrainConfig,
    dir: &Path,
    resume: bool,
    stop: &AtomicBool,
) -> Result<RunSummary, TrainError> {
    let files = RunFiles::new(dir);
    if let Some(from) = cfg.init_from.as_ref().filter(|_| !resume) {
        let ckpt = RunFiles::new(from).checkpoint;
        if !ckpt.is_file() {
            return Err(TrainError::Config {
                path: ckpt,
                reason: "`init_from` names a run without a checkpoint".into(),
            });
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| TrainError::io(dir, e))?;
    if !resume {
        refuse_checkpoint(&files.checkpoint)?;
    }
    let mut state = if resume { read_state(&files.state)? } else { RunSummary::default() };
    hexapod_eval::io::write_atomic(&files.config, cfg.to_toml()?.as_bytes())?;
    let (mut env, blind) = build_env(cfg, &files.config)?;
    // A resumed run restarts its episodes from seeds it has not used yet.
    let reset_seed = cfg.seed ^ state.env_steps.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    let mut learner = Learner::new(cfg, &mut env, reset_seed, blind.as_ref())?;
    if resume {
        learner.load(&files.checkpoint, cfg.checkpoint_replay)?;
    } else if let Some(from) = &cfg.init_from {
        learner.load_agent(&RunFiles::new(from).checkpoint)?;
    } else if let Some(init) = &cfg.init_actor {
        learner.init_actor(init, &env, &cfg.env.obs)?;
    }
    let mut log = RunLog::open(dir, resume, cfg.total_steps)?;
    log.event(json!({"event": if resume { "resume" } else { "start" }, "env_steps": learner.env_steps()}))?;
    let t0 = Instant::now();
    let wall0 = state.wall_s;
    let time0 = state.time;
    let mut since = TimeSplit::default();
    let extra = policy_extra(cfg, &env, blind.as_ref());
    let history = blind.and_then(|b| b.history);
    let mut next_ckpt = next_multiple(learner.env_steps(), cfg.checkpoint_every);
    let mut next_eval = next_multiple(learner.env_steps(), cfg.eval_every.max(1));
    while learner.env_steps() < cfg.total_steps && !stop.load(Ordering::SeqCst) {
        let target =
            cfg.total_steps.min(next_ckpt).min(if cfg.eval_every > 0 { next_eval } else { u64::MAX });
        let chunk = (target - learner.env_steps()).min(1000);
        let before = (learner.env_steps(), Instant::now());
        let mut on_update = |u: u64, s: Vec<(String, f64)>| log.losses(u, &s);
        // A stop request ends the loop through the flag below.
        let _ = learner.run(&mut env, chunk, &mut on_update, &|| stop.load(Ordering::SeqCst))?;
        let steps = learner.env_steps();
        let rate = (steps - before.0) as f64 / before.1.elapsed().as_secs_f64().max(1e-9);
        log.episodes(steps, &env.drain_finished(), rate)?;
        state.env_steps = steps;
        state.updates = learner.updates();
        state.wall_s = wall0 + t0.elapsed().as_secs_f64();
        if cfg.eval_every > 0 && steps >= next_eval {
            next_eval = next_multiple(steps, cfg.eval_every);
            let t = Instant::now();
            run_eval(cfg, &mut learner, &files, &mut state, &mut log, &extra, history.as_ref())?;
            since.eval_s += t.elapsed().as_secs_f64();
        }
        state.time = time0.plus(&since, &learner);
        if steps >= next_ckpt {
            next_ckpt = next_multiple(steps, cfg.checkpoint_every);
            let t = Instant::now();
            checkpoint(cfg, &learner, &files, &state, &mut log, &extra)?;
            since.checkpoint_s += t.elapsed().as_secs_f64();
            if let Some(g) = learner.guided_steps() {
                log.event(json!({"event": "guide", "env_steps": steps, "guided_steps": g}))?;
            }
        }
    }
    state.stopped = learner.env_steps() < cfg.total_steps;
    state.wall_s = wall0 + t0.elapsed().as_secs_f64();
    state.time = time0.plus(&since, &learner);
    checkpoint(cfg, &learner, &files, &state, &mut log, &extra)?;
    log.finish()?;
    write_json(&dir.join("summary.json"), &state)?;
    Ok(state)
}

/// The training envs of `cfg` and, with `actor = "blind"`, its actor resolved on their layout
/// (the envs then keep its window); errors name `config`.
pub(crate) fn build_env(cfg: &TrainConfig, config: &Path) -> Result<(RlEnv, Option<BlindActor>), TrainError> {
    let mut env = RlEnv::new(&cfg.env, cfg.num_envs, cfg.env_threads)?;
    let blind = match cfg.actor {
        ActorChoice::Blind => Some(
            cfg.blind
                .resolve(env.inner().first().layout())
                .map_err(|reason| TrainError::Config { path: config.into(), reason })?,
        ),
        _ => None,
    };
    if let Some(h) = blind.as_ref().and_then(|b| b.history.clone()) {
        env = env.with_history(h);
    }
    Ok((env, blind))
}

fn next_multiple(x: u64, every: u64) -> u64 {
    (x / every + 1) * every
}

fn checkpoint(
    cfg: &TrainConfig,
    learner: &Learner,
    files: &RunFiles,
    state: &RunSummary,
    log: &mut RunLog,
    extra: &serde_json::Value,
) -> Result<(), TrainError> {
    let meta = vec![
        ("algo".to_string(), cfg.algo.name().to_string()),
        ("env_steps".into(), state.env_steps.to_string()),
    ];
    learner.save(&files.checkpoint, cfg.checkpoint_replay, meta)?;
    write_json(&files.state, state)?;
    learner.export(&files.policy_last, extra.clone())?;
    let mut averaged = Vec::new();
    if cfg.keep_checkpoint_policies {
        let (steps, n) = (state.env_steps, cfg.policy_average);
        averaged = crate::kept::keep(&files.dir, &files.policy_last, steps, n, &files.policy_avg)?;
    }
    log.event(json!({
        "event": "checkpoint", "env_steps": state.env_steps, "wall_s": state.wall_s, "averaged": averaged,
    }))
}

fn run_eval(
    cfg: &TrainConfig,
    learner: &mut Learner,
    files: &RunFiles,
    state: &mut RunSummary,
    log: &mut RunLog,
    extra: &serde_json::Value,
    history: Option<&HistoryConfig>,
) -> Result<(), TrainError> {
    let name = cfg.algo.name().to_string();
    let (file, eps) = match history {
        Some(h) => {
            let mut policy = HistoryPolicy::new(learner.policy(), h.clone());
            evaluate(
                &cfg.env,
                &mut PolicyController { policy: &mut policy, name },
                cfg.eval_seed,
                cfg.eval_episodes,
            )?
        }
        None => {
            let mut ctrl = PolicyController { policy: learner.policy(), name };
            evaluate(&cfg.env, &mut ctrl, cfg.eval_seed, cfg.eval_episodes)?
        }
    };
    let ret = eps.iter().map(|e| e.ret).sum::<f64>() / eps.len().max(1) as f64;
    let success = file.episodes.iter().filter(|m| m.success).count();
    let all_ok = success == file.episodes.len();
    let step = state.env_steps;
    log.eval(step, ret, &file)?;
    if all_ok && state.first_success_wall_s.is_none() {
        state.first_success_wall_s = Some(state.wall_s);
        state.first_success_step = Some(step);
    }
    let best = state.best_eval_return.is_none_or(|b| ret > b);
    if best {
        state.best_eval_return = Some(ret);
        state.best_eval_step = Some(step);
        learner.export(&files.policy_best, extra.clone())?;
        file.write(&files.eval_best)?;
    }
    log.event(json!({
        "event": "eval", "env_steps": step, "wall_s": state.wall_s, "mean_return": ret,
        "successes": success, "episodes": file.episodes.len(), "best": best,
    }))
}
