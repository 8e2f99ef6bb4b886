//! `hexapod export --format onnx`: a policy's actor as an ONNX graph, and optionally the
//! reference data an ONNX runtime is checked against (scripts/onnx_check.py).
//!
//! A history policy's reference is sequences of frames with the indices where its memory
//! starts from zeros (`resets` in `reference.json`): the random part runs through
//! `HistoryPolicy` over the actor's rows, the episode through the evaluator's own
//! `ExportedPolicy`, so an ONNX runtime that feeds `history_out` back as `history` is checked
//! against both.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use hexapod_env::HexapodEnv;
use hexapod_rl::{ExportedPolicy, HistoryPolicy, Policy};
use hexapod_runtime::{load_policy, Controller, Robot};
use hexapod_train::evaluate::{eval_config, eval_episode_seed, run_episode, PolicyController};
use hexapod_train::sim_robot::SimRobot;
use hexapod_train::TrainError;
use rand::{Rng, SeedableRng};

/// Steps between the memory resets of a history policy's random reference: longer than the
/// window, so that each run covers the zero-padded start and the full window.
const RANDOM_EPISODE: usize = 200;

/// Arguments of `hexapod export`.
pub struct ExportArgs {
    /// Policy folder or file.
    pub policy: PathBuf,
    /// Output format (`onnx`).
    pub format: String,
    /// Output model file.
    pub out: PathBuf,
    /// Folder for reference observations and actions.
    pub reference: Option<PathBuf>,
    /// Random observations in the reference.
    pub random: usize,
    /// Seed of the random observations and of the episode's terrain.
    pub seed: u64,
}

fn write_f32(path: &Path, v: &[f32]) -> Result<()> {
    let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}

/// A full-row policy: the actor without the memory its file describes.
struct Rows<'a>(&'a mut ExportedPolicy);

impl Policy for Rows<'_> {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        self.0.act_rows(obs, n, out);
    }
}

/// `n` observations (frames, for a history policy) uniform in [−3, 3] (wider than any
/// normalised input) and the actions of the learner's forward pass for them, one step at a
/// time; a history policy's memory restarts at every index of the returned list.
fn random_reference(policy: &mut ExportedPolicy, n: usize, seed: u64) -> (Vec<f32>, Vec<f32>, Vec<usize>) {
    let (d, a) = (policy.frame_dim(), policy.meta.act_dim);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let obs: Vec<f32> = (0..n * d).map(|_| rng.gen_range(-3.0..3.0)).collect();
    let mut act = vec![0.0; n * a];
    let Some(h) = policy.meta.history.clone() else {
        for i in 0..n {
            policy.act_deterministic(&obs[i * d..(i + 1) * d], 1, &mut act[i * a..(i + 1) * a]);
        }
        return (obs, act, vec![]);
    };
    let mut stepped = HistoryPolicy::new(Rows(policy), h);
    let resets: Vec<usize> = (0..n).step_by(RANDOM_EPISODE).collect();
    for i in 0..n {
        if i % RANDOM_EPISODE == 0 {
            stepped.reset_memory();
        }
        stepped.act_deterministic(&obs[i * d..(i + 1) * d], 1, &mut act[i * a..(i + 1) * a]);
    }
    (obs, act, resets)
}

/// Records what a controller saw and did.
struct Recorder<'a> {
    inner: PolicyController<'a>,
    obs: Vec<f32>,
    act: Vec<f32>,
}

impl hexapod_train::evaluate::Controller for Recorder<'_> {
    fn name(&self) -> String {
        self.inner.name()
    }

    fn act(&mut self, env: &HexapodEnv, obs: &[f32], t: f64, out: &mut [f32]) -> Result<(), TrainError> {
        self.inner.act(env, obs, t, out)?;
        self.obs.extend_from_slice(obs);
        self.act.extend_from_slice(out);
        Ok(())
    }

    fn reset(&mut self) {
        self.inner.reset();
    }
}

