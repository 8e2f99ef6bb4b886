//! Evaluation folders and training curves on disk, as `hexapod eval --out-dir` writes them and
//! `hexapod report` / `hexapod demo` read them.
//!
//! An eval folder holds `eval.json` (the [`EvalFile`]), `trace.csv` (episode 0; episode k in
//! `trace_k.csv`), `terrain.png` + `terrain.json` (+ preview) with episode 0's height map, and
//! `obstacle.json`. A training-curve folder is a run folder (or a shipped copy of its
//! `scalars.csv` and `config.toml`).

use std::path::Path;

use hexapod_eval::figures::{AlgoCurves, HeightGrid, SeedCurve};
use hexapod_eval::report::EvalRun;
use hexapod_eval::{EvalFile, Obstacle, Trace};
use hexapod_terrain::{read_heightmap, write_heightmap_files, Heightmap};

use crate::config::TrainConfig;
use crate::evaluate::{obstacle_of, Episode};
use crate::TrainError;

fn write_text(path: &Path, text: &str) -> Result<(), TrainError> {
    Ok(hexapod_eval::io::write_atomic(path, text.as_bytes())?)
}

/// Write an eval folder.
pub fn write_eval_dir(dir: &Path, file: &EvalFile, eps: &[Episode]) -> Result<(), TrainError> {
    std::fs::create_dir_all(dir).map_err(|e| TrainError::io(dir, e))?;
    file.write(&dir.join("eval.json"))?;
    for (k, ep) in eps.iter().enumerate() {
        let name = if k == 0 { "trace.csv".to_string() } else { format!("trace_{k}.csv") };
        ep.trace.write_csv(&dir.join(name))?;
    }
    if let Some(ep) = eps.first() {
        write_heightmap_files(&ep.terrain.heightmap, &dir.join("terrain.png"))
            .map_err(|e| TrainError::Serialize(e.to_string()))?;
        let obstacle = serde_json::to_string_pretty(&obstacle_of(&ep.terrain))
            .map_err(|e| TrainError::Serialize(e.to_string()))?;
        write_text(&dir.join("obstacle.json"), &obstacle)?;
    }
    Ok(())
}

/// The figure grid of a height map.
pub fn height_grid(map: &Heightmap) -> HeightGrid {
    let [hx, hy] = map.half_size();
    HeightGrid {
        rows: map.rows(),
        cols: map.cols(),
        half_x: hx,
        half_y: hy,
        centre: map.centre(),
        z: map.heights().to_vec(),
    }
}

/// Read an eval folder; `label` defaults to the controller's name.
pub fn read_eval_dir(dir: &Path, label: Option<String>) -> Result<EvalRun, TrainError> {
    let eval = EvalFile::read(&dir.join("eval.json"))?;
    let trace_path = dir.join("trace.csv");
    let trace = if trace_path.is_file() { Some(Trace::read_csv(&trace_path)?) } else { None };
    let terrain_path = dir.join("terrain.png");
    let terrain = if terrain_path.is_file() {
        Some(height_grid(&read_heightmap(&terrain_path).map_err(|e| TrainError::Serialize(e.to_string()))?))
    } else {
        None
    };
    let obstacle_path = dir.join("obstacle.json");
    let obstacle = if obstacle_path.is_file() {
        let text = std::fs::read_to_string(&obstacle_path).map_err(|e| TrainError::io(&obstacle_path, e))?;
        serde_json::from_str(&text)
            .map_err(|e| TrainError::Config { path: obstacle_path.clone(), reason: e.to_string() })?
    } else {
        Obstacle::None
    };
    let label = label.or_else(|| eval.controller.clone()).unwrap_or_else(|| eval.policy.clone());
    Ok(EvalRun { label, eval, trace, terrain, obstacle })
}

/// One training run's episode-return curve for Fig. 8, labelled with its algorithm (plus
/// "+ gait prior", "+ gait prior + terrain following" or "+ shaping" when it is not the paper's
/// setup) and its seed (from `config.toml`). `None` for runs Fig. 8 does not compare: other tasks,
/// and runs started from another run's agent (`init_from`), whose curves do not start from scratch.
pub fn read_training_curve(dir: &Path) -> Result<Option<(String, SeedCurve)>, TrainError> {
    let cfg = TrainConfig::load(&dir.join("config.toml"))?;
    if cfg.env.task != hexapod_env::TaskKind::Walk || cfg.init_from.is_some() {
        return Ok(None);
    }
    let rows = hexapod_log::read_csv_scalars(&dir.join(hexapod_log::CSV_FILE_NAME))?;
    let points = rows
        .into_iter()
        .filter(|(_, tag, _)| tag == "charts/episode_return")
        .map(|(s, _, v)| (s as f64, v))
        .collect();
    let mut label = cfg.algo.name().to_uppercase();
    let r = &cfg.env.reward;
    let shaped = r.action_rate > 0.0
        || r.power > 0.0
        || r.vertical_velocity > 0.0
        || r.height_rate > 0.0
        || r.lateral_velocity > 0.0;
    if cfg.env.gait_prior.enabled {
        label.push_str(" + gait prior");
        if cfg.env.gait_prior.terrain_follow {
            label.push_str(" + terrain following");
        }
    } else if shaped || cfg.env.obs.prev_action {
        label.push_str(" + shaping");
    }
    Ok(Some((label, SeedCurve { seed: cfg.seed, points })))
}

/// Group curves by algorithm.
pub fn group_curves(curves: Vec<(String, SeedCurve)>) -> Vec<AlgoCurves> {
    let mut out: Vec<AlgoCurves> = Vec::new();
    for (algo, c) in curves {
        match out.iter_mut().find(|a| a.algo == algo) {
            Some(a) => a.seeds.push(c),
            None => out.push(AlgoCurves { algo, seeds: vec![c] }),
        }
    }
    out
}
