//! The typed description of the Hiwonder JetHexa: one source of numbers for the MJCF
//! generator, the kinematics, the gait controller, tests and docs.
//!
//! Frames: the torso frame has x forward, y left, z up, origin at the plane of the coxa
//! joints. Each leg has a *rest frame* at its coxa joint, yawed by the leg's rest angle, so
//! that the leg's local x points radially outward and z points up. Joint angles are zero
//! with the coxa radial, the femur horizontal and the tibia continuing straight along
//! the femur; positive femur and tibia angles lift the foot (hinge axis = −y of the rest
//! frame, so a right-handed rotation raises the link tip).

use serde::Serialize;

/// Which of the six legs (left/right × front/middle/rear).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[allow(missing_docs)]
pub enum LegId {
    LeftFront,
    LeftMiddle,
    LeftRear,
    RightFront,
    RightMiddle,
    RightRear,
}

impl LegId {
    /// All legs in the canonical order used by joint, actuator and action indices.
    pub const ALL: [LegId; 6] = [
        LegId::LeftFront,
        LegId::LeftMiddle,
        LegId::LeftRear,
        LegId::RightFront,
        LegId::RightMiddle,
        LegId::RightRear,
    ];

    /// Short name used in MJCF element names (`lf`, `lm`, ...).
    pub fn short(self) -> &'static str {
        match self {
            LegId::LeftFront => "lf",
            LegId::LeftMiddle => "lm",
            LegId::LeftRear => "lr",
            LegId::RightFront => "rf",
            LegId::RightMiddle => "rm",
            LegId::RightRear => "rr",
        }
    }

    /// Tripod membership: legs LF, RM, LR form tripod 0; RF, LM, RR tripod 1.
    pub fn tripod(self) -> usize {
        match self {
            LegId::LeftFront | LegId::RightMiddle | LegId::LeftRear => 0,
            _ => 1,
        }
    }
}

/// The three joints of a leg, from the torso outward.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[allow(missing_docs)]
pub enum JointKind {
    Coxa,
    Femur,
    Tibia,
}

impl JointKind {
    /// Joints of one leg in chain order.
    pub const ALL: [JointKind; 3] = [JointKind::Coxa, JointKind::Femur, JointKind::Tibia];

    /// Short name used in MJCF element names.
    pub fn short(self) -> &'static str {
        match self {
            JointKind::Coxa => "coxa",
            JointKind::Femur => "femur",
            JointKind::Tibia => "tibia",
        }
    }
}

/// One leg's mounting on the torso.
#[derive(Debug, Clone, Serialize)]
pub struct LegMount {
    /// Which leg.
    pub id: LegId,
    /// Coxa joint position in the torso frame [m] (paper Table 1).
    pub hip: [f64; 3],
    /// Rest yaw of the leg about torso z [rad]: ±45° front, ±90° middle, ±135° rear.
    pub rest_yaw: f64,
}

/// Mass and shape of one rigid link.
#[derive(Debug, Clone, Serialize)]
pub struct Link {
    /// Distance from this link's joint axis to the next axis (or the foot tip) [m].
    pub length: f64,
    /// Mass [kg].
    pub mass: f64,
    /// Capsule radius used for the link's shape and inertia [m].
    pub radius: f64,
}

/// The bus servo driving each joint (HX-35H), modelled as a DC motor under position control.
///
/// Torque = clamp(kp·(q* − q) − kv·q̇, ±stall_torque) − back_emf·q̇, with back_emf =
/// stall_torque / no_load_speed. The clamp is the actuator's `forcerange`; the back-EMF term
/// is joint damping. Together they give the motor's torque–speed line: at full command the
/// joint cannot spin faster than `no_load_speed`.
#[derive(Debug, Clone, Serialize)]
pub struct Servo {
    /// Stall torque [N·m] (HX-35H: 35 kg·cm at 11.1 V).
    pub stall_torque: f64,
    /// No-load speed [rad/s] (HX-35H: 0.18 s / 60°).
    pub no_load_speed: f64,
    /// Proportional gain of the servo's position loop [N·m/rad].
    pub kp: f64,
    /// Derivative gain of the position loop [N·m·s/rad] (inside the torque clamp).
    pub kv: f64,
    /// Rotor inertia reflected through the gearbox [kg·m²] (joint `armature`).
    pub armature: f64,
    /// Static joint friction [N·m] (joint `frictionloss`). Default 0: it adds 18 friction
    /// constraints per step (−18 % physics throughput, measured with
    /// `cargo run --release -p hexapod-sim --example perf_probe`) while the back-EMF
    /// damping already dominates the joint's passive behaviour.
    pub friction: f64,
}

impl Servo {
    /// Back-EMF damping [N·m·s/rad] = stall torque / no-load speed.
    pub fn back_emf_damping(&self) -> f64 {
        self.stall_torque / self.no_load_speed
    }
}

