//! The `hexapod` command line: raw arguments → validated settings → one library call.

mod cmd_bench_timestep;
mod cmd_demo;
mod cmd_gait;
mod cmd_model;
mod cmd_terrain;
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
    },
    /// Benchmarks printing JSON.
    Bench {
        #[command(subcommand)]
        what: BenchCmd,
    },
    /// Generate a terrain height map: PNG, scale sidecar, preview; stats as JSON on stdout.
    Terrain {
        /// perlin, hill, pit or flat.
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
    /// Run the scripted tripod gait and print a JSON summary.
    Gait {
        /// Ground to walk on (flat).
        #[arg(long, default_value = "flat")]
        terrain: String,
        /// Duration [s].
        #[arg(long, default_value_t = 10.0)]
        seconds: f64,
        /// Gait preset: stock (40 mm stride) or fast (aimed at 0.4 m/s).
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
enum BenchCmd {
    /// Physics timestep and integrator sweep with the fast tripod gait.
    Timestep {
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
        Command::Bench { what: BenchCmd::Timestep { .. } } => print_json(&cmd_bench_timestep::run()?),
        Command::Terrain { kind, seed, out, sets } => {
            print_json(&cmd_terrain::run(&kind, seed, &out, &sets)?)
        }
        Command::Demo { out } => cmd_demo::run(&out),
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
