//! `hexapod eval`: deterministic episodes of a policy (or the tripod gait) on terrains drawn
//! from a seed; JSON with per-episode metrics and a summary; optional per-step traces and, in an eval
//! folder, episode 0's body poses for the replay.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::mirror::{action_mirror, obs_mirror};
use hexapod_env::randomize::RandomizeConfig;
use hexapod_env::{EnvConfig, HexapodEnv, TaskKind};
use hexapod_replay::frames::BODIES_FILE;
use hexapod_replay::model::body_names;
use hexapod_replay::BodyFrames;
use hexapod_rl::export::ExportedPolicy;
use hexapod_rl::symmetric::Symmetrized;
use hexapod_rl::{Mirror, MirrorMap};
use hexapod_terrain::{apply_overrides, TerrainSpec};
use hexapod_train::evaluate::{
    evaluate_observed, Controller, PolicyController, PriorController, TripodController,
};
use hexapod_train::handover::HandoverController;

use crate::fsutil::write_atomic;

/// Arguments of `hexapod eval`.
#[derive(Clone)]
pub struct EvalArgs {
    /// Policy folder or file (ignored with `--controller tripod`).
    pub policy: Option<PathBuf>,
    /// Task name.
    pub task: String,
    /// `policy`, `tripod` or `reflex`.
    pub controller: String,
    /// Gait preset of the scripted controllers; `None`: `fast` for the tripod, `brisk` for the
    /// reflex (the gait each is reported with).
    pub preset: Option<String>,
    /// Episodes.
    pub episodes: usize,
    /// Terrain seed.
    pub seed: u64,
    /// Where to write the JSON.
    pub json: Option<PathBuf>,
    /// Where to write the first episode's trace (others get `_<k>` suffixes).
    pub trace: Option<PathBuf>,
    /// Complete eval folder for `hexapod report`.
    pub out_dir: Option<PathBuf>,
    /// Domain randomisation of the evaluation episodes (`--perturb`; off by default).
    pub perturb: RandomizeConfig,
    /// With `--controller handover`: the policy that drives near an obstacle, and within how
    /// many metres of its edge \[m\].
    pub handover: Option<(PathBuf, f32)>,
    /// With `--controller handover`: the near policy only shadows (`--shadow`).
    pub shadow: bool,
    /// `KEY=VALUE` overrides of the task's terrain (`--terrain-set`); empty: the task's own.
    pub terrain: Vec<String>,
    /// With `--controller policy`: act with the mean of the policy and its mirror image
    /// (`--symmetric`, `hexapod_rl::symmetric`).
    pub symmetric: bool,
}

/// The policy file inside a shipped-policy or run folder.
pub fn policy_file(p: &Path) -> Result<PathBuf> {
    if p.is_file() {
        return Ok(p.to_path_buf());
    }
    for name in ["policy.safetensors", "policy_best.safetensors", "policy_last.safetensors"] {
        let f = p.join(name);
        if f.is_file() {
            return Ok(f);
        }
    }
    bail!("no policy in `{}` (expected policy.safetensors or policy_best.safetensors)", p.display())
}

/// The env config a policy file records.
pub fn env_config_of(policy: &ExportedPolicy, path: &Path) -> Result<EnvConfig> {
    let env = policy
        .meta
        .extra
        .get("env")
        .with_context(|| format!("`{}` records no env config", path.display()))?;
    serde_json::from_value(env.clone()).with_context(|| format!("`{}`: bad env config", path.display()))
}

/// The slices the policy's actor reads: recorded by the training that made it, or for files
/// from before that record, every slice of its observation layout.
fn actor_inputs(policy: &ExportedPolicy) -> Vec<String> {
    let extra = &policy.meta.extra;
    let listed = serde_json::from_value::<Vec<String>>(extra["actor_inputs"].clone()).ok();
    listed.unwrap_or_else(|| {
        let slices = extra["obs_layout"]["slices"].as_array().cloned().unwrap_or_default();
        slices.iter().filter_map(|s| s["name"].as_str().map(String::from)).collect()
    })
}

fn trace_path(base: &Path, k: usize) -> PathBuf {
    if k == 0 {
        return base.to_path_buf();
    }
    let stem = base.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    base.with_file_name(format!("{stem}_{k}.csv"))
}

