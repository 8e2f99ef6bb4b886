//! `hexapod gait`: the scripted tripod gait on flat ground, summarised as JSON.

use anyhow::{anyhow, Result};
use hexapod_sim::gait::{TripodGait, TripodParams};
use hexapod_sim::kinematics::neutral_pose;
use hexapod_sim::mjcf::{scene_xml, Ground, PhysicsOptions};
use hexapod_sim::robot::RobotSpec;
use hexapod_sim::rollout::{walk, WalkStats};
use hexapod_sim::Sim;

/// Gait presets selectable by name.
pub fn preset(name: &str) -> Result<TripodParams> {
    match name {
        "stock" => Ok(TripodParams::default()),
        "fast" => Ok(TripodParams::fast()),
        "short" => Ok(TripodParams::short_step()),
        "brisk" => Ok(TripodParams::brisk()),
        other => Err(anyhow!("unknown gait preset `{other}` (expected stock, fast, short or brisk)")),
    }
}

/// Walk the tripod gait for `seconds` on flat ground.
pub fn run(params: TripodParams, seconds: f64) -> Result<WalkStats> {
    params.validate().map_err(|e| anyhow!(e))?;
    if !(0.0..=600.0).contains(&seconds) {
        return Err(anyhow!("--seconds {seconds} outside [0, 600]"));
    }
    let spec = RobotSpec::jethexa();
    let mut sim = Sim::from_xml(&scene_xml(&spec, &Ground::Plane, &PhysicsOptions::default())?)?;
    let q = neutral_pose(&spec)?;
    sim.place([0.0, 0.0, spec.stance_height + 0.002], 0.0, &q);
    let gait = TripodGait::new(spec, params);
    Ok(walk(&mut sim, &gait, seconds)?)
}
