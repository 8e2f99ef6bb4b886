//! MJCF generation from [`RobotSpec`]: the robot alone or in a scene with a ground plane or a
//! height field. The output is plain MJCF that stock MuJoCo 3.x loads.
//!
//! Collision design (contype / conaffinity bits):
//! - ground (plane or height field): contype 1, conaffinity 1|4;
//! - torso and femurs: contype 4, conaffinity 0 — touch only the ground (torso contact is a
//!   fall signal; femurs can meet rough ground);
//! - tibias and feet: contype 2, conaffinity 1|2 — touch the ground and other legs' tibias
//!   and feet, since neighbouring feet come within 43–61 mm of each other at long strides;
//! - coxae: no contacts (they sit inside the torso's envelope).

use std::fmt::Write;

use crate::kinematics::{neutral_pose, IkError};
use crate::robot::{JointKind, LegId, RobotSpec};

/// Physics options of the generated model.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PhysicsOptions {
    /// Physics timestep [s]. Default 0.002 (see docs/robot-model.md for the measured trade-off).
    pub timestep: f64,
    /// MuJoCo integrator name. Default `implicitfast`.
    pub integrator: &'static str,
    /// Weld the torso to the world (no free joint): for servo bench tests. Default false.
    pub fixed_base: bool,
}

impl Default for PhysicsOptions {
    fn default() -> Self {
        Self { timestep: 0.002, integrator: "implicitfast", fixed_base: false }
    }
}

/// A height field to place under the robot, in MuJoCo's `<hfield>` terms.
#[derive(Debug, Clone)]
pub struct HFieldSpec {
    /// Rows (along y).
    pub nrow: usize,
    /// Columns (along x).
    pub ncol: usize,
    /// MuJoCo `size`: (radius_x, radius_y, elevation_z, base_z) [m].
    pub size: [f64; 4],
    /// Elevation in [0, 1], row-major, row 0 at y = −radius_y, column 0 at x = −radius_x.
    pub data: Vec<f32>,
    /// World position of the field's centre (x, y, z) [m]; z is the height of elevation 0.
    pub pos: [f64; 3],
}

/// What the robot stands on.
#[derive(Debug, Clone)]
pub enum Ground {
    /// An infinite flat plane at z = 0.
    Plane,
    /// A height field.
    HField(HFieldSpec),
}

/// Name of the height-field asset and its geom in generated scenes.
pub const HFIELD_NAME: &str = "terrain";

/// Generate a scene: ground + JetHexa standing in its neutral pose above the origin.
pub fn scene_xml(spec: &RobotSpec, ground: &Ground, opts: &PhysicsOptions) -> Result<String, IkError> {
    let q = neutral_pose(spec)?;
    let mut x = String::with_capacity(16 * 1024);
    let _ = writeln!(x, "<mujoco model=\"jethexa\">");
    let _ = writeln!(x, "  <compiler angle=\"radian\" autolimits=\"true\"/>");
    let _ = writeln!(
        x,
        "  <option timestep=\"{}\" integrator=\"{}\" cone=\"pyramidal\"/>",
        opts.timestep, opts.integrator
    );
    write_defaults(&mut x, spec);
    write_assets(&mut x, ground);
    let _ = writeln!(x, "  <worldbody>");
    let _ = writeln!(x, "    <light pos=\"0 0 3\" dir=\"0 0 -1\" directional=\"true\"/>");
    write_ground(&mut x, ground);
    write_robot(&mut x, spec, opts.fixed_base);
    let _ = writeln!(x, "  </worldbody>");
    write_actuators(&mut x);
    write_sensors(&mut x);
    if !opts.fixed_base {
        write_keyframe(&mut x, spec, &q);
    }
    let _ = writeln!(x, "</mujoco>");
    Ok(x)
}

fn write_defaults(x: &mut String, spec: &RobotSpec) {
    let s = &spec.servo;
    let _ = writeln!(x, "  <default>");
    let _ = writeln!(
        x,
        "    <joint type=\"hinge\" damping=\"{:.6}\" armature=\"{}\" frictionloss=\"{}\"/>",
        s.back_emf_damping(),
        s.armature,
        s.friction
    );
    let _ = writeln!(
        x,
        "    <position kp=\"{}\" kv=\"{}\" forcerange=\"{} {}\"/>",
        s.kp, s.kv, -s.stall_torque, s.stall_torque
    );
    let _ = writeln!(x, "    <geom contype=\"0\" conaffinity=\"0\" condim=\"3\" rgba=\"0.25 0.27 0.3 1\"/>");
    let _ = writeln!(x, "    <default class=\"body\"><geom contype=\"4\" conaffinity=\"0\"/></default>");
    let _ = writeln!(
        x,
        "    <default class=\"leg\"><geom contype=\"2\" conaffinity=\"3\" friction=\"{} 0.005 0.0001\"/></default>",
        spec.foot_friction
    );
    let _ = writeln!(x, "  </default>");
}

