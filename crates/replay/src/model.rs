//! The robot as the replay draws it, read from the compiled MuJoCo model of the exported MJCF
//! (`hexapod_sim::mjcf`): one entry per geom with its body, MuJoCo type, size, local pose and
//! colour. No second description of the robot exists; a changed MJCF changes the replay.

use hexapod_sim::Sim;
use mujoco_rs::mujoco_c::_mjtObjBase::mjOBJ_BODY;
use serde::{Deserialize, Serialize};

use crate::error::{ReplayError, Result};

/// MuJoCo geom types the page can draw (`mjtGeom` names without the prefix).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GeomKind {
    /// `size[0]` = radius.
    Sphere,
    /// `size[0]` = radius, `size[1]` = half-length along local z.
    Capsule,
    /// Semi-axes `size[0..3]`.
    Ellipsoid,
    /// `size[0]` = radius, `size[1]` = half-length along local z.
    Cylinder,
    /// Half-extents `size[0..3]`.
    Box,
}

impl GeomKind {
    /// From MuJoCo's `mjtGeom` number; `None` for planes, height fields and meshes.
    pub fn from_mjtgeom(t: i32) -> Option<Self> {
        match t {
            2 => Some(Self::Sphere),
            3 => Some(Self::Capsule),
            4 => Some(Self::Ellipsoid),
            5 => Some(Self::Cylinder),
            6 => Some(Self::Box),
            _ => None,
        }
    }
}

/// One geom of the robot, in its body's frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Geom {
    /// Index into [`RobotModel::bodies`].
    pub body: usize,
    /// Shape.
    pub kind: GeomKind,
    /// MuJoCo `geom_size` [m].
    pub size: [f32; 3],
    /// Position in the body frame [m].
    pub pos: [f32; 3],
    /// Orientation in the body frame, quaternion (w, x, y, z).
    pub quat: [f32; 4],
    /// Colour (r, g, b, a) in [0, 1], MuJoCo `geom_rgba`.
    pub rgba: [f32; 4],
    /// Leg index (0–5) when this geom is a foot, whose ground contacts the page marks.
    pub foot: Option<usize>,
}

/// The robot's bodies (MuJoCo order, world body left out) and geoms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotModel {
    /// Body names; index k is MuJoCo body k + 1.
    pub bodies: Vec<String>,
    /// Every drawable geom attached to a body other than the world.
    pub geoms: Vec<Geom>,
}

fn to_f32<const N: usize>(v: &[f64; N]) -> [f32; N] {
    v.map(|x| x as f32)
}

/// Names of the bodies of `sim`'s model (MuJoCo order, world left out).
pub fn body_names(sim: &Sim) -> Vec<String> {
    let m = sim.model();
    (1..m.ffi().nbody as usize)
        .map(|b| m.id_to_name(mjOBJ_BODY, b).map(str::to_string).unwrap_or_else(|| format!("body{b}")))
        .collect()
}

impl RobotModel {
    /// Read the bodies and geoms of `sim`'s compiled model.
    pub fn from_sim(sim: &Sim) -> Result<Self> {
        let m = sim.model();
        let bodies = body_names(sim);
        let feet = sim.indices().foot_geoms;
        let mut geoms = Vec::new();
        for g in 0..m.ffi().ngeom as usize {
            let body = m.geom_bodyid()[g];
            let Some(kind) = GeomKind::from_mjtgeom(m.geom_type()[g] as i32) else { continue };
            if body <= 0 {
                continue; // the ground and anything else fixed to the world
            }
            geoms.push(Geom {
                body: body as usize - 1,
                kind,
                size: to_f32(&m.geom_size()[g]),
                pos: to_f32(&m.geom_pos()[g]),
                quat: to_f32(&m.geom_quat()[g]),
                rgba: m.geom_rgba()[g],
                foot: feet.iter().position(|f| *f == g),
            });
        }
        if geoms.is_empty() {
            return Err(ReplayError::Input("the model has no drawable robot geoms".into()));
        }
        Ok(Self { bodies, geoms })
    }

    /// The distinct geom colours (r, g, b) in [0, 255], the ones a rendered frame must show.
    pub fn colours(&self) -> Vec<[u8; 3]> {
        let mut out: Vec<[u8; 3]> = Vec::new();
        for g in &self.geoms {
            let c = [0, 1, 2].map(|i| (g.rgba[i].clamp(0.0, 1.0) * 255.0).round() as u8);
            if !out.contains(&c) {
                out.push(c);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hexapod_sim::mjcf::{Ground, PhysicsOptions};
    use hexapod_sim::scene::build;
    use hexapod_sim::RobotSpec;

    #[test]
    fn model_has_torso_legs_and_six_feet() {
        let sim = build(&RobotSpec::jethexa(), &Ground::Plane, &PhysicsOptions::default()).expect("model");
        let m = RobotModel::from_sim(&sim).expect("scene");
        assert_eq!(m.bodies.len(), 1 + 18, "torso + 3 bodies per leg: {:?}", m.bodies);
        assert_eq!(m.bodies[0], "torso");
        // torso box + per leg 3 capsules and a foot sphere
        assert_eq!(m.geoms.len(), 1 + 6 * 4);
        let torso = &m.geoms[0];
        assert_eq!(torso.kind, GeomKind::Box);
        assert_eq!(torso.size, [0.105, 0.065, 0.03]);
        assert_eq!(torso.rgba, [0.15, 0.35, 0.6, 1.0]);
        let feet: Vec<usize> = m.geoms.iter().filter_map(|g| g.foot).collect();
        assert_eq!(feet, vec![0, 1, 2, 3, 4, 5]);
        assert!(m.geoms.iter().filter(|g| g.kind == GeomKind::Capsule).all(|g| g.size[1] > 0.0));
        assert_eq!(m.colours().len(), 3, "torso blue, link grey, foot black");
    }
}
