//! The model fields that domain randomisation changes, read and written in place (the model is
//! compiled once; sizes, counts and addresses never change).
//!
//! Servo gain: MuJoCo's position actuator is `force = gain·ctrl + bias₁·q + bias₂·q̇` with
//! `gain = kp`, `bias₁ = −kp`, `bias₂ = −kv`, so scaling the servo's loop gain scales all three.

use crate::sim::Sim;

/// Snapshot of the randomisable physical parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct PhysicsParams {
    /// Mass of every body [kg].
    pub body_mass: Vec<f64>,
    /// Diagonal inertia of every body [kg·m²] (scaled with its mass).
    pub body_inertia: Vec<[f64; 3]>,
    /// Centre of mass of every body in its frame [m].
    pub body_ipos: Vec<[f64; 3]>,
    /// Sliding friction of the ground and of the six feet (MuJoCo uses the larger of a pair).
    pub friction: [f64; 7],
    /// `(gain, bias₁, bias₂)` of the 18 position actuators.
    pub servo: Vec<[f64; 3]>,
    /// Damping of the 18 joints [N·m·s/rad] (the servo's back-EMF damping).
    pub damping: [f64; 18],
}

impl Sim {
    fn friction_geoms(&self) -> [usize; 7] {
        let idx = self.indices();
        std::array::from_fn(|i| if i == 0 { idx.ground_geom } else { idx.foot_geoms[i - 1] })
    }

    /// The current physical parameters.
    pub fn physics(&self) -> PhysicsParams {
        let m = self.model();
        let geoms = self.friction_geoms();
        let dofs = self.indices().joint_dof;
        PhysicsParams {
            body_mass: m.body_mass().to_vec(),
            body_inertia: m.body_inertia().to_vec(),
            body_ipos: m.body_ipos().to_vec(),
            friction: geoms.map(|g| m.geom_friction()[g][0]),
            servo: (0..m.actuator_gainprm().len())
                .map(|a| [m.actuator_gainprm()[a][0], m.actuator_biasprm()[a][1], m.actuator_biasprm()[a][2]])
                .collect(),
            damping: dofs.map(|d| m.dof_damping()[d]),
        }
    }

    /// Writes `p` into the model (a snapshot of this model from [`Sim::physics`], edited).
    pub fn set_physics(&mut self, p: &PhysicsParams) {
        let geoms = self.friction_geoms();
        let dofs = self.indices().joint_dof;
        // SAFETY: only parameter values change; every size, count and address stays the same.
        let m = unsafe { self.data_mut().model_mut() };
        m.body_mass_mut().copy_from_slice(&p.body_mass);
        m.body_inertia_mut().copy_from_slice(&p.body_inertia);
        m.body_ipos_mut().copy_from_slice(&p.body_ipos);
        for (g, f) in geoms.iter().zip(p.friction) {
            m.geom_friction_mut()[*g][0] = f;
        }
        // SAFETY: as above; the gain's sign and the actuator's type are unchanged.
        let gain = unsafe { m.actuator_gainprm_mut() };
        for (a, s) in p.servo.iter().enumerate() {
            gain[a][0] = s[0];
        }
        for (a, s) in p.servo.iter().enumerate() {
            m.actuator_biasprm_mut()[a][1] = s[1];
            m.actuator_biasprm_mut()[a][2] = s[2];
        }
        for (d, v) in dofs.iter().zip(p.damping) {
            m.dof_damping_mut()[*d] = v;
        }
    }

    /// Sets the external force on the torso's centre of mass [N] (world frame; zero to clear).
    pub fn set_torso_force(&mut self, f: [f64; 3]) {
        let b = self.indices().torso_body;
        self.data_mut().xfrc_applied_mut()[b] = [f[0], f[1], f[2], 0.0, 0.0, 0.0];
    }
}
