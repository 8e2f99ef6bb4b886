//! `hexapod export --format onnx`: a policy's actor as an ONNX graph, and optionally the
//! reference data an ONNX runtime is checked against (scripts/onnx_check.py).

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use hexapod_env::HexapodEnv;
use hexapod_rl::{ExportedPolicy, Policy};
use hexapod_runtime::{load_policy, Controller, Robot};
use hexapod_train::evaluate::eval_episode_seed;
use hexapod_train::sim_robot::SimRobot;
use rand::{Rng, SeedableRng};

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

/// `n` observations uniform in [−3, 3] (wider than any normalised input) and the actions of the
/// learner's forward pass for them.
fn random_reference(policy: &mut ExportedPolicy, n: usize, seed: u64) -> (Vec<f32>, Vec<f32>) {
    let (d, a) = (policy.meta.obs_dim, policy.meta.act_dim);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let obs: Vec<f32> = (0..n * d).map(|_| rng.gen_range(-3.0..3.0)).collect();
    let mut act = vec![0.0; n * a];
    for i in 0..n {
        policy.act_deterministic(&obs[i * d..(i + 1) * d], 1, &mut act[i * a..(i + 1) * a]);
    }
    (obs, act)
}

/// One evaluation episode in the simulator driven by the runtime (learner's forward pass):
/// every observation and action.
fn episode_reference(file: &Path, seed: u64) -> Result<(Vec<f32>, Vec<f32>, usize)> {
    let policy = ExportedPolicy::load(file)?;
    let mut cfg = crate::cmd_eval::env_config_of(&policy, file)?;
    cfg.termination.pit_entry = false;
    cfg.obstacle_prob = 1.0;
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

/// Runs the export; returns a JSON summary.
pub fn run(a: ExportArgs) -> Result<serde_json::Value> {
    if a.format != "onnx" {
        bail!("--format `{}`: only `onnx` is available", a.format);
    }
    let file = crate::cmd_eval::policy_file(&a.policy)?;
    let bytes = hexapod_onnx::export_onnx(&file, &a.out)?;
    let mut policy = ExportedPolicy::load(&file)?;
    let mut summary = serde_json::json!({
        "policy": file, "out": a.out, "bytes": bytes,
        "obs_dim": policy.meta.obs_dim, "act_dim": policy.meta.act_dim,
    });
    if let Some(dir) = &a.reference {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let (obs, act) = random_reference(&mut policy, a.random, a.seed);
        write_f32(&dir.join("random_obs.f32"), &obs)?;
        write_f32(&dir.join("random_act.f32"), &act)?;
        let (obs, act, steps) = episode_reference(&file, a.seed)?;
        write_f32(&dir.join("episode_obs.f32"), &obs)?;
        write_f32(&dir.join("episode_act.f32"), &act)?;
        summary["reference"] = serde_json::json!({ "dir": dir, "random": a.random, "episode_steps": steps });
        std::fs::write(dir.join("reference.json"), serde_json::to_string_pretty(&summary)?)?;
    }
    Ok(summary)
}
