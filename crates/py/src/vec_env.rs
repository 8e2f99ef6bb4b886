//! `hexapod._native.VecEnv`: the Rust [`VecEnv`] (its own worker threads, auto-reset in the same
//! step), stepped with the GIL released: one Python call per batched step, no Python per env.

use std::sync::Mutex;

use hexapod_env::vec_env::VecStep;
use hexapod_env::VecEnv;
use pyo3::prelude::*;

use crate::buffers::{read, write};
use crate::errors::{env_err, poisoned, value_err};
use crate::{bounds, config, info};

struct State {
    envs: VecEnv,
    out: VecStep,
    /// Per-env reward in float64 (`VecStep::reward` is float32), 0/1 flags, info rows.
    reward: Vec<f64>,
    terminated: Vec<u8>,
    truncated: Vec<u8>,
    info: Vec<f64>,
}

/// A batch of envs with one config.
#[pyclass(module = "hexapod._native", name = "VecEnv", frozen)]
pub struct PyVecEnv {
    state: Mutex<State>,
    num_envs: usize,
    obs_dim: usize,
    dt: f64,
    max_steps: usize,
    config_json: String,
    bounds: (Vec<f32>, Vec<f32>),
}

#[pymethods]
impl PyVecEnv {
    /// `num_envs` envs from a JSON config (as `Env`), stepped on `threads` threads.
    #[new]
    fn new(py: Python<'_>, config_json: &str, num_envs: usize, threads: usize) -> PyResult<Self> {
        if num_envs == 0 {
            return Err(value_err("num_envs must be at least 1"));
        }
        let cfg = config::env_config_from_json(config_json).map_err(value_err)?;
        let envs = py.detach(|| VecEnv::new(&cfg, num_envs, threads)).map_err(env_err)?;
        let first = envs.first();
        let n = envs.len();
        Ok(Self {
            num_envs: n,
            obs_dim: envs.obs_dim(),
            dt: first.dt(),
            max_steps: first.max_steps(),
            config_json: config::env_config_json(first.config()),
            bounds: bounds::bounds(first),
            state: Mutex::new(State {
                envs,
                out: VecStep::default(),
                reward: vec![0.0; n],
                terminated: vec![0; n],
                truncated: vec![0; n],
                info: vec![0.0; n * info::width()],
            }),
        })
    }

    /// Number of envs.
    #[getter]
    fn num_envs(&self) -> usize {
        self.num_envs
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

    /// Episode length [control steps].
    #[getter]
    fn max_steps(&self) -> usize {
        self.max_steps
    }

    /// The resolved config as JSON.
    fn config_json(&self) -> String {
        self.config_json.clone()
    }

    /// Per-entry observation bounds `(low, high)`.
    fn bounds(&self) -> (Vec<f32>, Vec<f32>) {
        self.bounds.clone()
    }

    /// Reset every env: env i's k-th episode is seeded `episode_seed(seed, i, k)`. First
    /// observations into `obs` (float32, num_envs × obs_dim).
    fn reset(&self, py: Python<'_>, seed: u64, obs: &Bound<'_, PyAny>) -> PyResult<()> {
        let first = py.detach(|| {
            let mut s = self.state.lock().map_err(|_| poisoned())?;
            let mut o = vec![0.0; self.num_envs * self.obs_dim];
            s.envs.reset(seed, &mut o).map_err(env_err)?;
            Ok::<_, PyErr>(o)
        })?;
        write(obs, &first, "observation")
    }

    /// Step every env with its row of `actions` (float32, num_envs × 18). Ended episodes are
    /// reset in the same call: `obs` gets the new episode's first observation, `final_obs` the
    /// ended one's last. `reward` float64, `terminated`/`truncated` uint8 (num_envs each), `info`
    /// float64 (num_envs × len(info_keys())).
    #[allow(clippy::too_many_arguments)]
    fn step(
        &self,
        py: Python<'_>,
        actions: &Bound<'_, PyAny>,
        obs: &Bound<'_, PyAny>,
        final_obs: &Bound<'_, PyAny>,
        reward: &Bound<'_, PyAny>,
        terminated: &Bound<'_, PyAny>,
        truncated: &Bound<'_, PyAny>,
        info: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let actions: Vec<f32> = read(actions)?;
        let r = py.detach(|| {
            let mut s = self.state.lock().map_err(|_| poisoned())?;
            step_locked(&mut s, &actions).map_err(env_err)?;
            Ok::<_, PyErr>(Batch {
                obs: s.out.obs.clone(),
                final_obs: s.out.final_obs.clone(),
                reward: s.reward.clone(),
                terminated: s.terminated.clone(),
                truncated: s.truncated.clone(),
                info: s.info.clone(),
            })
        })?;
        write(obs, &r.obs, "observation")?;
        write(final_obs, &r.final_obs, "final observation")?;
        write(reward, &r.reward, "reward")?;
        write(terminated, &r.terminated, "terminated")?;
        write(truncated, &r.truncated, "truncated")?;
        write(info, &r.info, "info")
    }
}

/// One batched step's outputs, copied out of the lock before the GIL is taken back.
struct Batch {
    obs: Vec<f32>,
    final_obs: Vec<f32>,
    reward: Vec<f64>,
    terminated: Vec<u8>,
    truncated: Vec<u8>,
    info: Vec<f64>,
}

fn step_locked(s: &mut State, actions: &[f32]) -> Result<(), hexapod_env::EnvError> {
    let State { envs, out, reward, terminated, truncated, info } = s;
    envs.step(actions, out)?;
    let w = info::width();
    for (k, i) in out.info.iter().enumerate() {
        reward[k] = i.terms.total;
        terminated[k] = u8::from(out.terminated[k]);
        truncated[k] = u8::from(out.truncated[k]);
        info::row(i, &mut info[k * w..(k + 1) * w]);
    }
    Ok(())
}
