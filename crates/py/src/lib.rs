//! `hexapod._native`: the PyO3 layer under the `hexapod` Python package (python/hexapod/).
//!
//! Thin on purpose: each class wraps one Rust type ([`env::PyEnv`] → `HexapodEnv`,
//! [`vec_env::PyVecEnv`] → `VecEnv`, [`policy::PyPolicy`] → `ExportedPolicy`), stepping with the
//! GIL released; Rust errors become `ValueError` / `RuntimeError` with the Rust message. Arrays
//! cross as Python buffers the Python side allocates; spaces, seeding and Gymnasium's
//! conventions live in the pure-Python module. Nothing in the Rust core knows of Python.

pub mod bench;
pub mod bounds;
mod buffers;
pub mod config;
pub mod env;
pub mod episode;
mod errors;
pub mod info;
pub mod policy;
pub mod vec_env;

use hexapod_env::TaskKind;
use pyo3::prelude::*;

/// Names of the tasks the env knows (`walk`, `avoid-pit`, ...), in `TaskKind::ALL`'s order.
#[pyfunction]
fn tasks() -> Vec<&'static str> {
    TaskKind::ALL.iter().map(|t| t.name()).collect()
}

/// Seed of the k-th episode of `hexapod eval --seed SEED` (what `reset(seed=...)` takes to
/// replay it).
#[pyfunction]
fn eval_episode_seed(seed: u64, k: usize) -> u64 {
    hexapod_train::evaluate::eval_episode_seed(seed, k)
}

/// Seed of env `index`'s `episode`-th episode in a vector env reset with `base`.
#[pyfunction]
fn vec_episode_seed(base: u64, index: usize, episode: u64) -> u64 {
    hexapod_env::vec_env::episode_seed(base, index, episode)
}

/// Names of the entries of a step's info row, in order.
#[pyfunction]
fn info_keys() -> Vec<String> {
    info::keys()
}

/// The info entries that are flags (0 or 1).
#[pyfunction]
fn info_flags() -> Vec<&'static str> {
    info::FLAGS.to_vec()
}

/// The extension module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<env::PyEnv>()?;
    m.add_class::<vec_env::PyVecEnv>()?;
    m.add_class::<policy::PyPolicy>()?;
    m.add_function(wrap_pyfunction!(tasks, m)?)?;
    m.add_function(wrap_pyfunction!(eval_episode_seed, m)?)?;
    m.add_function(wrap_pyfunction!(vec_episode_seed, m)?)?;
    m.add_function(wrap_pyfunction!(info_keys, m)?)?;
    m.add_function(wrap_pyfunction!(info_flags, m)?)?;
    m.add_function(wrap_pyfunction!(bench::rust_env_rate, m)?)?;
    m.add_function(wrap_pyfunction!(bench::rust_vec_env_rate, m)?)?;
    Ok(())
}
