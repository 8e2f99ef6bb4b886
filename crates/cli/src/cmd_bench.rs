//! `hexapod bench …`: the benchmarks, each printing JSON.

use std::path::PathBuf;

use anyhow::Result;
use clap::Subcommand;

use crate::{
    cmd_bench_fuzz, cmd_bench_learner, cmd_bench_runtime, cmd_bench_timestep, cmd_bench_train,
    cmd_bench_velocity, cmd_eval, print_json,
};

#[derive(Subcommand)]
pub enum BenchCmd {
    /// Environment steps/s against a bare mj_step loop; 1- vs 2-thread scaling.
    Sim {
        /// Control steps per measurement.
        #[arg(long, default_value_t = 3000)]
        steps: usize,
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
    /// SAC gradient steps/s with the paper's networks at batch 256.
    Learner {
        /// SGEMM threads.
        #[arg(long, default_value_t = 1)]
        threads: usize,
        /// Seconds to measure for.
        #[arg(long, default_value_t = 5.0)]
        seconds: f64,
        /// SGEMM kernel (avx512, avx2-fma, neon, portable-fma, portable, matrixmultiply);
        /// default: the fastest this CPU runs.
        #[arg(long)]
        kernel: Option<String>,
        /// Also time the whole update with every fast kernel, interleaved.
        #[arg(long)]
        compare_kernels: bool,
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
    /// SAC training env steps/s against the learner's own update rate and the env's step rate.
    Train {
        /// Training config (SAC).
        #[arg(long, default_value = "configs/sac_walk_quick.toml")]
        config: PathBuf,
        /// Override a config key, as for `hexapod train` (repeatable), e.g. --set learner_threads=2.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
        /// Env steps per timed repeat.
        #[arg(long, default_value_t = 200)]
        steps: u64,
        /// Interleaved repeats.
        #[arg(long, default_value_t = 5)]
        repeats: usize,
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
    /// Mutation run of every loader (policy, checkpoint, height map + sidecar, eval folder, config).
    Fuzz {
        /// Mutants per loader.
        #[arg(long, default_value_t = 10_000)]
        per_loader: usize,
        /// Seed of the mutations.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
    /// µs per control step of the robot runtime (policy → servo targets).
    Runtime {
        /// Policy folders or files, one row each.
        #[arg(long, num_args = 1.., default_values = ["policies/walk", "policies/blind"])]
        policy: Vec<PathBuf>,
        /// Control steps per actor.
        #[arg(long, default_value_t = 20_000)]
        steps: usize,
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
    /// Leg-odometry velocity estimate against the true velocity, nominal and under `deploy`.
    Velocity {
        /// Config whose env (gait prior included) is run.
        #[arg(long, default_value = "configs/blind.toml")]
        config: PathBuf,
        /// Task.
        #[arg(long, default_value = "walk")]
        task: String,
        /// Episodes per setting.
        #[arg(long, default_value_t = 10)]
        episodes: usize,
        /// First terrain seed.
        #[arg(long, default_value_t = 1_000_000_000)]
        seed: u64,
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
    /// Physics timestep and integrator sweep with the fast tripod gait.
    Timestep {
        /// Print JSON (the only output format).
        #[arg(long)]
        json: bool,
    },
}

/// Run one benchmark.
pub fn run(what: BenchCmd) -> Result<()> {
    match what {
        BenchCmd::Sim { steps, .. } => print_json(&hexapod_env::bench::bench_sim(steps)?),
        BenchCmd::Learner { threads, seconds, kernel, compare_kernels, .. } => {
            print_json(&cmd_bench_learner::run(threads, seconds, kernel.as_deref(), compare_kernels)?)
        }
        BenchCmd::Train { config, sets, steps, repeats, .. } => {
            print_json(&cmd_bench_train::run(&config, &sets, steps, repeats)?)
        }
        BenchCmd::Fuzz { per_loader, seed, .. } => cmd_bench_fuzz::run(per_loader, seed).map(|_| ()),
        BenchCmd::Runtime { policy, steps, .. } => print_json(&cmd_bench_runtime::run(&policy, steps)?),
        BenchCmd::Velocity { config, task, episodes, seed, .. } => {
            print_json(&cmd_bench_velocity::run(&config, cmd_eval::parse_task(&task)?, episodes, seed)?)
        }
        BenchCmd::Timestep { .. } => print_json(&cmd_bench_timestep::run()?),
    }
}
