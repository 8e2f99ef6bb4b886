//! `hexapod demo`: the first thing a new user runs. Evaluates the shipped policies (the one
//! policy for every terrain, `policies/blind/`, first; then `policies/<task>/`) and two scripted
//! baselines (the open-loop tripod gait, and the same gait steered by the blind pit reflex) on
//! every task, on held-out terrain seeds, and writes the report with the shipped training curves
//! (`policies/curves/`). Each avoid policy is also run on obstacle-free perlin ground (`<out>/controls/`), the check that its
//! detour answers the obstacle. Each task with a shipped policy also gets a 3-D replay of its first
//! episode, the policy against the tripod gait on the same terrain (`<out>/replay/<task>.html`),
//! and a strip of frames of the policy (`<out>/fig16_strip_<task>.png`), linked from the report.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use hexapod_eval::report::ReplayLink;
use hexapod_eval::Task;
use hexapod_replay::{strip, Layout};

use crate::cmd_eval::{self, EvalArgs};
use crate::{cmd_replay, cmd_report};

/// Frames in each task's strip.
const STRIP_FRAMES: usize = 5;

/// Every task, in the report's order.
const TASKS: [&str; 4] = ["walk", "avoid-pit", "avoid-slope", "mixed"];

/// The folder (under the policies folder) of the one policy for every task.
const BLIND: &str = "blind";

/// Demo settings.
pub struct DemoArgs {
    /// Output folder.
    pub out: PathBuf,
    /// Folder of shipped policies.
    pub policies: PathBuf,
    /// Episodes per task and controller.
    pub episodes: usize,
    /// Seed of the evaluation terrains.
    pub seed: u64,
}

fn eval_into(dir: &Path, a: EvalArgs, label: &str) -> Result<()> {
    let v = cmd_eval::run(EvalArgs { out_dir: Some(dir.to_path_buf()), ..a })?;
    let s = &v["summary"];
    let get = |k: &str| s[k]["mean"].as_f64().map(|x| format!("{x:.3}")).unwrap_or_else(|| "—".into());
    let sum = |k: &str| s[k]["sum"].as_f64().map(|x| format!("{x:.0}")).unwrap_or_else(|| "—".into());
    println!(
        "{label:32} speed {} m/s  lateral {} m  roll/pitch std {}/{} rad  falls {}  success {}/{}",
        get("mean_speed_mps"),
        get("lateral_deviation_max_m"),
        get("roll_std_rad"),
        get("pitch_std_rad"),
        sum("falls"),
        sum("success"),
        s["success"]["n"]
    );
    Ok(())
}

/// The replay of `task` from its `{task}_{kind}` and tripod eval folders under `evals`, written
/// under `out`.
fn write_replay(evals: &Path, out: &Path, task: &str, kind: &str) -> Result<ReplayLink> {
    let runs = [
        cmd_replay::read_eval_run(&evals.join(format!("{task}_{kind}")))?,
        cmd_replay::read_eval_run(&evals.join(format!("{task}_tripod")))?,
    ];
    let model = cmd_replay::exported_model()?;
    let strip_name = format!("fig16_strip_{task}.png");
    let times = strip::write_strip(&model, &runs[0], STRIP_FRAMES, &out.join(&strip_name))?;
    let page = format!("replay/{task}.html");
    let title = format!("hexapod demo: {} against {} on {task}", runs[0].name, runs[1].name);
    let bytes = cmd_replay::write_page(&title, model, &runs, Layout::Overlay, &out.join(&page))?;
    println!("{:32} {} ({bytes} bytes)", format!("replay of {task}"), out.join(&page).display());
    Ok(ReplayLink {
        task: Task::ALL.into_iter().find(|t| t.name() == task).with_context(|| format!("task `{task}`"))?,
        controllers: runs.iter().map(|r| r.name.clone()).collect(),
        page,
        strip: Some((strip_name, times)),
    })
}

/// Run the demo.
pub fn run(d: DemoArgs) -> Result<()> {
    let runs = d.out.join("evals");
    std::fs::create_dir_all(&runs).with_context(|| format!("cannot create `{}`", runs.display()))?;
    let mut inputs = vec![runs.clone()];
    let mut replays = Vec::new();
    for task in TASKS {
        let base = EvalArgs {
            policy: None,
            task: task.into(),
            controller: "tripod".into(),
            preset: None,
            episodes: d.episodes,
            seed: d.seed,
            json: None,
            trace: None,
            out_dir: None,
            perturb: Default::default(),
            handover: None,
            shadow: false,
            terrain: vec![],
            symmetric: false,
        };
        let blind_dir = d.policies.join(BLIND);
        if cmd_eval::policy_file(&blind_dir).is_ok() {
            let a = EvalArgs { policy: Some(blind_dir), controller: "policy".into(), ..base.clone() };
            eval_into(&runs.join(format!("{task}_blind")), a, &format!("blind policy on {task}"))?;
        }
        let policy_dir = d.policies.join(task);
        if cmd_eval::policy_file(&policy_dir).is_ok() {
            let a = EvalArgs { policy: Some(policy_dir), controller: "policy".into(), ..base.clone() };
            eval_into(&runs.join(format!("{task}_policy")), a.clone(), &format!("policy on {task}"))?;
            if task != "walk" {
                // The control: the same policy where there is nothing to avoid. A detour here is a
                // fixed manoeuvre, not perception. Kept out of the figures' inputs.
                let control = EvalArgs { task: "walk".into(), ..a };
                let label = format!("{task} policy, no obstacle");
                eval_into(&d.out.join("controls").join(format!("{task}_policy_on_walk")), control, &label)?;
            }
        } else {
            println!("{task:28} no shipped policy in {}", policy_dir.display());
        }
        let reflex = EvalArgs { controller: "reflex".into(), ..base.clone() };
        eval_into(&runs.join(format!("{task}_tripod")), base, &format!("tripod on {task}"))?;
        eval_into(&runs.join(format!("{task}_reflex")), reflex, &format!("pit reflex on {task}"))?;
        // The replay shows the one policy for every task where it ships, else the task's own.
        for kind in ["blind", "policy"] {
            if runs.join(format!("{task}_{kind}")).is_dir() {
                replays.push(write_replay(&runs, &d.out, task, kind)?);
                break;
            }
        }
    }
    let curves = d.policies.join("curves");
    if curves.is_dir() {
        inputs.push(curves);
    }
    let files = cmd_report::run_with_replays(&inputs, &d.out, replays)?;
    let md = files.iter().find(|f| f.extension().is_some_and(|e| e == "md"));
    println!(
        "report: {} ({} files in {})",
        md.map(|p| p.display().to_string()).unwrap_or_default(),
        files.len(),
        d.out.display()
    );
    Ok(())
}