/// Joint limits [rad] for one joint kind (same on every leg; angles per the module doc).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct JointRange {
    /// Lower limit [rad].
    pub lo: f64,
    /// Upper limit [rad].
    pub hi: f64,
}

/// The complete robot description.
#[derive(Debug, Clone, Serialize)]
pub struct RobotSpec {
    /// Leg mountings in [`LegId::ALL`] order.
    pub legs: Vec<LegMount>,
    /// Torso box half-extents [m].
    pub torso_half: [f64; 3],
    /// Torso mass [kg] (body, electronics, battery).
    pub torso_mass: f64,
    /// Coxa link (coxa axis → femur axis).
    pub coxa: Link,
    /// Femur link (femur axis → tibia axis).
    pub femur: Link,
    /// Tibia link (tibia axis → foot tip).
    pub tibia: Link,
    /// Foot sphere radius [m]; the sphere's outer surface is at the tibia tip.
    pub foot_radius: f64,
    /// Foot–ground sliding friction coefficient (rubber tip on ground).
    pub foot_friction: f64,
    /// Joint limits for coxa, femur, tibia.
    pub ranges: [JointRange; 3],
    /// Servo model shared by all 18 joints.
    pub servo: Servo,
    /// Neutral stance: foot-centre radial distance from the coxa axis [m].
    pub stance_radius: f64,
    /// Neutral stance: height of the coxa plane above the ground [m].
    pub stance_height: f64,
}

impl RobotSpec {
    /// The JetHexa with the numbers of `shared/facts/jethexa.md`.
    ///
    /// Middle-leg coxa at y = ±73.575 mm: the paper's Table 1 is the stated source of the
    /// geometry reproduced here; the 73.535 mm of the public models differs by 0.04 mm, far
    /// below any effect on the dynamics.
    pub fn jethexa() -> Self {
        let d45 = std::f64::consts::FRAC_PI_4;
        let mount = |id, x: f64, y: f64, yaw: f64| LegMount { id, hip: [x, y, 0.0], rest_yaw: yaw };
        Self {
            legs: vec![
                mount(LegId::LeftFront, 0.0936, 0.050805, d45),
                mount(LegId::LeftMiddle, 0.0, 0.073575, 2.0 * d45),
                mount(LegId::LeftRear, -0.0936, 0.050805, 3.0 * d45),
                mount(LegId::RightFront, 0.0936, -0.050805, -d45),
                mount(LegId::RightMiddle, 0.0, -0.073575, -2.0 * d45),
                mount(LegId::RightRear, -0.0936, -0.050805, -3.0 * d45),
            ],
            torso_half: [0.105, 0.065, 0.03],
            torso_mass: 1.369,
            coxa: Link { length: 0.04505, mass: 0.0256, radius: 0.012 },
            femur: Link { length: 0.07703, mass: 0.0881, radius: 0.014 },
            tibia: Link { length: 0.123, mass: 0.0899, radius: 0.010 },
            foot_radius: 0.012,
            foot_friction: 1.0,
            ranges: [
                JointRange { lo: -0.8, hi: 0.8 },
                JointRange { lo: -1.3, hi: 1.5 },
                JointRange { lo: -2.6, hi: 0.2 },
            ],
            servo: Servo {
                stall_torque: 3.43,
                no_load_speed: 5.8,
                kp: 20.0,
                kv: 0.1,
                armature: 0.002,
                friction: 0.0,
            },
            stance_radius: 0.12,
            stance_height: 0.10,
        }
    }

    /// Total mass [kg].
    pub fn total_mass(&self) -> f64 {
        self.torso_mass + 6.0 * (self.coxa.mass + self.femur.mass + self.tibia.mass)
    }

    /// Tibia length from the tibia axis to the foot sphere's centre [m].
    pub fn tibia_to_foot_centre(&self) -> f64 {
        self.tibia.length - self.foot_radius
    }

    /// Joint range of a joint kind.
    pub fn range(&self, kind: JointKind) -> JointRange {
        self.ranges[kind as usize]
    }

    /// MJCF name of a joint (also its actuator and sensors, with a suffix).
    pub fn joint_name(leg: LegId, kind: JointKind) -> String {
        format!("{}_{}", leg.short(), kind.short())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn total_mass_matches_facts() {
        let m = RobotSpec::jethexa().total_mass();
        assert!((m - 2.5906).abs() < 1e-3, "total mass {m}");
    }

    #[test]
    fn tripods_have_three_legs_each() {
        let n0 = LegId::ALL.iter().filter(|l| l.tripod() == 0).count();
        assert_eq!(n0, 3);
    }

    #[test]
    fn back_emf_gives_no_load_speed() {
        let s = RobotSpec::jethexa().servo;
        // Free joint at full command: stall torque balanced by back-EMF at the no-load speed.
        assert!((s.stall_torque - s.back_emf_damping() * s.no_load_speed).abs() < 1e-12);
    }
}
