//! The Rust env's own rate on a given action sequence, for the Python benchmark
//! (`python/bench/bench_step.py`) to set its Python-side rates against, in the same process.

use std::time::Instant;

use hexapod_env::vec_env::VecStep;
use hexapod_env::{EnvConfig, EnvError, HexapodEnv, VecEnv};
use pyo3::prelude::*;

use crate::buffers::read;
use crate::config::env_config_from_json;
use crate::errors::{env_err, value_err};

/// Env steps/s of one env stepped through `actions` (rows of 18) in a Rust loop, reset from
/// `seed + k` after its k-th episode ends (the loop a Python user writes around `env.step`).
pub fn single_rate(cfg: &EnvConfig, actions: &[f32], seed: u64) -> Result<f64, EnvError> {
    let mut env = HexapodEnv::new(cfg.clone())?;
    let mut obs = vec![0.0; env.obs_dim()];
    env.reset_into(seed, &mut obs)?;
    let mut episodes = 0;
    let t0 = Instant::now();
    for a in actions.chunks(18) {
        let r = env.step_into(a, &mut obs)?;
        if r.terminated || r.truncated {
            episodes += 1;
            env.reset_into(seed + episodes, &mut obs)?;
        }
    }
    Ok((actions.len() / 18) as f64 / t0.elapsed().as_secs_f64())
}

/// Env steps/s of `n` envs on `threads` threads, every env given the same row of `actions` at
/// each batched step.
pub fn vec_rate(
    cfg: &EnvConfig,
    n: usize,
    threads: usize,
    actions: &[f32],
    seed: u64,
) -> Result<f64, EnvError> {
    let mut envs = VecEnv::new(cfg, n, threads)?;
    let mut obs = vec![0.0; envs.len() * envs.obs_dim()];
    envs.reset(seed, &mut obs)?;
    let batches: Vec<Vec<f32>> = actions.chunks(18).map(|a| a.repeat(envs.len())).collect();
    let mut out = VecStep::default();
    let t0 = Instant::now();
    for b in &batches {
        envs.step(b, &mut out)?;
    }
    Ok((batches.len() * envs.len()) as f64 / t0.elapsed().as_secs_f64())
}

/// `single_rate` from Python: config JSON, actions float32 (steps × 18).
#[pyfunction]
pub fn rust_env_rate(
    py: Python<'_>,
    config_json: &str,
    actions: &Bound<'_, PyAny>,
    seed: u64,
) -> PyResult<f64> {
    let cfg = env_config_from_json(config_json).map_err(value_err)?;
    let actions: Vec<f32> = read(actions)?;
    py.detach(|| single_rate(&cfg, &actions, seed)).map_err(env_err)
}

/// `vec_rate` from Python: config JSON, `n` envs, `threads`, actions float32 (steps × 18).
#[pyfunction]
pub fn rust_vec_env_rate(
    py: Python<'_>,
    config_json: &str,
    n: usize,
    threads: usize,
    actions: &Bound<'_, PyAny>,
    seed: u64,
) -> PyResult<f64> {
    let cfg = env_config_from_json(config_json).map_err(value_err)?;
    let actions: Vec<f32> = read(actions)?;
    py.detach(|| vec_rate(&cfg, n.max(1), threads, &actions, seed)).map_err(env_err)
}