/// Which controller drives the robot, as `hexapod eval` and `hexapod replay` name it.
#[derive(Clone)]
pub struct ControllerArgs {
    /// `policy`, `tripod` or `reflex`.
    pub controller: String,
    /// Gait preset of the scripted controllers (`None`: each one's reported default).
    pub preset: Option<String>,
    /// Policy folder or file (for `policy`).
    pub policy: Option<PathBuf>,
    /// Domain randomisation of the episodes (off by default).
    pub perturb: RandomizeConfig,
    /// For `handover`: the near policy and the distance to an obstacle's edge it drives within.
    pub handover: Option<(PathBuf, f32)>,
    /// For `handover`: the near policy's actions are only compared, not executed.
    pub shadow: bool,
    /// `KEY=VALUE` overrides of the task's terrain (a diagnostic); empty: the task's own.
    pub terrain: Vec<String>,
    /// For `policy`: the mean of the policy and its mirror image acts.
    pub symmetric: bool,
}

impl ControllerArgs {
    /// The terrain of `task` with the overrides, or `None` (the task's own) without any.
    fn terrain_of(&self, task: TaskKind) -> Result<Option<TerrainSpec>> {
        if self.terrain.is_empty() {
            return Ok(None);
        }
        let spec = apply_overrides(&task.default_terrain(), &self.terrain).context("--terrain-set")?;
        Ok(Some(spec))
    }
}

/// Build the env config and controller named by `c` for `task` and hand them to `f`; returns
/// `f`'s result and, where the eval file should name its policy otherwise than by the
/// controller, that name.
pub fn with_controller<T>(
    c: &ControllerArgs,
    task: TaskKind,
    f: impl FnOnce(&EnvConfig, &mut dyn Controller) -> Result<T>,
) -> Result<(T, Option<String>)> {
    if c.symmetric && c.controller != "policy" {
        bail!("--symmetric mirrors a learned policy: it needs --controller policy, not `{}`", c.controller);
    }
    match c.controller.as_str() {
        "tripod" => {
            let params = crate::cmd_gait::preset(c.preset.as_deref().unwrap_or("fast"))?;
            let mut ctrl = TripodController::new(params);
            let (terrain, randomize) = (c.terrain_of(task)?, c.perturb.clone());
            let cfg = EnvConfig { task, terrain, randomize, ..EnvConfig::default() };
            Ok((f(&cfg, &mut ctrl)?, None))
        }
        "reflex" => {
            // The tripod steered by the pit reflex, with a zero residual (so the action ranges
            // do not matter). Its default gait is the shipped pit policy's: short, quick steps, so
            // that a foot stands well inside the pit's approach ring before the rim
            // (docs/experiments/pit.md, EXP-pit-13 and EXP-pit-18).
            let preset = c.preset.as_deref().unwrap_or("brisk");
            let gait = crate::cmd_gait::preset(preset)?;
            let cfg = EnvConfig {
                task,
                gait_prior: GaitPriorConfig { enabled: true, reflex: true, gait, ..Default::default() },
                terrain: c.terrain_of(task)?,
                randomize: c.perturb.clone(),
                ..EnvConfig::default()
            };
            let out = f(&cfg, &mut PriorController { name: "reflex".into() })?;
            Ok((out, Some(format!("reflex on the {preset} gait"))))
        }
        "handover" => with_handover(c, task, f),
        "policy" => {
            let dir =
                c.policy.as_deref().context("--policy is required unless --controller tripod or reflex")?;
            let path = policy_file(dir)?;
            let mut policy = ExportedPolicy::load(&path)?;
            let cfg = policy_env_config(&policy, &path, task, c)?;
            // A memory (history-window) actor is another kind of controller than the memoryless
            // per-task ones: its own name keeps the two apart in reports and figures.
            let name = match policy.meta.history {
                Some(_) => format!("{}-history", policy.meta.algo),
                None => policy.meta.algo.clone(),
            };
            if !c.symmetric {
                let out = f(&cfg, &mut PolicyController { policy: &mut policy, name })?;
                return Ok((out, Some(dir.display().to_string())));
            }
            let mirror = policy_mirror(&cfg, policy.meta.act_dim)?;
            let mut sym = Symmetrized::new(policy, ExportedPolicy::load(&path)?, mirror);
            let out = f(&cfg, &mut PolicyController { policy: &mut sym, name: format!("{name}-symmetric") })?;
            Ok((out, Some(format!("{} (symmetric)", dir.display()))))
        }
        other => bail!("unknown --controller `{other}` (policy, tripod, reflex or handover)"),
    }
}

/// The left–right reflection of the observation frame `cfg`'s env gives and of an action
/// `act_dim` wide, for `--symmetric`.
fn policy_mirror(cfg: &EnvConfig, act_dim: usize) -> Result<Mirror> {
    let env = HexapodEnv::new(cfg.clone())?;
    let obs = obs_mirror(env.layout()).context("--symmetric: this observation layout has no reflection")?;
    let act = action_mirror(act_dim)
        .with_context(|| format!("--symmetric: no reflection of a {act_dim}-wide action"))?;
    Ok(Mirror::new(&MirrorMap { obs, act })?)
}

