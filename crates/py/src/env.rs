//! `hexapod._native.Env`: one [`HexapodEnv`] behind a lock, stepped with the GIL released.

use std::sync::Mutex;

use hexapod_env::HexapodEnv;
use pyo3::prelude::*;

use crate::buffers::{read, write};
use crate::episode::Recorder;
use crate::errors::{env_err, poisoned, runtime_err, value_err};
use crate::{bounds, config, info};

struct State {
    env: HexapodEnv,
    recorder: Recorder,
}

/// What a step hands back to Python.
struct Stepped {
    obs: Vec<f32>,
    info: Vec<f64>,
    reward: f64,
    terminated: bool,
    truncated: bool,
    metrics: Option<String>,
}

/// One environment. The Python wrapper (`hexapod.HexapodEnv`) owns the NumPy arrays.
#[pyclass(module = "hexapod._native", name = "Env", frozen)]
pub struct PyEnv {
    state: Mutex<State>,
    obs_dim: usize,
    dt: f64,
    max_steps: usize,
    config_json: String,
    layout: Vec<(String, usize, usize, String)>,
    bounds: (Vec<f32>, Vec<f32>),
}

impl PyEnv {
    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, State>> {
        self.state.lock().map_err(|_| poisoned())
    }
}

#[pymethods]
impl PyEnv {
    /// Build the env from a JSON object of env config keys (the TOML `[env]` table's names).
    #[new]
    fn new(py: Python<'_>, config_json: &str) -> PyResult<Self> {
        let cfg = config::env_config_from_json(config_json).map_err(value_err)?;
        let env = py.detach(|| HexapodEnv::new(cfg)).map_err(env_err)?;
        let l = env.layout();
        let layout = l
            .slices
            .iter()
            .map(|s| (s.name.to_string(), s.range.start, s.range.end, s.group.to_string()))
            .collect();
        Ok(Self {
            obs_dim: env.obs_dim(),
            dt: env.dt(),
            max_steps: env.max_steps(),
            config_json: config::env_config_json(env.config()),
            bounds: bounds::bounds(&env),
            layout,
            state: Mutex::new(State { env, recorder: Recorder::default() }),
        })
    }

    /// Observation width.
    #[getter]
    fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    /// Control period [s].
    #[getter]
    fn dt(&self) -> f64 {
        self.dt
    }

    /// Episode length [control steps] (`truncated` after it).
    #[getter]
    fn max_steps(&self) -> usize {
        self.max_steps
    }

    /// The resolved config (every key, defaults filled in) as JSON.
    fn config_json(&self) -> String {
        self.config_json.clone()
    }

    /// The observation's slices: `(name, start, end, group)`.
    fn layout(&self) -> Vec<(String, usize, usize, String)> {
        self.layout.clone()
    }

    /// Per-entry observation bounds `(low, high)`.
    fn bounds(&self) -> (Vec<f32>, Vec<f32>) {
        self.bounds.clone()
    }

    /// Start the episode of `seed`; the first observation goes into `obs` (float32, obs_dim).
    fn reset(&self, py: Python<'_>, seed: u64, obs: &Bound<'_, PyAny>) -> PyResult<()> {
        let first = py.detach(|| {
            let mut s = self.lock()?;
            let mut o = vec![0.0; self.obs_dim];
            let State { env, recorder } = &mut *s;
            env.reset_into(seed, &mut o).map_err(env_err)?;
            recorder.start(env);
            Ok::<_, PyErr>(o)
        })?;
        write(obs, &first, "observation")
    }

    /// Apply `action` (float32, 18); write the next observation into `obs` and the step's
    /// measurements into `info` (float64, one entry per `info_keys()`). Returns `(reward,
    /// terminated, truncated, metrics)`, `metrics` the episode's evaluator metrics as JSON on
    /// the step that ends it, else `None`.
    fn step(
        &self,
        py: Python<'_>,
        action: &Bound<'_, PyAny>,
        obs: &Bound<'_, PyAny>,
        info: &Bound<'_, PyAny>,
    ) -> PyResult<(f64, bool, bool, Option<String>)> {
        let action: Vec<f32> = read(action)?;
        let s = py.detach(|| step_locked(&mut *self.lock()?, &action, self.obs_dim))?;
        write(obs, &s.obs, "observation")?;
        write(info, &s.info, "info")?;
        Ok((s.reward, s.terminated, s.truncated, s.metrics))
    }
}

fn step_locked(s: &mut State, action: &[f32], obs_dim: usize) -> PyResult<Stepped> {
    let mut obs = vec![0.0; obs_dim];
    let r = s.env.step_into(action, &mut obs).map_err(env_err)?;
    let mut row = vec![0.0; info::width()];
    info::row(&r.info, &mut row);
    s.recorder.record(&r.info, r.reward);
    let metrics = if r.terminated || r.truncated {
        Some(s.recorder.finish(&s.env, r.terminated).map_err(runtime_err)?)
    } else {
        None
    };
    Ok(Stepped {
        obs,
        info: row,
        reward: r.reward,
        terminated: r.terminated,
        truncated: r.truncated,
        metrics,
    })
}
