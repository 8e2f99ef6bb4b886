//! The valid files the mutants start from, written into one temporary folder per loader.
//!
//! The policy is the shipped walk policy and the config the walk recipe (both compiled in);
//! the checkpoint, the height map and the eval folder's terrain are made here, small enough
//! that ten thousand loads take seconds.

use hexapod_rl::checkpoint::save;
use hexapod_rl::{ActorArch, Sac, SacConfig};
use hexapod_terrain::{write_heightmap_files, Heightmap};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The shipped walk policy.
pub const POLICY: &[u8] = include_bytes!("../../../policies/walk/policy.safetensors");
/// The walk recipe.
pub const CONFIG: &str = include_str!("../../../configs/sac_walk_follow.toml");
const EVAL_JSON: &[u8] = include_bytes!("../fixtures/eval/eval.json");
const TRACE_CSV: &[u8] = include_bytes!("../fixtures/eval/trace.csv");
const OBSTACLE_JSON: &[u8] = include_bytes!("../fixtures/eval/obstacle.json");

/// Observation and action widths of the fixture checkpoint.
pub const CKPT_DIMS: (usize, usize) = (9, 3);

/// The SAC learner the fixture checkpoint holds (small networks).
pub fn checkpoint_sac() -> Result<Sac, String> {
    let cfg = SacConfig {
        actor: ActorArch::Mlp { hidden: vec![16, 16] },
        critic_hidden: vec![16, 16],
        seed: 11,
        ..SacConfig::default()
    };
    Sac::new(cfg, CKPT_DIMS.0, CKPT_DIMS.1, 1).map_err(|e| e.to_string())
}

/// A 33 × 49 height map of gentle waves (±20 mm).
pub fn heightmap() -> Result<Heightmap, String> {
    Heightmap::from_fn(33, 49, [0.0, 0.0], [0.8, 0.5], |x, y| 0.02 * (7.0 * x).sin() * (5.0 * y).cos())
        .map_err(|e| e.to_string())
}

/// A temporary folder, removed on drop.
#[derive(Debug)]
pub struct Fixtures {
    /// The folder.
    pub root: PathBuf,
}

impl Fixtures {
    /// Creates `<tmp>/hexapod-fuzz-<pid>-<tag>/` with every fixture in its own sub-folder.
    pub fn new(tag: &str) -> Result<Self, String> {
        let root = std::env::temp_dir().join(format!("hexapod-fuzz-{}-{tag}", std::process::id()));
        let f = Self { root };
        f.write().map_err(|e| format!("writing fixtures in {}: {e}", f.root.display()))?;
        Ok(f)
    }

    /// The sub-folder of one loader.
    pub fn dir(&self, loader: &str) -> PathBuf {
        self.root.join(loader)
    }

    fn write(&self) -> Result<(), String> {
        let put = |dir: &str, name: &str, bytes: &[u8]| -> Result<(), String> {
            let d = self.dir(dir);
            std::fs::create_dir_all(&d).map_err(|e| e.to_string())?;
            std::fs::write(d.join(name), bytes).map_err(|e| e.to_string())
        };
        put("policy", "policy.safetensors", POLICY)?;
        put("config", "config.toml", CONFIG.as_bytes())?;
        std::fs::create_dir_all(self.dir("checkpoint")).map_err(|e| e.to_string())?;
        let meta = HashMap::from([("step".to_string(), "1000".to_string())]);
        save(&self.dir("checkpoint").join("ckpt.safetensors"), &[&checkpoint_sac()?], meta)
            .map_err(|e| e.to_string())?;
        let map = heightmap()?;
        for d in ["heightmap", "sidecar"] {
            std::fs::create_dir_all(self.dir(d)).map_err(|e| e.to_string())?;
            write_heightmap_files(&map, &self.dir(d).join("map.png")).map_err(|e| e.to_string())?;
        }
        std::fs::create_dir_all(self.dir("eval")).map_err(|e| e.to_string())?;
        write_heightmap_files(&map, &self.dir("eval").join("terrain.png")).map_err(|e| e.to_string())?;
        put("eval", "eval.json", EVAL_JSON)?;
        put("eval", "trace.csv", TRACE_CSV)?;
        put("eval", "obstacle.json", OBSTACLE_JSON)
    }
}

impl Drop for Fixtures {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.root);
    }
}

/// Reads one fixture file (for the mutation source).
pub fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}