fn write_assets(x: &mut String, ground: &Ground) {
    let _ = writeln!(x, "  <asset>");
    let _ = writeln!(
        x,
        "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\".55 .6 .55\" rgb2=\".45 .5 .45\" width=\"64\" height=\"64\"/>"
    );
    let _ = writeln!(x, "    <material name=\"ground\" texture=\"grid\" texrepeat=\"8 8\"/>");
    if let Ground::HField(h) = ground {
        let _ = write!(
            x,
            "    <hfield name=\"{HFIELD_NAME}\" nrow=\"{}\" ncol=\"{}\" size=\"{} {} {} {}\" elevation=\"",
            h.nrow, h.ncol, h.size[0], h.size[1], h.size[2], h.size[3]
        );
        // MJCF's `elevation` lists rows top (+y) first, like an image; MuJoCo flips them
        // into `hfield_data` (row 0 at −y). Measured: writing rows in data order mirrors y.
        for (k, row) in h.data.chunks(h.ncol.max(1)).rev().enumerate() {
            for (i, v) in row.iter().enumerate() {
                let sep = if k == 0 && i == 0 { "" } else { " " };
                let _ = write!(x, "{sep}{v}");
            }
        }
        let _ = writeln!(x, "\"/>");
    }
    let _ = writeln!(x, "  </asset>");
}

fn write_ground(x: &mut String, ground: &Ground) {
    let common = "contype=\"1\" conaffinity=\"5\" friction=\"1 0.005 0.0001\" material=\"ground\"";
    match ground {
        Ground::Plane => {
            let _ =
                writeln!(x, "    <geom name=\"{HFIELD_NAME}\" type=\"plane\" size=\"20 20 0.1\" {common}/>");
        }
        Ground::HField(h) => {
            let _ = writeln!(
                x,
                "    <geom name=\"{HFIELD_NAME}\" type=\"hfield\" hfield=\"{HFIELD_NAME}\" pos=\"{} {} {}\" {common}/>",
                h.pos[0], h.pos[1], h.pos[2]
            );
        }
    }
}

fn write_robot(x: &mut String, spec: &RobotSpec, fixed_base: bool) {
    let h = spec.torso_half;
    let z = if fixed_base { 0.5 } else { spec.stance_height + 0.005 };
    let _ = writeln!(x, "    <body name=\"torso\" pos=\"0 0 {z}\">");
    if !fixed_base {
        let _ = writeln!(x, "      <freejoint name=\"root\"/>");
    }
    let _ = writeln!(x, "      <site name=\"imu\" pos=\"0 0 0\" size=\"0.01\"/>");
    let _ = writeln!(
        x,
        "      <geom name=\"torso\" class=\"body\" type=\"box\" size=\"{} {} {}\" mass=\"{}\" rgba=\"0.15 0.35 0.6 1\"/>",
        h[0], h[1], h[2], spec.torso_mass
    );
    for leg in &spec.legs {
        write_leg(x, spec, leg.id, leg.hip, leg.rest_yaw);
    }
    let _ = writeln!(x, "    </body>");
}

/// Foot sphere mass [kg], carved out of the tibia's mass.
const FOOT_MASS: f64 = 0.005;

