//! `hexapod eval`'s command-line arguments, and the settings they give.

use std::path::PathBuf;

use anyhow::Result;

use crate::cmd_eval::EvalArgs;
use crate::cmd_robustness;

/// Arguments of `hexapod eval`.
#[derive(clap::Args)]
pub struct EvalCli {
    /// Policy folder (policies/<task>/ or a run folder) or policy file.
    #[arg(long)]
    pub policy: Option<PathBuf>,
    /// walk, avoid-pit, avoid-slope or mixed.
    #[arg(long, default_value = "walk")]
    pub task: String,
    /// policy, tripod (open-loop gait), reflex (scripted pit reflex) or handover (a
    /// diagnostic: --policy drives, --handover-to near an obstacle, by the simulator's
    /// distance).
    #[arg(long, default_value = "policy")]
    pub controller: String,
    /// Gait preset (stock, fast, short or brisk) for --controller tripod (default fast) or
    /// reflex (default brisk).
    #[arg(long)]
    pub preset: Option<String>,
    /// With --controller handover: the policy folder or file that drives near an obstacle.
    #[arg(long)]
    pub handover_to: Option<PathBuf>,
    /// With --controller handover: the distance from the torso to an obstacle's edge within
    /// which --handover-to drives [m].
    #[arg(long, default_value_t = 0.8)]
    pub handover_m: f32,
    /// With --controller handover: --policy drives everywhere; where --handover-to would, its
    /// actions' gap to the driving ones is printed (stderr, one JSON line, by distance band).
    #[arg(long)]
    pub shadow: bool,
    /// Number of episodes.
    #[arg(long, default_value_t = 20)]
    pub episodes: usize,
    /// Seed of the evaluation terrains.
    #[arg(long, default_value_t = 2_000_000_000)]
    pub seed: u64,
    /// Write the eval JSON here (it is also printed).
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write per-step traces (CSV) here; episode k > 0 gets a `_k` suffix.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Write a complete eval folder (eval.json, traces, terrain, obstacle) for `hexapod report`.
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Domain randomisation: `deploy`, or KEY=VALUE of [env.randomize] (repeatable).
    #[arg(long = "perturb", value_name = "NAME|KEY=VALUE")]
    pub perturb: Vec<String>,
    /// Override a parameter of the task's terrain, e.g. --terrain-set pit.approach_width_m=0.25
    /// (repeatable; keys as for `hexapod terrain --set`): a diagnostic, recorded in the JSON.
    #[arg(long = "terrain-set", value_name = "KEY=VALUE")]
    pub terrain: Vec<String>,
    /// With --controller policy: act with the mean of the policy's action and the mirror
    /// image of its action on the mirrored readings (a left–right symmetric controller).
    #[arg(long)]
    pub symmetric: bool,
}

impl EvalCli {
    /// The evaluation's settings (`--perturb` parsed).
    pub fn into_args(self) -> Result<EvalArgs> {
        let perturb = cmd_robustness::perturbation(&self.perturb)?;
        let handover = self.handover_to.map(|p| (p, self.handover_m));
        Ok(EvalArgs {
            policy: self.policy,
            task: self.task,
            controller: self.controller,
            preset: self.preset,
            episodes: self.episodes,
            seed: self.seed,
            json: self.json,
            trace: self.trace,
            out_dir: self.out_dir,
            perturb,
            handover,
            shadow: self.shadow,
            terrain: self.terrain,
            symmetric: self.symmetric,
        })
    }
}
