//! The `hexapod` command line: raw arguments → validated settings → one library call.

mod cmd_bench;
mod cmd_bench_fuzz;
mod cmd_bench_learner;
mod cmd_bench_runtime;
mod cmd_bench_timestep;
mod cmd_bench_train;
mod cmd_bench_velocity;
mod cmd_demo;
mod cmd_eval;
mod cmd_export;
mod cmd_gait;
mod cmd_model;
mod cmd_policy;
mod cmd_replay;
mod cmd_report;
mod cmd_robustness;
mod cmd_terrain;
mod cmd_train;
mod eval_cli;
mod fsutil;
mod overrides;

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Result};
use clap::{Parser, Subcommand};

/// A blind-walking JetHexa in MuJoCo: model, terrain, training and evaluation.
#[derive(Parser)]
#[command(name = "hexapod", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The robot model: export MJCF, print facts, measure servo step responses.
    Model {
        #[command(subcommand)]
        action: ModelCmd,
    },
    /// The main job: run the shipped policies and the tripod baseline, write the report.
    Demo {
        /// Output folder.
        #[arg(long, default_value = "report")]
        out: PathBuf,
        /// Folder of shipped policies (policies/<task>/, policies/curves/).
        #[arg(long, default_value = "policies")]
        policies: PathBuf,
        /// Episodes per task and controller.
        #[arg(long, default_value_t = 20)]
        episodes: usize,
        /// Seed of the evaluation terrains (never used in training).
        #[arg(long, default_value_t = 2_000_000_000)]
        seed: u64,
    },
    /// Benchmarks printing JSON.
    Bench {
        #[command(subcommand)]
        what: cmd_bench::BenchCmd,
    },
    /// Generate a terrain height map: PNG, scale sidecar, preview; stats as JSON on stdout.
    Terrain {
        /// perlin, hill, pit, course or flat.
        #[arg(long)]
        kind: String,
        /// Random seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Output PNG path (`map.json` and `map.preview.png` go beside it).
        #[arg(long)]
        out: PathBuf,
        /// Override a parameter, e.g. --set pit.depth_m=0.2 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
    },
    /// Train a policy: --config FILE --out DIR, or --resume DIR.
    Train {
        /// Experiment config (configs/*.toml).
        #[arg(long)]
        config: Option<PathBuf>,
        /// Run folder to create.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Run folder to continue from its last checkpoint.
        #[arg(long)]
        resume: Option<PathBuf>,
        /// Override a config key, e.g. --set total_steps=50000 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
    },
    /// Evaluate a policy (or the tripod gait) on held-out terrains.
    Eval(eval_cli::EvalCli),
    /// Success and walk metrics under each perturbation group at several magnitudes (JSON).
    Robustness {
        /// Policy folder or file (omit with --controller tripod).
        #[arg(long)]
        policy: Option<PathBuf>,
        /// policy or tripod.
        #[arg(long, default_value = "policy")]
        controller: String,
        /// walk, avoid-pit or avoid-slope.
        #[arg(long, default_value = "walk")]
        task: String,
        /// Episodes per cell.
        #[arg(long, default_value_t = 10)]
        episodes: usize,
        /// Seed of the evaluation terrains.
        #[arg(long, default_value_t = 2_000_000_000)]
        seed: u64,
        /// Magnitudes (1 = the deploy ranges).
        #[arg(long, value_delimiter = ',', default_value = "0.5,1")]
        magnitudes: Vec<f64>,
        /// Also write the JSON here.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
    /// Bar figure (PNG + SVG) of `hexapod robustness` outputs: success per perturbation.
    RobustnessFigure {
        /// `LABEL=FILE.json`, one per controller (same perturbation rows).
        #[arg(required = true)]
        inputs: Vec<String>,
        /// Title above the bars.
        #[arg(long, default_value = "Success under perturbations")]
        title: String,
        /// Folder for robustness.png and robustness.svg.
        #[arg(long)]
        out: PathBuf,
    },
    /// Figures (PNG + SVG) and a results page from run and eval folders.
    Report {
        /// Run folders, eval folders, or folders holding them.
        #[arg(required = true)]
        inputs: Vec<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "report")]
        out: PathBuf,
    },
    /// Export a policy's actor for a robot: --format onnx (input `obs`, output `action`; a
    /// history policy adds the memory pair `history` → `history_out`).
    Export {
        /// Policy folder (policies/<task>/) or policy file.
        #[arg(long)]
        policy: PathBuf,
        /// Output format (onnx).
        #[arg(long, default_value = "onnx")]
        format: String,
        /// Output file.
        #[arg(long)]
        out: PathBuf,
        /// Also write reference observations and actions (random ones and one evaluation
        /// episode) into this folder, for checking an ONNX runtime against them.
        #[arg(long)]
        reference: Option<PathBuf>,
        /// Random observations in the reference.
        #[arg(long, default_value_t = 1000)]
        random: usize,
        /// Seed of the random observations and of the episode's terrain.
        #[arg(long, default_value_t = 2_000_000_000)]
        seed: u64,
    },
    /// Policy files: add or check the checksum of their tensors, or average their weights.
    Policy {
        #[command(subcommand)]
        action: cmd_policy::PolicyCmd,
    },
    /// A 3-D replay of episodes as one self-contained HTML file (plays offline in a browser).
    Replay(cmd_replay::ReplayArgs),
    /// Run the scripted tripod gait and print a JSON summary.
    Gait {
        /// Ground to walk on (flat).
        #[arg(long, default_value = "flat")]
        terrain: String,
        /// Duration [s].
        #[arg(long, default_value_t = 10.0)]
        seconds: f64,
        /// Gait preset: stock (40 mm stride), fast (aimed at 0.4 m/s), short (fast in shorter steps)
        /// or brisk (shorter and quicker still).
        #[arg(long, default_value = "stock")]
        preset: String,
        /// Override a gait parameter, e.g. --set stride=0.06 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
}