fn write_leg(x: &mut String, spec: &RobotSpec, id: LegId, hip: [f64; 3], yaw: f64) {
    let n = |k| RobotSpec::joint_name(id, k);
    let r = |k: JointKind| spec.range(k);
    let (lc, lf, lt) = (spec.coxa.length, spec.femur.length, spec.tibia_to_foot_centre());
    let (rc, rf, rt) = (r(JointKind::Coxa), r(JointKind::Femur), r(JointKind::Tibia));
    let i = "      ";
    let _ = writeln!(
        x,
        "{i}<body name=\"{}\" pos=\"{} {} {}\" euler=\"0 0 {}\">",
        n(JointKind::Coxa),
        hip[0],
        hip[1],
        hip[2],
        yaw
    );
    let _ = writeln!(
        x,
        "{i}  <joint name=\"{}\" axis=\"0 0 1\" range=\"{} {}\" ref=\"0\"/>",
        n(JointKind::Coxa),
        rc.lo,
        rc.hi
    );
    let _ = writeln!(
        x,
        "{i}  <geom type=\"capsule\" fromto=\"0 0 0 {lc} 0 0\" size=\"{}\" mass=\"{}\"/>",
        spec.coxa.radius, spec.coxa.mass
    );
    let _ = writeln!(x, "{i}  <body name=\"{}\" pos=\"{lc} 0 0\">", n(JointKind::Femur));
    let _ = writeln!(
        x,
        "{i}    <joint name=\"{}\" axis=\"0 -1 0\" range=\"{} {}\"/>",
        n(JointKind::Femur),
        rf.lo,
        rf.hi
    );
    let _ = writeln!(
        x,
        "{i}    <geom class=\"body\" type=\"capsule\" fromto=\"0 0 0 {lf} 0 0\" size=\"{}\" mass=\"{}\"/>",
        spec.femur.radius, spec.femur.mass
    );
    let _ = writeln!(x, "{i}    <body name=\"{}\" pos=\"{lf} 0 0\">", n(JointKind::Tibia));
    let _ = writeln!(
        x,
        "{i}      <joint name=\"{}\" axis=\"0 -1 0\" range=\"{} {}\"/>",
        n(JointKind::Tibia),
        rt.lo,
        rt.hi
    );
    let _ = writeln!(
        x,
        "{i}      <geom class=\"leg\" type=\"capsule\" fromto=\"0 0 0 {lt} 0 0\" size=\"{}\" mass=\"{}\"/>",
        spec.tibia.radius,
        spec.tibia.mass - FOOT_MASS
    );
    let _ = writeln!(
        x,
        "{i}      <geom name=\"{}_foot\" class=\"leg\" type=\"sphere\" pos=\"{lt} 0 0\" size=\"{}\" mass=\"{FOOT_MASS}\" rgba=\"0.1 0.1 0.1 1\"/>",
        id.short(),
        spec.foot_radius
    );
    let _ = writeln!(x, "{i}      <site name=\"{}_foot\" pos=\"{lt} 0 0\" size=\"0.005\"/>", id.short());
    let _ = writeln!(x, "{i}    </body>\n{i}  </body>\n{i}</body>");
}

fn joint_names() -> impl Iterator<Item = String> {
    LegId::ALL.into_iter().flat_map(|l| JointKind::ALL.into_iter().map(move |k| RobotSpec::joint_name(l, k)))
}

fn write_actuators(x: &mut String) {
    let _ = writeln!(x, "  <actuator>");
    for j in joint_names() {
        let _ = writeln!(x, "    <position name=\"{j}\" joint=\"{j}\" inheritrange=\"1\"/>");
    }
    let _ = writeln!(x, "  </actuator>");
}

/// Names of the torso IMU sensors, in the order they appear in `sensordata`.
pub const IMU_SENSORS: [&str; 4] = ["imu_quat", "imu_gyro", "imu_acc", "imu_vel"];

fn write_sensors(x: &mut String) {
    let _ = writeln!(x, "  <sensor>");
    let _ = writeln!(x, "    <framequat name=\"imu_quat\" objtype=\"site\" objname=\"imu\"/>");
    let _ = writeln!(x, "    <gyro name=\"imu_gyro\" site=\"imu\"/>");
    let _ = writeln!(x, "    <accelerometer name=\"imu_acc\" site=\"imu\"/>");
    let _ = writeln!(x, "    <velocimeter name=\"imu_vel\" site=\"imu\"/>");
    for j in joint_names() {
        let _ = writeln!(x, "    <jointpos name=\"{j}_pos\" joint=\"{j}\"/>");
    }
    for j in joint_names() {
        let _ = writeln!(x, "    <jointvel name=\"{j}_vel\" joint=\"{j}\"/>");
    }
    let _ = writeln!(x, "  </sensor>");
}

fn write_keyframe(x: &mut String, spec: &RobotSpec, q: &[f64; 18]) {
    let join = |v: &[f64]| v.iter().map(|a| format!("{a:.6}")).collect::<Vec<_>>().join(" ");
    let _ = writeln!(x, "  <keyframe>");
    let _ = writeln!(
        x,
        "    <key name=\"stand\" qpos=\"0 0 {} 1 0 0 0 {}\" ctrl=\"{}\"/>",
        spec.stance_height,
        join(q),
        join(q)
    );
    let _ = writeln!(x, "  </keyframe>");
}
