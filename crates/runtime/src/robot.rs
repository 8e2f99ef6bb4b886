//! What the runtime needs from a robot, simulated or real.

/// Servos of the JetHexa (6 legs × coxa, femur, tibia, leg-major).
pub const JOINTS: usize = 18;

/// Steering entries a policy with learned steering appends after the joint residuals (turn,
/// stride, body lift).
pub const STEERING: usize = hexapod_gait::steer::STEER_DIMS;

/// A robot the runtime can drive. The same trait is implemented by the simulator (for tests)
/// and by the hardware driver, so a simulated episode covers the control loop.
///
/// One control step calls `sense`, then (for a policy with steering entries) `steer`, then
/// `actuate`.
pub trait Robot {
    /// A sensor or actuator failure.
    type Error: std::error::Error + 'static;

    /// Joint ranges `[lo, hi]` [rad], leg-major like the targets.
    fn joint_ranges(&self) -> [[f64; 2]; JOINTS];

    /// Reads the sensors into `obs` (the policy's observation layout) and the joint targets the
    /// next action is centred on into `centre` [rad] (the neutral pose, or the gait prior's).
    fn sense(&mut self, obs: &mut [f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error>;

    /// With a steering policy only (called after the actor, before `actuate`): moves the gait
    /// by this step's steering entries `steering` ([`STEERING`] finite values, unclipped) and
    /// writes the gait prior's targets under the moved command into `centre` [rad], which holds
    /// what `sense` wrote. The residuals of the same action ride on that centre, as in the
    /// environment's step, where the steering filter moves before the targets are mapped. A
    /// robot that runs only policies without steering leaves `centre` as it is. Required, so
    /// that a driver cannot run a steering policy on a stale centre by omission.
    fn steer(&mut self, steering: &[f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error>;

    /// Sends the servo targets [rad]. `action` is the policy output they were mapped from (the
    /// residuals, then any steering entries), for robots whose next observation holds the
    /// previous action.
    fn actuate(&mut self, targets: &[f64; JOINTS], action: &[f32]) -> Result<(), Self::Error>;
}