/// One evaluation episode as `hexapod eval` runs it (for a history policy, whose ONNX memory is
/// checked against the evaluator's own `ExportedPolicy`): every observation and action.
fn eval_episode(file: &Path, seed: u64) -> Result<(Vec<f32>, Vec<f32>, usize)> {
    let mut policy = ExportedPolicy::load(file)?;
    let cfg = eval_config(&crate::cmd_eval::env_config_of(&policy, file)?);
    let mut env = HexapodEnv::new(cfg)?;
    let inner = PolicyController { policy: &mut policy, name: "policy".into() };
    let mut rec = Recorder { inner, obs: Vec::new(), act: Vec::new() };
    run_episode(&mut env, &mut rec, eval_episode_seed(seed, 0))?;
    let steps = rec.act.len() / env.act_dim();
    Ok((rec.obs, rec.act, steps))
}

/// One evaluation episode in the simulator driven by the runtime (learner's forward pass;
/// steering entries included): every observation and action.
fn episode_reference(file: &Path, seed: u64) -> Result<(Vec<f32>, Vec<f32>, usize)> {
    let policy = ExportedPolicy::load(file)?;
    let cfg = eval_config(&crate::cmd_eval::env_config_of(&policy, file)?);
    let mut env = HexapodEnv::new(cfg)?;
    let mut robot = SimRobot::new(&mut env, eval_episode_seed(seed, 0))?;
    let (exact, servo) = load_policy(file, robot.joint_ranges())?;
    let mut c = Controller::with_actor(exact, servo);
    let (mut obs, mut act, mut steps) = (Vec::new(), Vec::new(), 0);
    while robot.done.is_none() {
        c.step(&mut robot)?;
        let (o, a, _) = c.last();
        obs.extend_from_slice(o);
        act.extend_from_slice(a);
        steps += 1;
    }
    Ok((obs, act, steps))
}

/// Writes the reference data into `dir`; returns its summary.
fn write_reference(
    dir: &Path,
    file: &Path,
    policy: &mut ExportedPolicy,
    a: &ExportArgs,
) -> Result<serde_json::Value> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let (obs, act, random_resets) = random_reference(policy, a.random, a.seed);
    write_f32(&dir.join("random_obs.f32"), &obs)?;
    write_f32(&dir.join("random_act.f32"), &act)?;
    let memory = policy.meta.history.is_some();
    let (obs, act, steps) = match memory {
        true => eval_episode(file, a.seed)?,
        false => episode_reference(file, a.seed)?,
    };
    write_f32(&dir.join("episode_obs.f32"), &obs)?;
    write_f32(&dir.join("episode_act.f32"), &act)?;
    let episode_resets: Vec<usize> = if memory { vec![0] } else { vec![] };
    Ok(serde_json::json!({
        "dir": dir, "random": a.random, "episode_steps": steps,
        "resets": { "random": random_resets, "episode": episode_resets },
    }))
}

/// Runs the export; returns a JSON summary.
pub fn run(a: ExportArgs) -> Result<serde_json::Value> {
    if a.format != "onnx" {
        bail!("--format `{}`: only `onnx` is available", a.format);
    }
    let file = crate::cmd_eval::policy_file(&a.policy)?;
    let bytes = hexapod_onnx::export_onnx(&file, &a.out)?;
    let mut policy = ExportedPolicy::load(&file)?;
    let memory_width = policy.meta.history.as_ref().map_or(0, hexapod_onnx::memory::memory_width);
    let mut summary = serde_json::json!({
        "policy": file, "out": a.out, "bytes": bytes,
        "obs_dim": policy.meta.obs_dim, "act_dim": policy.meta.act_dim,
        "frame_dim": policy.frame_dim(), "memory_width": memory_width,
    });
    if let Some(dir) = &a.reference {
        summary["reference"] = write_reference(dir, &file, &mut policy, &a)?;
        std::fs::write(dir.join("reference.json"), serde_json::to_string_pretty(&summary)?)?;
    }
    Ok(summary)
}
