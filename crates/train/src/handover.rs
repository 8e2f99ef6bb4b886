//! A diagnostic controller, not a blind one: one policy drives until the simulator's nearest
//! obstacle edge lies within `near_m` of the torso, a second one while it does. It executes
//! what the split DAgger labels (`crate::teacher`) ask of a student: with a split student far
//! and the blind teacher near, it shows whether the blind teacher's actions bring the robot
//! round from the student's own approach (then a student that fits them would too), or not
//! (then the labels, not their fit, are what lets the student in).

use hexapod_env::HexapodEnv;
use hexapod_rl::{ExportedPolicy, FrameStack};

use crate::evaluate::Controller;
use crate::teacher::ObstacleCols;
use crate::TrainError;

/// Two blind policies over the same rows, switched by the privileged obstacle slice. One
/// window serves both, so each reads the frames and actions the other executed.
pub struct HandoverController {
    far: ExportedPolicy,
    near: ExportedPolicy,
    near_m: f32,
    name: String,
    stack: Option<FrameStack>,
    row: Vec<f32>,
    /// Steps driven by `near` since the controller was built.
    pub near_steps: u64,
}

impl HandoverController {
    /// `far` drives except within `near_m` metres of an obstacle's edge, where `near` does.
    /// Both must read the same rows (width and window): the env is built for `far`.
    pub fn new(far: ExportedPolicy, near: ExportedPolicy, near_m: f32) -> Result<Self, String> {
        let (f, n) = (&far.meta, &near.meta);
        if f.obs_dim != n.obs_dim || f.act_dim != n.act_dim || f.history != n.history {
            return Err(format!(
                "the two policies read other rows: {} and {} observations, windows {:?} and {:?}",
                f.obs_dim, n.obs_dim, f.history, n.history
            ));
        }
        if !(0.0..=3.0).contains(&near_m) {
            return Err(format!("the handover distance {near_m} m lies outside [0, 3]"));
        }
        let name = format!("handover at {near_m} m");
        let stack = f.history.clone().map(FrameStack::new);
        let row = vec![0.0; f.obs_dim];
        Ok(Self { far, near, near_m, name, stack, row, near_steps: 0 })
    }
}

impl Controller for HandoverController {
    fn name(&self) -> String {
        self.name.clone()
    }

    fn act(&mut self, env: &HexapodEnv, obs: &[f32], _t: f64, out: &mut [f32]) -> Result<(), TrainError> {
        let Some(slice) = env.layout().get("obstacle") else {
            return Err(TrainError::Config {
                path: "handover".into(),
                reason: "the handover needs the frame's obstacle slice: the far policy's \
                         `env.obs.privileged`"
                    .into(),
            });
        };
        let cols = ObstacleCols { kind: slice.range.start, distance: slice.range.start + 1 };
        match &mut self.stack {
            Some(s) => s.push_row(&obs[..self.far.frame_dim()], &mut self.row),
            None => self.row.copy_from_slice(&obs[..self.far.meta.obs_dim]),
        }
        if cols.is_near(obs, self.near_m) {
            self.near_steps += 1;
            self.near.act_rows(&self.row, 1, out);
        } else {
            self.far.act_rows(&self.row, 1, out);
        }
        Ok(())
    }

    fn reset(&mut self) {
        if let Some(s) = &mut self.stack {
            s.reset();
        }
    }
}
