//! `hexapod bench timestep`: the stability/speed trade-off behind the 2 ms timestep.

use std::time::Instant;

use anyhow::Result;
use hexapod_sim::gait::{TripodGait, TripodParams};
use hexapod_sim::kinematics::neutral_pose;
use hexapod_sim::mjcf::{scene_xml, Ground, PhysicsOptions};
use hexapod_sim::robot::RobotSpec;
use hexapod_sim::rollout::walk;
use hexapod_sim::Sim;
use serde_json::json;

/// For each timestep × integrator: the fast gait's 10 s walk and the physics rate.
pub fn run() -> Result<serde_json::Value> {
    let spec = RobotSpec::jethexa();
    let mut rows = Vec::new();
    for integrator in ["implicitfast", "Euler", "RK4"] {
        for dt in [0.0005, 0.001, 0.002, 0.004, 0.005, 0.01, 0.02] {
            let opts = PhysicsOptions { timestep: dt, integrator, fixed_base: false };
            let mut sim = Sim::from_xml(&scene_xml(&spec, &Ground::Plane, &opts)?)?;
            sim.place([0.0, 0.0, spec.stance_height + 0.002], 0.0, &neutral_pose(&spec)?);
            let gait = TripodGait::new(spec.clone(), TripodParams::fast());
            let t0 = Instant::now();
            let s = walk(&mut sim, &gait, 10.0)?;
            let wall = t0.elapsed().as_secs_f64();
            rows.push(json!({
                "integrator": integrator, "timestep_s": dt,
                "mean_speed_mps": s.mean_speed_mps, "falls": s.falls,
                "diverged": sim.diverged(), "peak_joint_speed_radps": s.peak_joint_speed_radps,
                "roll_std_rad": s.roll_std_rad,
                "physics_steps_per_s": s.seconds / dt / wall,
                "sim_seconds_per_wall_second": s.seconds / wall,
            }));
        }
    }
    Ok(json!({"gait": TripodParams::fast(), "runs": rows}))
}
