//! Measuring a servo's step response on a fixed-base robot (the numbers behind the choice
//! of kp/kv, reported by `hexapod model servo --json` and in docs/robot-model.md).

use serde::Serialize;

use crate::kinematics::neutral_pose;
use crate::mjcf::{scene_xml, Ground, PhysicsOptions};
use crate::robot::RobotSpec;
use crate::sim::{Sim, SimError};

/// Step response of one joint's servo.
#[derive(Debug, Clone, Serialize)]
pub struct StepResponse {
    /// Joint index (leg-major, coxa/femur/tibia) that was stepped.
    pub joint: usize,
    /// Commanded step [rad].
    pub step_rad: f64,
    /// 10 %–90 % rise time [s].
    pub rise_time_s: f64,
    /// Time until the error stays within 2 % of the step [s].
    pub settle_time_s: f64,
    /// Overshoot past the target, as a fraction of the step.
    pub overshoot: f64,
    /// Peak joint speed [rad/s].
    pub peak_speed_radps: f64,
    /// Peak |actuator force| [N·m].
    pub peak_torque_nm: f64,
}

/// Step joint `joint` of a fixed-base robot (legs in the neutral pose, in the air) by
/// `step_rad` at t = 0 (a raw step, no ramp) and record the response over 0.5 s.
pub fn step_response(spec: &RobotSpec, joint: usize, step_rad: f64) -> Result<StepResponse, SimError> {
    let opts = PhysicsOptions { fixed_base: true, ..PhysicsOptions::default() };
    let mut sim = Sim::from_xml(&scene_xml(spec, &Ground::Plane, &opts)?)?;
    let q0 = neutral_pose(spec)?;
    sim.place([0.0; 3], 0.0, &q0);
    let mut target = q0;
    target[joint] += step_rad;
    sim.set_targets(&target);
    let adr = sim.indices().joint_qpos[joint];
    let dt = sim.timestep();
    let n = (0.5 / dt) as usize;
    let (mut t10, mut t90, mut settle) = (None, None, 0.0);
    let (mut peak_x, mut peak_v, mut peak_f) = (0.0f64, 0.0f64, 0.0f64);
    for k in 1..=n {
        sim.step_n(1);
        let t = k as f64 * dt;
        let x = (sim.data().qpos()[adr] - q0[joint]) / step_rad;
        if t10.is_none() && x >= 0.1 {
            t10 = Some(t);
        }
        if t90.is_none() && x >= 0.9 {
            t90 = Some(t);
        }
        if (x - 1.0).abs() > 0.02 {
            settle = t;
        }
        peak_x = peak_x.max(x);
        peak_v = peak_v.max(sim.joint_velocities()[joint].abs());
        peak_f = peak_f.max(sim.data().actuator_force()[joint].abs());
    }
    Ok(StepResponse {
        joint,
        step_rad,
        rise_time_s: t90.unwrap_or(f64::NAN) - t10.unwrap_or(0.0),
        settle_time_s: settle,
        overshoot: (peak_x - 1.0).max(0.0),
        peak_speed_radps: peak_v,
        peak_torque_nm: peak_f,
    })
}
