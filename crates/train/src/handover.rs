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
    shadow: bool,
    near_act: Vec<f32>,
    /// Steps driven by `near` (in shadow mode: where it would have) since the controller was
    /// built.
    pub near_steps: u64,
    /// In shadow mode: how far the driving policy's actions lie from the near policy's, by the
    /// obstacle edge's distance from the torso.
    pub gap: ShadowGap,
}

/// Mean squared gap `Σ_j (a_j − a*_j)² / A` between the driving policy's action and the near
/// policy's, the imitation loss's measure, over the steps in each distance band (edges in
/// metres from the torso to the obstacle's edge: ≤ 0 on a hill's flank or over a pit).
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct ShadowGap {
    /// Upper edges of the bands \[m\]: ≤ 0, ≤ 0.2, ≤ 0.4, ≤ 0.8, ≤ 3.
    pub upper_m: Vec<f32>,
    /// Steps in each band.
    pub steps: Vec<u64>,
    /// Sum of the per-step gaps in each band (divide by `steps` for the mean).
    pub sum: Vec<f64>,
    /// The same sums over the steering entries alone (turn, stride, body height: the action's
    /// entries from the 19th on), each step's gap the mean over those; zeros without steering.
    pub steer_sum: Vec<f64>,
}

const BANDS_M: [f32; 5] = [0.0, 0.2, 0.4, 0.8, 3.0];
/// Joint residuals at the head of every action; steering entries follow.
const JOINTS: usize = 18;

impl ShadowGap {
    fn new() -> Self {
        let zeros = vec![0.0; BANDS_M.len()];
        Self {
            upper_m: BANDS_M.to_vec(),
            steps: vec![0; BANDS_M.len()],
            sum: zeros.clone(),
            steer_sum: zeros,
        }
    }

    fn add(&mut self, distance: f32, a: &[f32], b: &[f32]) {
        let Some(k) = BANDS_M.iter().position(|&u| distance <= u) else { return };
        let mean_sq = |x: &[f32], y: &[f32]| -> f64 {
            let s: f32 = x.iter().zip(y).map(|(p, q)| (p - q) * (p - q)).sum();
            f64::from(s / x.len().max(1) as f32)
        };
        self.steps[k] += 1;
        self.sum[k] += mean_sq(a, b);
        if a.len() > JOINTS {
            self.steer_sum[k] += mean_sq(&a[JOINTS..], &b[JOINTS..]);
        }
    }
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
        let near_act = vec![0.0; f.act_dim];
        let (shadow, gap) = (false, ShadowGap::new());
        Ok(Self { far, near, near_m, name, stack, row, shadow, near_act, near_steps: 0, gap })
    }

    /// Shadow mode: `far` drives everywhere, and within `near_m` of an obstacle `near`'s action
    /// is only computed and its gap to `far`'s logged ([`Self::gap`]): the student's fit to its
    /// near labels, on its own approach.
    pub fn shadow(mut self) -> Self {
        self.shadow = true;
        self.name = format!("shadowed within {} m", self.near_m);
        self
    }
}

impl Controller for HandoverController {
    fn name(&self) -> String {
        self.name.clone()
    }

    fn act(&mut self, env: &HexapodEnv, obs: &[f32], _t: f64, out: &mut [f32]) -> Result<(), TrainError> {
        let Some(cols) = ObstacleCols::of(env.layout()) else {
            return Err(TrainError::Config {
                path: "handover".into(),
                reason: "the handover needs the frame's obstacle slice: the far policy's \
                         `env.obs.privileged`"
                    .into(),
            });
        };
        match &mut self.stack {
            Some(s) => s.push_row(&obs[..self.far.frame_dim()], &mut self.row),
            None => self.row.copy_from_slice(&obs[..self.far.meta.obs_dim]),
        }
        let near = cols.is_near(obs, self.near_m);
        self.near_steps += u64::from(near);
        if near && !self.shadow {
            self.near.act_rows(&self.row, 1, out);
            return Ok(());
        }
        self.far.act_rows(&self.row, 1, out);
        if near {
            self.near.act_rows(&self.row, 1, &mut self.near_act);
            self.gap.add(obs[cols.distance], out, &self.near_act);
        }
        Ok(())
    }

    fn reset(&mut self) {
        if let Some(s) = &mut self.stack {
            s.reset();
        }
    }
}
