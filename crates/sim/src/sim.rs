//! A MuJoCo model + data pair for one JetHexa scene, with every name resolved to an index
//! once, at construction, so the hot path does no string look-ups.

use mujoco_rs::wrappers::mj_data::MjData;
use mujoco_rs::wrappers::mj_model::{MjModel, MjtObjBase};

use crate::mjcf::{HFIELD_NAME, IMU_SENSORS};
use crate::robot::{JointKind, LegId, RobotSpec};

/// Errors of building or driving a simulation.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// MuJoCo rejected the model.
    #[error("MuJoCo could not load the model: {0}")]
    Load(String),
    /// A name the code relies on is not in the model.
    #[error("model has no {kind} named `{name}`")]
    MissingName {
        /// Object kind (body, joint, sensor ...).
        kind: &'static str,
        /// The missing name.
        name: String,
    },
    /// The neutral pose is unreachable for the given robot description.
    #[error(transparent)]
    Ik(#[from] crate::kinematics::IkError),
    /// Height-field data of the wrong size.
    #[error("height field has {have} samples, the model expects {want}")]
    HFieldSize {
        /// Samples given.
        have: usize,
        /// Samples in the model's height field.
        want: usize,
    },
}

/// Model indices resolved from names at construction.
#[derive(Debug, Clone)]
pub struct Indices {
    /// Torso body id.
    pub torso_body: usize,
    /// Torso geom id.
    pub torso_geom: usize,
    /// Ground geom id (plane or height field).
    pub ground_geom: usize,
    /// Foot geom ids in leg order.
    pub foot_geoms: [usize; 6],
    /// `sensordata` addresses of quat (4), gyro (3), accelerometer (3), velocimeter (3).
    pub imu_adr: [usize; 4],
    /// `sensordata` address of the first joint-position sensor (18 contiguous).
    pub jpos_adr: usize,
    /// `sensordata` address of the first joint-velocity sensor (18 contiguous).
    pub jvel_adr: usize,
    /// `qpos` address of each joint.
    pub joint_qpos: [usize; 18],
    /// `qvel` address of each joint.
    pub joint_dof: [usize; 18],
    /// Height-field id, when the ground is a height field.
    pub hfield: Option<usize>,
}

/// One simulation: owns its model (so a height field can be updated in place) and data.
pub struct Sim {
    data: MjData<Box<MjModel>>,
    idx: Indices,
}

fn id(model: &MjModel, kind: MjtObjBase, kname: &'static str, name: &str) -> Result<usize, SimError> {
    model.name_to_id(kind, name).ok_or_else(|| SimError::MissingName { kind: kname, name: name.to_string() })
}

fn resolve(model: &MjModel) -> Result<Indices, SimError> {
    use mujoco_rs::mujoco_c::_mjtObjBase::*;
    let sensor = |n: &str| -> Result<usize, SimError> {
        let s = id(model, mjOBJ_SENSOR, "sensor", n)?;
        Ok(model.sensor_adr()[s] as usize)
    };
    let mut imu_adr = [0; 4];
    for (a, n) in imu_adr.iter_mut().zip(IMU_SENSORS) {
        *a = sensor(n)?;
    }
    let mut joint_qpos = [0; 18];
    let mut joint_dof = [0; 18];
    let mut foot_geoms = [0; 6];
    for (i, leg) in LegId::ALL.iter().enumerate() {
        foot_geoms[i] = id(model, mjOBJ_GEOM, "geom", &format!("{}_foot", leg.short()))?;
        for (k, kind) in JointKind::ALL.iter().enumerate() {
            let j = id(model, mjOBJ_JOINT, "joint", &RobotSpec::joint_name(*leg, *kind))?;
            joint_qpos[3 * i + k] = model.jnt_qposadr()[j] as usize;
            joint_dof[3 * i + k] = model.jnt_dofadr()[j] as usize;
        }
    }
    let first = RobotSpec::joint_name(LegId::ALL[0], JointKind::Coxa);
    Ok(Indices {
        torso_body: id(model, mjOBJ_BODY, "body", "torso")?,
        torso_geom: id(model, mjOBJ_GEOM, "geom", "torso")?,
        ground_geom: id(model, mjOBJ_GEOM, "geom", HFIELD_NAME)?,
        foot_geoms,
        imu_adr,
        jpos_adr: sensor(&format!("{first}_pos"))?,
        jvel_adr: sensor(&format!("{first}_vel"))?,
        joint_qpos,
        joint_dof,
        hfield: model.name_to_id(mjOBJ_HFIELD, HFIELD_NAME),
    })
}

impl Sim {
    /// Load a model from MJCF text and resolve its indices.
    pub fn from_xml(xml: &str) -> Result<Self, SimError> {
        let model = MjModel::from_xml_string(xml).map_err(|e| SimError::Load(e.to_string()))?;
        let idx = resolve(&model)?;
        let data = MjData::new(Box::new(model));
        Ok(Self { data, idx })
    }

    /// Resolved indices.
    pub fn indices(&self) -> &Indices {
        &self.idx
    }

    /// The model.
    pub fn model(&self) -> &MjModel {
        self.data.model()
    }

