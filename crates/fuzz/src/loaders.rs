//! Every loader, as: the folder of its valid files, which of them a mutant may change, and a
//! load that returns a fingerprint of what was loaded (equal fingerprints: equal contents).

use crate::fixtures::{checkpoint_sac, Fixtures};
use hexapod_rl::checkpoint::{load, Checkpoint, TensorWriter};
use hexapod_rl::ExportedPolicy;
use hexapod_terrain::read_heightmap;
use hexapod_train::artifacts::read_eval_dir;
use hexapod_train::TrainConfig;
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};

/// What one load of a mutant gave.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// An error (its message).
    Rejected(String),
    /// Loaded, with the original's contents.
    Same,
    /// Loaded, with other contents.
    Changed,
}

type LoadFn = Box<dyn Fn(&Path) -> Result<String, String>>;

/// One loader under test.
pub struct Loader {
    /// Name (`policy`, `checkpoint`, `heightmap_png`, `heightmap_sidecar`, `eval_folder`, `config`).
    pub name: &'static str,
    /// Whether the file holds weights: then a load with changed contents is a failure.
    pub holds_weights: bool,
    /// The loader's folder.
    pub dir: PathBuf,
    /// Files a mutant may change (one per mutant).
    pub files: Vec<&'static str>,
    load: LoadFn,
    original: String,
}

impl Loader {
    fn new(
        name: &'static str,
        holds_weights: bool,
        dir: PathBuf,
        files: Vec<&'static str>,
        load: LoadFn,
    ) -> Result<Self, String> {
        let original = load(&dir).map_err(|e| format!("{name}: the valid fixture does not load: {e}"))?;
        Ok(Self { name, holds_weights, dir, files, load, original })
    }

    /// Loads the folder as it is now and compares with the original.
    pub fn verdict(&self) -> Verdict {
        match (self.load)(&self.dir) {
            Err(e) => Verdict::Rejected(e),
            Ok(f) if f == self.original => Verdict::Same,
            Ok(_) => Verdict::Changed,
        }
    }
}

fn fingerprint(v: &impl std::fmt::Debug) -> String {
    let mut h = DefaultHasher::new();
    format!("{v:?}").hash(&mut h);
    format!("{:016x}", h.finish())
}

fn policy(dir: &Path) -> Result<String, String> {
    let p = ExportedPolicy::load(&dir.join("policy.safetensors")).map_err(|e| e.to_string())?;
    let mut w = TensorWriter::default();
    w.network("actor", &p.actor);
    if let Some(n) = &p.norm {
        n.save(&mut w);
    }
    w.metadata.insert("policy".into(), serde_json::to_string(&p.meta).map_err(|e| e.to_string())?);
    Ok(w.digest())
}

fn checkpoint(dir: &Path) -> Result<String, String> {
    let mut sac = checkpoint_sac()?;
    let meta = load(&dir.join("ckpt.safetensors"), &mut [&mut sac]).map_err(|e| e.to_string())?;
    let mut w = TensorWriter::default();
    w.metadata = meta;
    sac.save(&mut w);
    Ok(w.digest())
}

fn heightmap(dir: &Path) -> Result<String, String> {
    let m = read_heightmap(&dir.join("map.png")).map_err(|e| e.to_string())?;
    let bits: Vec<u64> = m.heights().iter().map(|h| h.to_bits()).collect();
    Ok(fingerprint(&(m.rows(), m.cols(), m.centre(), m.half_size(), bits)))
}

fn eval_folder(dir: &Path) -> Result<String, String> {
    read_eval_dir(dir, None).map(|r| fingerprint(&r)).map_err(|e| e.to_string())
}

fn config(dir: &Path) -> Result<String, String> {
    TrainConfig::load(&dir.join("config.toml")).map(|c| fingerprint(&c)).map_err(|e| e.to_string())
}

/// Every loader, over the fixtures in `fx`.
pub fn all_loaders(fx: &Fixtures) -> Result<Vec<Loader>, String> {
    let eval_files = vec!["eval.json", "trace.csv", "terrain.png", "terrain.json", "obstacle.json"];
    Ok(vec![
        Loader::new("policy", true, fx.dir("policy"), vec!["policy.safetensors"], Box::new(policy))?,
        Loader::new(
            "checkpoint",
            true,
            fx.dir("checkpoint"),
            vec!["ckpt.safetensors"],
            Box::new(checkpoint),
        )?,
        Loader::new("heightmap_png", false, fx.dir("heightmap"), vec!["map.png"], Box::new(heightmap))?,
        Loader::new("heightmap_sidecar", false, fx.dir("sidecar"), vec!["map.json"], Box::new(heightmap))?,
        Loader::new("eval_folder", false, fx.dir("eval"), eval_files, Box::new(eval_folder))?,
        Loader::new("config", false, fx.dir("config"), vec!["config.toml"], Box::new(config))?,
    ])
}
