//! `hexapod demo`: the first thing a new user runs.

use std::path::Path;

use anyhow::{Context, Result};
use hexapod_sim::gait::TripodParams;
use serde_json::json;

use crate::cmd_gait;
use crate::fsutil::write_atomic;

/// Walk both tripod presets on flat ground and write their summaries under `out`.
pub fn run(out: &Path) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create `{}`", out.display()))?;
    let mut rows = Vec::new();
    for (name, p) in [("stock", TripodParams::default()), ("fast", TripodParams::fast())] {
        let s = cmd_gait::run(p.clone(), 10.0)?;
        println!(
            "tripod gait `{name}` on flat ground: {:.3} m/s (nominal {:.3}), drift {:.3} m, roll/pitch std {:.4}/{:.4} rad, falls {}",
            s.mean_speed_mps, s.nominal_speed_mps, s.lateral_drift_m, s.roll_std_rad, s.pitch_std_rad, s.falls
        );
        rows.push(json!({"preset": name, "params": p, "stats": s}));
    }
    let path = out.join("tripod_flat.json");
    write_atomic(&path, serde_json::to_string_pretty(&rows)?.as_bytes())?;
    println!("demo results written to {}", path.display());
    Ok(())
}
