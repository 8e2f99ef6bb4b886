//! What the runtime needs from a robot, simulated or real.

/// Servos of the JetHexa (6 legs × coxa, femur, tibia, leg-major).
pub const JOINTS: usize = 18;

/// A robot the runtime can drive. The same trait is implemented by the simulator (for tests)
/// and by the hardware driver, so a simulated episode covers the control loop.
pub trait Robot {
    /// A sensor or actuator failure.
    type Error: std::error::Error + 'static;

    /// Joint ranges `[lo, hi]` [rad], leg-major like the targets.
    fn joint_ranges(&self) -> [[f64; 2]; JOINTS];

    /// Reads the sensors into `obs` (the policy's observation layout) and the joint targets the
    /// next action is centred on into `centre` [rad] (the neutral pose, or the gait prior's).
    fn sense(&mut self, obs: &mut [f32], centre: &mut [f64; JOINTS]) -> Result<(), Self::Error>;

    /// Sends the servo targets [rad]. `action` is the policy output they were mapped from, for
    /// robots whose next observation holds the previous action.
    fn actuate(&mut self, targets: &[f64; JOINTS], action: &[f32]) -> Result<(), Self::Error>;
}
