//! `hexapod replay`: one self-contained HTML page that plays episodes in 3-D, from controllers run
//! here (`--policy`, `--controller`) on one evaluation terrain, or from eval folders written by
//! `hexapod eval --out-dir`.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use hexapod_env::HexapodEnv;
use hexapod_eval::{EvalFile, Trace};
use hexapod_replay::frames::BODIES_FILE;
use hexapod_replay::model::body_names;
use hexapod_replay::{html, strip, BodyFrames, Layout, ReplayDoc, ReplayRun, RobotModel};
use hexapod_sim::mjcf::{Ground, PhysicsOptions};
use hexapod_sim::RobotSpec;
use hexapod_terrain::read_heightmap;
use hexapod_train::evaluate::{eval_config, eval_episode_seed, run_episode_observed};

use crate::cmd_eval::{parse_task, with_controller, ControllerArgs};

/// Arguments of `hexapod replay`.
#[derive(clap::Args)]
pub struct ReplayArgs {
    /// Policy folder or file; one run each (repeatable).
    #[arg(long = "policy")]
    pub policies: Vec<PathBuf>,
    /// Scripted controller, tripod or reflex; one run each (repeatable).
    #[arg(long = "controller")]
    pub controllers: Vec<String>,
    /// Gait preset of the scripted controllers (as in `hexapod eval`).
    #[arg(long)]
    pub preset: Option<String>,
    /// walk, avoid-pit or avoid-slope.
    #[arg(long, default_value = "walk")]
    pub task: String,
    /// Seed of the evaluation terrains (as in `hexapod eval`).
    #[arg(long, default_value_t = 2_000_000_000)]
    pub seed: u64,
    /// Which evaluation episode under --seed (0 is the one `hexapod eval --out-dir` traces).
    #[arg(long, default_value_t = 0)]
    pub episode: usize,
    /// Eval folder from `hexapod eval --out-dir`; one run each (repeatable).
    #[arg(long = "eval-dir")]
    pub eval_dirs: Vec<PathBuf>,
    /// overlay (every robot on one terrain) or side (one view per run).
    #[arg(long, default_value = "overlay")]
    pub layout: String,
    /// The HTML file to write.
    #[arg(long, default_value = "replay.html")]
    pub out: PathBuf,
    /// Also write a strip of 5 frames of the first run (PNG).
    #[arg(long)]
    pub strip: Option<PathBuf>,
}

/// Run episode `episode` under `seed` of `task` with `c`, recording body poses.
pub fn record_run(
    c: &ControllerArgs,
    task: &str,
    seed: u64,
    episode: usize,
) -> Result<(RobotModel, ReplayRun)> {
    let task = parse_task(task)?;
    let (out, _) = with_controller(c, task, |cfg, ctrl| {
        let mut env = HexapodEnv::new(eval_config(cfg))?;
        let mut frames: Option<BodyFrames> = None;
        let mut observe = |env: &mut HexapodEnv, t: f64| {
            let sim = env.sim_mut();
            frames.get_or_insert_with(|| BodyFrames::new(body_names(sim))).record(sim, t);
        };
        let ep = run_episode_observed(&mut env, ctrl, eval_episode_seed(seed, episode), &mut observe)?;
        let model = RobotModel::from_sim(env.sim_mut())?;
        let frames = frames.context("the episode recorded no frames")?;
        Ok((model, ReplayRun { name: ctrl.name(), trace: ep.trace, frames, terrain: ep.terrain.heightmap }))
    })?;
    Ok(out)
}

/// The robot of the exported model (`hexapod model export`), for runs read from files.
pub fn exported_model() -> Result<RobotModel> {
    let sim = hexapod_sim::scene::build(&RobotSpec::jethexa(), &Ground::Plane, &PhysicsOptions::default())?;
    Ok(RobotModel::from_sim(&sim)?)
}

/// Read the run of an eval folder (`eval.json`, `trace.csv`, `bodies.csv`, `terrain.png`).
pub fn read_eval_run(dir: &Path) -> Result<ReplayRun> {
    let eval = EvalFile::read(&dir.join("eval.json"))?;
    let trace = Trace::read_csv(&dir.join("trace.csv"))?;
    let bodies = dir.join(BODIES_FILE);
    if !bodies.is_file() {
        bail!(
            "`{}` is missing: the folder holds no body poses (write it again with `hexapod eval --out-dir`)",
            bodies.display()
        );
    }
    let frames = BodyFrames::read_csv(&bodies)?;
    let terrain = read_heightmap(&dir.join("terrain.png"))
        .with_context(|| format!("eval folder `{}`: terrain", dir.display()))?;
    let name = eval.controller.clone().unwrap_or_else(|| eval.policy.clone());
    Ok(ReplayRun { name, trace, frames, terrain })
}

/// Write the page for `runs`; returns its size [bytes].
pub fn write_page(
    title: &str,
    model: RobotModel,
    runs: &[ReplayRun],
    layout: Layout,
    out: &Path,
) -> Result<usize> {
    let doc = ReplayDoc::build(title, model, runs, layout)?;
    html::write_page(&doc, out).with_context(|| format!("replay `{}`", out.display()))
}

/// Run `hexapod replay`; returns the page's size [bytes].
pub fn run(a: ReplayArgs) -> Result<usize> {
    let layout = Layout::parse(&a.layout)
        .with_context(|| format!("unknown --layout `{}` (overlay, side)", a.layout))?;
    let mut specs: Vec<ControllerArgs> = a
        .policies
        .iter()
        .map(|p| ControllerArgs {
            controller: "policy".into(),
            preset: None,
            policy: Some(p.clone()),
            perturb: Default::default(),
            handover: None,
            shadow: false,
            terrain: vec![],
            symmetric: false,
        })
        .collect();
    for c in &a.controllers {
        if c == "policy" {
            bail!("--controller policy: give the policy with --policy PATH");
        }
        specs.push(ControllerArgs {
            controller: c.clone(),
            preset: a.preset.clone(),
            policy: None,
            perturb: Default::default(),
            handover: None,
            shadow: false,
            terrain: vec![],
            symmetric: false,
        });
    }
    if specs.is_empty() && a.eval_dirs.is_empty() {
        bail!("nothing to replay: give --policy PATH, --controller tripod|reflex or --eval-dir DIR");
    }
    let mut model = None;
    let mut runs = Vec::new();
    for c in &specs {
        let (m, run) = record_run(c, &a.task, a.seed, a.episode)?;
        model.get_or_insert(m);
        runs.push(run);
    }
    for dir in &a.eval_dirs {
        runs.push(read_eval_run(dir)?);
    }
    let model = match model {
        Some(m) => m,
        None => exported_model()?,
    };
    let names: Vec<&str> = runs.iter().map(|r| r.name.as_str()).collect();
    let title = if specs.is_empty() {
        format!("hexapod replay: {}", names.join(" vs "))
    } else {
        format!("hexapod replay: {} on {}, seed {} episode {}", names.join(" vs "), a.task, a.seed, a.episode)
    };
    if let Some(path) = &a.strip {
        strip::write_strip(&model, &runs[0], 5, path)?;
    }
    write_page(&title, model, &runs, layout, &a.out)
}
