//! How sharply can a gait-prior policy turn? Runs [`hexapod_env::steering::measure_turn`] for a few
//! differential strides (left, right stride scale; negative walks that side backwards) at each coxa
//! residual half-range, with the prior configs' 0.15 rad femur/tibia residuals, on the walk terrain
//! of seed 7, measuring from 1.5 s of a 6 s episode. Prints one JSON line per row.
//! `cargo run --release -p hexapod-env --example turn_probe [-- coxa_scale ...]` (default 0.25 0.4 0.6).

use hexapod_env::config::ActionConfig;
use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::steering::measure_turn;
use hexapod_env::{EnvConfig, TaskKind};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scales: Vec<f64> = std::env::args().skip(1).map(|s| s.parse()).collect::<Result<_, _>>()?;
    let scales = if scales.is_empty() { vec![0.25, 0.4, 0.6] } else { scales };
    let strides = [[1.0, 1.0], [0.5, 1.0], [0.0, 1.0], [-0.5, 1.0], [-1.0, 1.0], [0.0, 0.0], [0.3, 0.3]];
    for &coxa_scale in &scales {
        for &stride_scale in &strides {
            let cfg = EnvConfig {
                task: TaskKind::Walk,
                gait_prior: GaitPriorConfig { enabled: true, ..Default::default() },
                action: ActionConfig { coxa_scale, femur_scale: 0.15, tibia_scale: 0.15 },
                episode_seconds: Some(6.0),
                ..Default::default()
            };
            let m = measure_turn(cfg, 7, stride_scale, 1.5)?;
            println!("{{\"coxa_scale\":{coxa_scale},\"measure\":{}}}", serde_json::to_string(&m)?);
        }
    }
    Ok(())
}
