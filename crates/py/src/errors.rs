//! Rust errors as Python exceptions, with the Rust message unchanged: bad input (a config
//! value, an action) is a `ValueError`, anything else a `RuntimeError`.

use hexapod_env::EnvError;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::PyErr;

/// An env error as the matching Python exception.
pub fn env_err(e: EnvError) -> PyErr {
    let bad_input = matches!(
        e,
        EnvError::Config { .. }
            | EnvError::NonFiniteAction { .. }
            | EnvError::ActionSize { .. }
            | EnvError::BatchSize { .. }
            | EnvError::Gait(_)
    );
    if bad_input {
        PyValueError::new_err(e.to_string())
    } else {
        PyRuntimeError::new_err(e.to_string())
    }
}

/// Any other error whose cause is the caller's input (a config, a policy file).
pub fn value_err(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Any other error (I/O, evaluation).
pub fn runtime_err(e: impl std::fmt::Display) -> PyErr {
    PyRuntimeError::new_err(e.to_string())
}

/// A poisoned lock: an earlier call panicked while holding the env.
pub fn poisoned() -> PyErr {
    PyRuntimeError::new_err("the environment is unusable: an earlier call panicked")
}
