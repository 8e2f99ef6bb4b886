//! Running the tripod gait open loop and summarising the walk (the `hexapod gait` command
//! and the model's walking tests).

use serde::Serialize;

use crate::attitude::rpy;
use crate::gait::TripodGait;
use crate::kinematics::IkError;
use crate::sim::Sim;

/// Control rate of the stock robot and of the environment [Hz].
pub const CONTROL_HZ: f64 = 50.0;

/// Summary of one open-loop walk.
#[derive(Debug, Clone, Serialize)]
pub struct WalkStats {
    /// Duration [s].
    pub seconds: f64,
    /// Forward displacement along the start heading / duration [m/s].
    pub mean_speed_mps: f64,
    /// Final sideways offset from the start line [m].
    pub lateral_drift_m: f64,
    /// Standard deviation of torso roll [rad].
    pub roll_std_rad: f64,
    /// Standard deviation of torso pitch [rad].
    pub pitch_std_rad: f64,
    /// Peak |joint velocity| seen at the control samples [rad/s].
    pub peak_joint_speed_radps: f64,
    /// 1 when the torso touched the ground or tilted past 0.8 rad, else 0.
    pub falls: u32,
    /// Gait's nominal speed 2·stride/period [m/s].
    pub nominal_speed_mps: f64,
}

fn std(v: &[f64]) -> f64 {
    let n = v.len().max(1) as f64;
    let m = v.iter().sum::<f64>() / n;
    (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / n).sqrt()
}

/// Walk `sim` (already placed) with `gait` for `seconds`, servo targets ramped per period.
pub fn walk(sim: &mut Sim, gait: &TripodGait, seconds: f64) -> Result<WalkStats, IkError> {
    let substeps = ((1.0 / CONTROL_HZ) / sim.timestep()).round().max(1.0) as usize;
    let steps = (seconds * CONTROL_HZ).round() as usize;
    let p0 = sim.torso_pos();
    let yaw0 = rpy(sim.torso_quat())[2];
    let mut prev = gait.targets(0.0)?;
    let (mut rolls, mut pitches) = (Vec::with_capacity(steps), Vec::with_capacity(steps));
    let (mut falls, mut peak) = (0u32, 0.0f64);
    for k in 1..=steps {
        let next = gait.targets(k as f64 / CONTROL_HZ)?;
        sim.step_control(&prev, &next, substeps);
        prev = next;
        let a = rpy(sim.torso_quat());
        rolls.push(a[0]);
        pitches.push(a[1]);
        peak = sim.joint_velocities().iter().fold(peak, |m, v| m.max(v.abs()));
        if sim.torso_touches_ground() || a[0].abs() > 0.8 || a[1].abs() > 0.8 || sim.diverged() {
            falls = 1;
            break;
        }
    }
    let p1 = sim.torso_pos();
    let (dx, dy) = (p1[0] - p0[0], p1[1] - p0[1]);
    let (s, c) = yaw0.sin_cos();
    let t = rolls.len() as f64 / CONTROL_HZ;
    Ok(WalkStats {
        seconds: t,
        mean_speed_mps: (c * dx + s * dy) / t.max(1e-9),
        lateral_drift_m: -s * dx + c * dy,
        roll_std_rad: std(&rolls),
        pitch_std_rad: std(&pitches),
        peak_joint_speed_radps: peak,
        falls,
        nominal_speed_mps: gait.params().nominal_speed(),
    })
}
