//! The scripted pit reflex (or the plain tripod) on a gait of any stride, period and step height:
//! how the step length changes pit entries and the walk (docs/experiments/pit.md, EXP-pit-13). One
//! JSON line per call, summed over the episodes.
//! `cargo run --release -p hexapod-train --example gait_probe -- TASK SEED EPISODES STRIDE PERIOD STEP_HEIGHT [tripod]`

use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::{EnvConfig, TaskKind};
use hexapod_sim::gait::TripodParams;
use hexapod_train::evaluate::{evaluate, PriorController};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().collect();
    if a.len() < 7 {
        return Err("usage: gait_probe TASK SEED EPISODES STRIDE PERIOD STEP_HEIGHT [tripod]".into());
    }
    let task = TaskKind::parse(&a[1]).ok_or("unknown task")?;
    let (seed, episodes): (u64, usize) = (a[2].parse()?, a[3].parse()?);
    let gait = TripodParams {
        stride: a[4].parse()?,
        period: a[5].parse()?,
        step_height: a[6].parse()?,
        // HEXAPOD_PROBE_REACH=0.03: the front feet reach 3 cm down early in stance.
        reach: std::env::var("HEXAPOD_PROBE_REACH").map_or(Ok(0.0), |s| s.parse())?,
        ..TripodParams::fast()
    };
    gait.validate()?;
    let reflex = a.get(7).is_none_or(|s| s != "tripod");
    let cfg = EnvConfig {
        task,
        gait_prior: GaitPriorConfig { enabled: true, reflex, gait: gait.clone(), ..Default::default() },
        // HEXAPOD_PROBE_FLAT=1: the task's scoring on flat ground (what the relief adds).
        terrain: std::env::var_os("HEXAPOD_PROBE_FLAT")
            .map(|_| hexapod_terrain::TerrainSpec::default_for(hexapod_terrain::TerrainKind::Flat)),
        ..EnvConfig::default()
    };
    let (file, _) = evaluate(&cfg, &mut PriorController { name: "probe".into() }, seed, episodes)?;
    let get = |k: &str| file.summary.get(k).and_then(|x| x.sum.or(x.mean)).unwrap_or(f64::NAN);
    let entry_list: Vec<usize> =
        file.episodes.iter().enumerate().filter(|(_, e)| e.pit_entries > 0).map(|(i, _)| i).collect();
    let entry_episodes = entry_list.len();
    let line = serde_json::json!({
        "task": a[1], "seed": seed, "entry_list": entry_list, "stride": gait.stride, "period": gait.period, "step_height": gait.step_height, "reach": gait.reach,
        "reflex": reflex, "success": get("success"), "pit_entries": get("pit_entries"),
        "entry_episodes": entry_episodes, "passed": get("passed_obstacle"), "falls": get("falls"),
        "speed_mps": get("mean_speed_mps"), "lateral_max_m": get("lateral_deviation_max_m"),
        "vertical_std_mm": get("vertical_std_mm"), "pitch_std_rad": get("pitch_std_rad"),
    });
    println!("{line}");
    Ok(())
}