    /// The data (read-only).
    pub fn data(&self) -> &MjData<Box<MjModel>> {
        &self.data
    }

    /// The data (mutable), for direct state edits.
    pub fn data_mut(&mut self) -> &mut MjData<Box<MjModel>> {
        &mut self.data
    }

    /// Physics timestep [s].
    pub fn timestep(&self) -> f64 {
        self.data.model().opt().timestep
    }

    /// Advance the physics by `n` steps.
    pub fn step_n(&mut self, n: usize) {
        for _ in 0..n {
            self.data.step();
        }
    }

    /// Torso position in the world [m].
    pub fn torso_pos(&self) -> [f64; 3] {
        self.data.xpos()[self.idx.torso_body]
    }

    /// Torso orientation quaternion (w, x, y, z) in the world.
    pub fn torso_quat(&self) -> [f64; 4] {
        self.data.xquat()[self.idx.torso_body]
    }

    /// Sensor values starting at `adr`.
    pub fn sensor<const N: usize>(&self, adr: usize) -> [f64; N] {
        let mut out = [0.0; N];
        out.copy_from_slice(&self.data.sensordata()[adr..adr + N]);
        out
    }

    /// The 18 joint angles [rad] from the joint-position sensors.
    pub fn joint_angles(&self) -> [f64; 18] {
        self.sensor::<18>(self.idx.jpos_adr)
    }

    /// The 18 joint velocities [rad/s] from the joint-velocity sensors.
    pub fn joint_velocities(&self) -> [f64; 18] {
        self.sensor::<18>(self.idx.jvel_adr)
    }

    /// Set the 18 servo targets [rad].
    pub fn set_targets(&mut self, q: &[f64; 18]) {
        self.data.ctrl_mut()[..18].copy_from_slice(q);
    }

    /// True when the torso touches the ground.
    pub fn torso_touches_ground(&self) -> bool {
        let (t, g) = (self.idx.torso_geom as i32, self.idx.ground_geom as i32);
        self.data
            .contact()
            .iter()
            .any(|c| (c.geom[0] == t && c.geom[1] == g) || (c.geom[0] == g && c.geom[1] == t))
    }

    /// Sum of MuJoCo warning counters (bad qacc, instability, ...) since the last reset.
    pub fn warning_count(&self) -> i64 {
        self.data.ffi().warning.iter().map(|w| w.number as i64).sum()
    }

    /// True when any position or velocity is non-finite or MuJoCo raised a warning.
    pub fn diverged(&self) -> bool {
        self.warning_count() > 0
            || self.data.qpos().iter().any(|v| !v.is_finite())
            || self.data.qvel().iter().any(|v| !v.is_finite())
    }

    /// Put the robot at (x, y, z) with yaw [rad], joints at `q`, at rest, servo targets = `q`
    /// (the pose is ignored on a fixed-base model).
    pub fn place(&mut self, pos: [f64; 3], yaw: f64, q: &[f64; 18]) {
        self.data.reset();
        let (s, c) = (0.5 * yaw).sin_cos();
        let free = self.data.model().ffi().nq as usize > 18;
        let qpos = self.data.qpos_mut();
        if free {
            qpos[..7].copy_from_slice(&[pos[0], pos[1], pos[2], c, 0.0, 0.0, s]);
        }
        let idx = self.idx.joint_qpos;
        for (a, v) in idx.iter().zip(q) {
            qpos[*a] = *v;
        }
        self.set_targets(q);
        self.data.forward();
    }

    /// Distance straight down from (x, y, z_from) to the ground geom, if it is hit.
    pub fn ray_down(&mut self, x: f64, y: f64, z_from: f64) -> Option<f64> {
        let (geom, dist) = self.data.ray(&[x, y, z_from], &[0.0, 0.0, -1.0], None, true, None, None);
        (geom == Some(self.idx.ground_geom)).then_some(dist)
    }

    /// Replace the height-field elevation (normalised to [0, 1]) in place.
    pub fn set_hfield(&mut self, data: &[f32]) -> Result<(), SimError> {
        let Some(h) = self.idx.hfield else {
            return Err(SimError::MissingName { kind: "hfield", name: HFIELD_NAME.into() });
        };
        let model = self.data.model();
        let (adr, n) =
            (model.hfield_adr()[h] as usize, (model.hfield_nrow()[h] * model.hfield_ncol()[h]) as usize);
        if data.len() != n {
            return Err(SimError::HFieldSize { have: data.len(), want: n });
        }
        // SAFETY: only elevation values change; every size, count and address stays the same.
        let model = unsafe { self.data.model_mut() };
        model.hfield_data_mut()[adr..adr + n].copy_from_slice(data);
        Ok(())
    }
}

impl Sim {
    /// One control period: servo targets ramp linearly from `from` to `to` over `substeps`
    /// physics steps (the bus servo's move time), reaching `to` on the last step.
    pub fn step_control(&mut self, from: &[f64; 18], to: &[f64; 18], substeps: usize) {
        for k in 1..=substeps {
            let a = k as f64 / substeps as f64;
            let ctrl = self.data.ctrl_mut();
            for j in 0..18 {
                ctrl[j] = from[j] + a * (to[j] - from[j]);
            }
            self.data.step();
        }
    }
}
