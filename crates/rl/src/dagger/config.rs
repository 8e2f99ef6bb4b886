//! DAgger hyperparameters.

use serde::{Deserialize, Serialize};

/// DAgger configuration. The teacher is given by the caller (a policy over the env's frame
/// columns); these are the student's schedule and the aggregate's size.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DaggerConfig {
    /// The teacher's exported policy file (`policy_*.safetensors` of a run whose actor reads
    /// the env's whole frame, privileged slices included). Required with `algo = "dagger"`;
    /// a relative path is taken from the working directory. Default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub teacher: Option<std::path::PathBuf>,
    /// A blind policy file (the student's window and frame, e.g. a blind SAC run's) that labels,
    /// and while β lasts drives, the states with an obstacle's edge within `near_m` of the
    /// torso; `teacher` labels the rest. A teacher that sees a pit turns where no blind student
    /// can know of it; near the obstacle this one's actions follow from what the student reads.
    /// Default none: `teacher` labels every state.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub near_teacher: Option<std::path::PathBuf>,
    /// With `near_teacher`: the distance from the torso to the nearest obstacle's edge (a pit's
    /// rim, a hill's base) within which it labels \[m\] (default 0.8).
    pub near_m: f64,
    /// With `near_teacher`: the weight of the rows it labelled in the imitation loss, the
    /// other rows' being 1 (default 1: every row alike). Above 1 the student fits the near
    /// labels more closely at the far labels' cost (`losses/near_part` and `far_part` log the
    /// two parts of the unweighted loss, `losses/near_share` the near rows' share of a batch).
    pub near_weight: f32,
    /// With `near_teacher`: the states whose obstacle edge lies farther than `near_m` but
    /// within this distance of the torso are left unlabelled and not stored \[m\]. Neither
    /// teacher's action there follows from what the student reads: the privileged one already
    /// turns for what it sees, the blind one acts as it would on bare ground, which is its own
    /// walk, not the privileged teacher's. The student's action there is what it learns from
    /// the other states. Default 0: every state is labelled.
    pub unlabelled_to_m: f64,
    /// Also store the left–right mirror image of every labelled state, with the mirrored label
    /// and the same near flag (default false; see [`crate::mirror`]). Needs an env with
    /// [`crate::VecEnv::mirror`]; the aggregate then fills twice as fast.
    pub mirror: bool,
    /// With `mirror`: reflect the states that `near_teacher` labelled too (default true).
    /// False keeps the near labels as that teacher gave them and reflects the far ones alone:
    /// a near teacher that turns one way more often than the other would, reflected, also be
    /// taught its own reaction's mirror image, which it never executed.
    pub mirror_near: bool,
    /// Adam learning rate of the student (default 5e-4).
    pub lr: f32,
    /// Decoupled weight decay λ of the student's Adam steps (AdamW: every weight shrinks by
    /// `lr·λ` per step before it; default 0: none). Against the gap between the student's error
    /// on the stored states and on the new ones it meets.
    pub weight_decay: f32,
    /// Minibatch size \[labelled states\] (default 256).
    pub batch_size: usize,
    /// States kept in the aggregate; the oldest are overwritten once it is full \[states\]
    /// (default 200 000: ≈ 1 GB at the blind actor's 1 250-float rows).
    pub buffer_size: usize,
    /// Env steps driven by the teacher alone before the first gradient step (default 5 000).
    pub learning_starts: u64,
    /// Env steps over which the teacher's share β of the executed actions falls linearly from
    /// 1 to 0 after `learning_starts`; the student drives alone after that (default 50 000).
    pub teacher_decay_steps: u64,
    /// Gradient steps per env transition (default 1).
    pub updates_per_step: usize,
    /// Seed of the student's init, the β draws and the minibatches (`hexapod train` sets it
    /// from the run's `seed`; default 1).
    pub seed: u64,
}

impl Default for DaggerConfig {
    fn default() -> Self {
        Self {
            teacher: None,
            near_teacher: None,
            near_m: 0.8,
            near_weight: 1.0,
            unlabelled_to_m: 0.0,
            mirror: false,
            mirror_near: true,
            lr: 5e-4,
            weight_decay: 0.0,
            batch_size: 256,
            buffer_size: 200_000,
            learning_starts: 5_000,
            teacher_decay_steps: 50_000,
            updates_per_step: 1,
            seed: 1,
        }
    }
}

impl DaggerConfig {
    /// Rejects out-of-range values (named in the error).
    pub fn validate(&self) -> Result<(), crate::RlError> {
        crate::check_range("dagger.near_m", self.near_m, 0.0, 3.0)?;
        crate::check_range("dagger.near_weight", self.near_weight.into(), 0.0, 100.0)?;
        if self.unlabelled_to_m != 0.0 {
            crate::check_range("dagger.unlabelled_to_m", self.unlabelled_to_m, self.near_m, 3.0)?;
        }
        if !self.mirror_near && !self.mirror {
            return Err(crate::RlError::Config(
                "dagger.mirror_near = false needs dagger.mirror = true".into(),
            ));
        }
        crate::check_range("dagger.lr", self.lr.into(), 0.0, 1.0)?;
        crate::check_range("dagger.weight_decay", self.weight_decay.into(), 0.0, 1.0)?;
        crate::check_range("dagger.batch_size", self.batch_size as f64, 1.0, f64::MAX)?;
        crate::check_range("dagger.buffer_size", self.buffer_size as f64, 1.0, f64::MAX)?;
        crate::check_range("dagger.updates_per_step", self.updates_per_step as f64, 1.0, 64.0)
    }
}
