//! `hexapod._native.Policy`: a shipped or trained policy file, acting deterministically (the
//! mean action, as `hexapod eval` runs it).

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use hexapod_rl::export::ExportedPolicy;
use hexapod_rl::Policy;
use pyo3::prelude::*;

use crate::buffers::{read, write};
use crate::errors::{poisoned, value_err};

/// The policy file of a shipped-policy or run folder (or the file itself), looked up in the
/// order `hexapod eval --policy` uses.
pub fn policy_file(p: &Path) -> Result<PathBuf, String> {
    if p.is_file() {
        return Ok(p.to_path_buf());
    }
    ["policy.safetensors", "policy_best.safetensors", "policy_last.safetensors"]
        .iter()
        .map(|name| p.join(name))
        .find(|f| f.is_file())
        .ok_or_else(|| {
            format!("no policy in `{}` (expected policy.safetensors or policy_best.safetensors)", p.display())
        })
}

/// A loaded policy.
#[pyclass(module = "hexapod._native", name = "Policy", frozen)]
pub struct PyPolicy {
    policy: Mutex<ExportedPolicy>,
    path: PathBuf,
    obs_dim: usize,
    act_dim: usize,
    memory: bool,
    algo: String,
    env_json: Option<String>,
}

#[pymethods]
impl PyPolicy {
    /// Load the policy in folder or file `path`.
    #[new]
    fn new(path: PathBuf) -> PyResult<Self> {
        let file = policy_file(&path).map_err(value_err)?;
        let policy =
            ExportedPolicy::load(&file).map_err(|e| value_err(format!("`{}`: {e}", file.display())))?;
        let m = &policy.meta;
        Ok(Self {
            // A history policy takes one frame per call and keeps the window itself.
            obs_dim: policy.frame_dim(),
            act_dim: m.act_dim,
            memory: m.history.is_some(),
            algo: m.algo.clone(),
            env_json: m.extra.get("env").map(|v| v.to_string()),
            path: file,
            policy: Mutex::new(policy),
        })
    }

    /// The policy file.
    #[getter]
    fn path(&self) -> PathBuf {
        self.path.clone()
    }

    /// Observation width it reads per call: the env's observation (for a history policy the
    /// current frame; the window of past frames is kept inside).
    #[getter]
    fn obs_dim(&self) -> usize {
        self.obs_dim
    }

    /// Whether the actor keeps a window of past observations (cleared by `reset`).
    #[getter]
    fn memory(&self) -> bool {
        self.memory
    }

    /// Action width it writes.
    #[getter]
    fn act_dim(&self) -> usize {
        self.act_dim
    }

    /// Algorithm that trained it (`sac`, `td3`, `ppo`).
    #[getter]
    fn algo(&self) -> String {
        self.algo.clone()
    }

    /// The env config it was trained with (JSON), as recorded in the file; `None` if absent.
    fn env_config_json(&self) -> Option<String> {
        self.env_json.clone()
    }

    /// Deterministic actions for `n` observations: `obs` float32 (n × obs_dim) → `out` float32
    /// (n × act_dim).
    fn act(&self, py: Python<'_>, obs: &Bound<'_, PyAny>, out: &Bound<'_, PyAny>, n: usize) -> PyResult<()> {
        let obs: Vec<f32> = read(obs)?;
        if n == 0 || obs.len() != n * self.obs_dim {
            return Err(value_err(format!(
                "observation has {} values, expected {n} × {} (the policy's observation width)",
                obs.len(),
                self.obs_dim
            )));
        }
        let actions = py.detach(|| {
            let mut p = self.policy.lock().map_err(|_| poisoned())?;
            let mut a = vec![0.0; n * self.act_dim];
            p.act_deterministic(&obs, n, &mut a);
            Ok::<_, PyErr>(a)
        })?;
        write(out, &actions, "action")
    }

    /// Forget the episode so far: an actor over a window of past observations restarts from
    /// an empty window (zeros before the next observation, as `hexapod eval` at each episode
    /// start); a no-op for a memoryless actor.
    fn reset(&self, py: Python<'_>) -> PyResult<()> {
        py.detach(|| {
            self.policy.lock().map_err(|_| poisoned())?.reset_memory();
            Ok(())
        })
    }
}
