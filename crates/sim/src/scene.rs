//! Scenes: the JetHexa on a height field, loaded from memory (no files at run time), and a
//! spawn that puts the robot's feet just above the local terrain wherever it stands.

use hexapod_terrain::{Heightmap, MujocoHfield};

use crate::kinematics::{neutral_foot, neutral_pose};
use crate::mjcf::{scene_xml, Ground, HFieldSpec, PhysicsOptions};
use crate::robot::RobotSpec;
use crate::sim::{Sim, SimError};

/// Gap between the lowest foot and the terrain under it at spawn [m].
pub const SPAWN_CLEARANCE: f64 = 0.003;

/// The `<hfield>` form of a terrain crate height field.
pub fn hfield_ground(h: &MujocoHfield) -> Ground {
    Ground::HField(HFieldSpec {
        nrow: h.nrow,
        ncol: h.ncol,
        size: h.size,
        data: h.data.clone(),
        pos: h.geom_pos,
    })
}

/// Build a simulation of the robot on `ground`.
pub fn build(spec: &RobotSpec, ground: &Ground, opts: &PhysicsOptions) -> Result<Sim, SimError> {
    Sim::from_xml(&scene_xml(spec, ground, opts)?)
}

/// Torso height that puts the lowest foot `SPAWN_CLEARANCE` above the terrain, for the
/// neutral stance at (x, y, yaw), given the terrain height function `ground`.
pub fn spawn_height(spec: &RobotSpec, x: f64, y: f64, yaw: f64, ground: impl Fn(f64, f64) -> f64) -> f64 {
    let (s, c) = yaw.sin_cos();
    let foot_drop = spec.stance_height; // torso origin above the foot sphere's bottom
    let mut z: f64 = ground(x, y) + spec.torso_half[2] + 0.02;
    for leg in &spec.legs {
        let f = neutral_foot(spec, leg);
        let (wx, wy) = (x + c * f[0] - s * f[1], y + s * f[0] + c * f[1]);
        z = z.max(ground(wx, wy) + foot_drop + SPAWN_CLEARANCE);
    }
    z
}

/// Place the robot at rest in its neutral pose at (x, y, yaw) on `map`.
pub fn spawn(
    sim: &mut Sim,
    spec: &RobotSpec,
    map: &Heightmap,
    x: f64,
    y: f64,
    yaw: f64,
) -> Result<(), SimError> {
    let q = neutral_pose(spec)?;
    let z = spawn_height(spec, x, y, yaw, |px, py| map.height_at_mujoco(px, py));
    sim.place([x, y, z], yaw, &q);
    Ok(())
}