#[derive(Subcommand)]
enum ModelCmd {
    /// Write the JetHexa scene as a plain MJCF file that stock MuJoCo loads.
    Export {
        /// Output path.
        #[arg(long)]
        out: PathBuf,
    },
    /// Print mass, joints, ranges and actuator limits.
    Info {
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
    /// Measure servo step responses on a fixed-base robot.
    Servo {
        /// Step size [rad].
        #[arg(long, default_value_t = 0.5)]
        step: f64,
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
}

fn print_json(v: &impl serde::Serialize) -> Result<()> {
    println!("{}", serde_json::to_string_pretty(v)?);
    Ok(())
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Model { action: ModelCmd::Export { out } } => cmd_model::export(&out),
        Command::Model { action: ModelCmd::Info { .. } } => print_json(&cmd_model::info()?),
        Command::Model { action: ModelCmd::Servo { step, .. } } => print_json(&cmd_model::servo(step)?),
        Command::Bench { what } => cmd_bench::run(what),
        Command::Terrain { kind, seed, out, sets } => {
            print_json(&cmd_terrain::run(&kind, seed, &out, &sets)?)
        }
        Command::Train { config, out, resume, sets } => {
            cmd_train::run(cmd_train::TrainArgs { config, out, resume, sets }).map(|_| ())
        }
        Command::Eval(e) => {
            let v = cmd_eval::run(e.into_args()?)?;
            print_json(&v["summary"])
        }
        Command::Robustness { policy, controller, task, episodes, seed, magnitudes, out, .. } => {
            let base = cmd_eval::EvalArgs {
                policy,
                task,
                controller,
                preset: None,
                episodes,
                seed,
                json: None,
                trace: None,
                out_dir: None,
                perturb: Default::default(),
                handover: None,
                shadow: false,
                terrain: vec![],
                symmetric: false,
            };
            print_json(&cmd_robustness::run(base, &magnitudes, out)?)
        }
        Command::RobustnessFigure { inputs, title, out } => {
            for f in cmd_robustness::figure(&inputs, &title, &out)? {
                println!("{}", f.display());
            }
            Ok(())
        }
        Command::Report { inputs, out } => {
            for f in cmd_report::run(&inputs, &out)? {
                println!("{}", f.display());
            }
            Ok(())
        }
        Command::Replay(r) => {
            let out = r.out.clone();
            println!("{} ({} bytes)", out.display(), cmd_replay::run(r)?);
            Ok(())
        }
        Command::Demo { out, policies, episodes, seed } => {
            cmd_demo::run(cmd_demo::DemoArgs { out, policies, episodes, seed })
        }
        Command::Policy { action } => cmd_policy::run(action),
        Command::Export { policy, format, out, reference, random, seed } => {
            print_json(&cmd_export::run(cmd_export::ExportArgs {
                policy,
                format,
                out,
                reference,
                random,
                seed,
            })?)
        }
        Command::Gait { terrain, seconds, preset, sets, .. } => {
            if terrain != "flat" {
                bail!("--terrain `{terrain}`: only `flat` is available for the open-loop gait command");
            }
            let params = overrides::apply(&cmd_gait::preset(&preset)?, &sets)?;
            print_json(&cmd_gait::run(params, seconds)?)
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