/// The env a policy trained as in `path` meets on `task`: the task's own terrain and episode
/// length (with `--terrain-set`'s overrides), whatever the training drew from, so that every
/// policy's figures on a task are measured on the same ground.
fn policy_env_config(
    policy: &ExportedPolicy,
    path: &Path,
    task: TaskKind,
    c: &ControllerArgs,
) -> Result<EnvConfig> {
    let trained = env_config_of(policy, path)?;
    let (terrain, randomize) = (c.terrain_of(task)?, c.perturb.clone());
    Ok(EnvConfig { task, terrain, episode_seconds: None, randomize, ..trained })
}

/// `--controller handover`: `--policy` drives, `--handover-to` within `--handover-m` of an
/// obstacle's edge (the simulator's distance: a diagnostic, not a blind controller).
fn with_handover<T>(
    c: &ControllerArgs,
    task: TaskKind,
    f: impl FnOnce(&EnvConfig, &mut dyn Controller) -> Result<T>,
) -> Result<(T, Option<String>)> {
    let dir = c.policy.as_deref().context("--controller handover needs --policy (the far policy)")?;
    let (near_dir, near_m) = c.handover.as_ref().context("--controller handover needs --handover-to")?;
    let (path, near_path) = (policy_file(dir)?, policy_file(near_dir)?);
    let far = ExportedPolicy::load(&path)?;
    let near = ExportedPolicy::load(&near_path)?;
    let cfg = policy_env_config(&far, &path, task, c)?;
    let mut ctrl = HandoverController::new(far, near, *near_m)
        .map_err(|why| anyhow::anyhow!("--handover-to `{}`: {why}", near_path.display()))?;
    if c.shadow {
        ctrl = ctrl.shadow();
    }
    let out = f(&cfg, &mut ctrl)?;
    if c.shadow {
        eprintln!("{}", serde_json::json!({ "shadow_gap": ctrl.gap }));
    }
    let verb = if c.shadow { "shadowed by" } else { "→" };
    let label = format!("{} {verb} {} within {near_m} m", dir.display(), near_dir.display());
    Ok((out, Some(label)))
}

/// The task named `name`.
pub fn parse_task(name: &str) -> Result<TaskKind> {
    TaskKind::parse(name)
        .with_context(|| format!("unknown --task `{name}` (walk, avoid-pit, avoid-slope, mixed)"))
}

/// Run the evaluation; returns the eval JSON value. With `out_dir`, episode 0's body poses go to
/// `bodies.csv` there too, for `hexapod replay --eval-dir`.
pub fn run(a: EvalArgs) -> Result<serde_json::Value> {
    let task = parse_task(&a.task)?;
    if a.episodes == 0 || a.episodes > 10_000 {
        bail!("--episodes {} outside [1, 10000]", a.episodes);
    }
    let c = ControllerArgs {
        controller: a.controller.clone(),
        preset: a.preset.clone(),
        policy: a.policy.clone(),
        perturb: a.perturb.clone(),
        handover: a.handover.clone(),
        shadow: a.shadow,
        terrain: a.terrain.clone(),
        symmetric: a.symmetric,
    };
    let mut bodies: Option<BodyFrames> = None;
    let record = a.out_dir.is_some();
    let ((mut file, eps), label) = with_controller(&c, task, |cfg, ctrl| {
        let mut observe = |k: usize, env: &mut HexapodEnv, t: f64| {
            if record && k == 0 {
                let sim = env.sim_mut();
                bodies.get_or_insert_with(|| BodyFrames::new(body_names(sim))).record(sim, t);
            }
        };
        Ok(evaluate_observed(cfg, ctrl, a.seed, a.episodes, &mut observe)?)
    })?;
    if let Some(label) = label {
        file.policy = label;
    }
    file.terrain_overrides = a.terrain.clone();
    if let (Some(dir), "policy") = (&a.policy, a.controller.as_str()) {
        file.actor_inputs = actor_inputs(&ExportedPolicy::load(&policy_file(dir)?)?);
    }
    if let Some(base) = &a.trace {
        for (k, ep) in eps.iter().enumerate() {
            ep.trace.write_csv(&trace_path(base, k))?;
        }
    }
    if let Some(dir) = &a.out_dir {
        hexapod_train::artifacts::write_eval_dir(dir, &file, &eps)?;
        if let Some(b) = &bodies {
            b.write_csv(&dir.join(BODIES_FILE))?;
        }
    }
    let value = serde_json::to_value(&file)?;
    if let Some(p) = &a.json {
        write_atomic(p, serde_json::to_string_pretty(&value)?.as_bytes())?;
    }
    Ok(value)
}
