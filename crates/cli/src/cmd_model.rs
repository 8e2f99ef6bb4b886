//! `hexapod model export|info|servo`.

use std::path::Path;

use anyhow::Result;
use hexapod_sim::kinematics::neutral_pose;
use hexapod_sim::mjcf::{scene_xml, Ground, PhysicsOptions};
use hexapod_sim::robot::{JointKind, LegId, RobotSpec};
use hexapod_sim::servo_response::step_response;
use hexapod_sim::Sim;
use serde_json::json;

use crate::fsutil::write_atomic;

/// Write the flat-ground scene MJCF; it is loaded back before the file is replaced.
pub fn export(out: &Path) -> Result<()> {
    let spec = RobotSpec::jethexa();
    let xml = scene_xml(&spec, &Ground::Plane, &PhysicsOptions::default())?;
    Sim::from_xml(&xml)?; // never ship a model MuJoCo rejects
    write_atomic(out, xml.as_bytes())?;
    eprintln!("wrote {}", out.display());
    Ok(())
}

/// Model facts as JSON: masses, joints with anchors and ranges, actuator limits, sensors.
pub fn info() -> Result<serde_json::Value> {
    let spec = RobotSpec::jethexa();
    let opts = PhysicsOptions::default();
    let sim = Sim::from_xml(&scene_xml(&spec, &Ground::Plane, &opts)?)?;
    let q0 = neutral_pose(&spec)?;
    let mut joints = Vec::new();
    for (i, leg) in spec.legs.iter().enumerate() {
        for (k, kind) in JointKind::ALL.iter().enumerate() {
            let r = spec.range(*kind);
            joints.push(json!({
                "name": RobotSpec::joint_name(leg.id, *kind),
                "leg": leg.id, "kind": kind,
                "range_rad": [r.lo, r.hi],
                "neutral_rad": q0[3 * i + k],
            }));
        }
    }
    let legs: Vec<_> = spec
        .legs
        .iter()
        .map(|l| json!({"leg": l.id, "coxa_pos_m": l.hip, "rest_yaw_rad": l.rest_yaw}))
        .collect();
    let s = &spec.servo;
    let mass: f64 = sim.model().body_mass().iter().sum();
    Ok(json!({
        "total_mass_kg": mass,
        "timestep_s": opts.timestep,
        "integrator": opts.integrator,
        "legs": legs,
        "links_m": {"coxa": spec.coxa.length, "femur": spec.femur.length, "tibia": spec.tibia.length},
        "joints": joints,
        "actuators": {
            "count": sim.model().ffi().nu, "type": "position",
            "kp_nm_per_rad": s.kp, "kv_nms_per_rad": s.kv,
            "forcerange_nm": [-s.stall_torque, s.stall_torque],
            "back_emf_damping_nms_per_rad": s.back_emf_damping(),
            "no_load_speed_radps": s.no_load_speed,
        },
        "sensors": {"imu": ["framequat", "gyro", "accelerometer", "velocimeter"],
                     "joint_pos": 18, "joint_vel": 18},
        "leg_order": LegId::ALL,
    }))
}

/// Step responses of a coxa, a femur and a tibia servo.
pub fn servo(step: f64) -> Result<serde_json::Value> {
    let spec = RobotSpec::jethexa();
    let mut out = Vec::new();
    for j in [0, 1, 2] {
        out.push(serde_json::to_value(step_response(&spec, j, step)?)?);
    }
    Ok(json!({"kp": spec.servo.kp, "kv": spec.servo.kv, "responses": out}))
}
