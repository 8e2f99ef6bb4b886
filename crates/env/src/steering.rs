//! What turns the action space allows: a scripted differential-stride controller (the tripod gait
//! with each side's stride scaled, [`TripodGait::targets_steered`]) whose joint targets are turned
//! into the action a policy would have to output, clipped to [−1, 1] as the env clips it. So the
//! measured radius is a property of the MDP (gait prior, residual half-ranges), not of a learner.
//! It explains why no pit policy with a 0.25 rad coxa residual could clear a centred pit
//! (docs/experiments/pit.md, EXP-pit-04).

use hexapod_sim::attitude::wrap_angle;
use hexapod_sim::gait::TripodGait;
use hexapod_sim::robot::RobotSpec;
use serde::Serialize;

use crate::{EnvConfig, EnvError, HexapodEnv};

/// Steady-state motion of the steered gait.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TurnMeasure {
    /// Left, right stride scale commanded.
    pub stride_scale: [f64; 2],
    /// Mean speed along the path [m/s].
    pub speed_m_s: f64,
    /// Mean yaw rate [rad/s] (positive: to the left).
    pub yaw_rate_rad_s: f64,
    /// Turning radius speed / |yaw rate| [m]; `None` when the yaw rate is below 1e-3 rad/s.
    pub radius_m: Option<f64>,
    /// Fraction of action entries the clip to [−1, 1] cut.
    pub clipped: f64,
    /// The episode ended as terminated (a fall).
    pub fell: bool,
}

/// Run one episode of `cfg` (which must enable the gait prior) on the terrain of `seed`, steering
/// with `stride_scale`, and measure from `skip_s` seconds on, past the gait's start-up ramp.
pub fn measure_turn(
    cfg: EnvConfig,
    seed: u64,
    stride_scale: [f64; 2],
    skip_s: f64,
) -> Result<TurnMeasure, EnvError> {
    if !cfg.gait_prior.enabled {
        return Err(EnvError::Gait("steering probe: the gait prior must be enabled".into()));
    }
    let gait = TripodGait::new(RobotSpec::jethexa(), cfg.gait_prior.gait.clone());
    let mut env = HexapodEnv::new(cfg)?;
    env.reset(seed)?;
    let (mut clipped, mut entries) = (0usize, 0usize);
    let (mut yaw_sum, mut path, mut t_meas) = (0.0, 0.0, 0.0);
    let mut prev: Option<([f64; 3], f64)> = None;
    loop {
        let (t, phase0) = env.gait_clock().ok_or(EnvError::NotReset)?;
        let q = gait.targets_steered(t, phase0, stride_scale).map_err(|e| {
            EnvError::Gait(format!("steering probe: target at t = {t:.3} s unreachable: {e}"))
        })?;
        let mut a = env.action_for_targets(&q)?;
        entries += a.len();
        for x in &mut a {
            clipped += usize::from(x.abs() > 1.0);
            *x = x.clamp(-1.0, 1.0);
        }
        let step = env.step(&a)?;
        let info = step.info;
        if info.t >= skip_s {
            if let Some((p, yaw)) = prev {
                yaw_sum += wrap_angle(info.rpy[2] - yaw);
                path += (info.pos[0] - p[0]).hypot(info.pos[1] - p[1]);
                t_meas += env.dt();
            }
            prev = Some((info.pos, info.rpy[2]));
        }
        if step.terminated || step.truncated {
            let t_meas = t_meas.max(1e-9);
            let (speed, w) = (path / t_meas, yaw_sum / t_meas);
            return Ok(TurnMeasure {
                stride_scale,
                speed_m_s: speed,
                yaw_rate_rad_s: w,
                radius_m: (w.abs() > 1e-3).then(|| speed / w.abs()),
                clipped: clipped as f64 / entries as f64,
                fell: step.terminated,
            });
        }
    }
}
