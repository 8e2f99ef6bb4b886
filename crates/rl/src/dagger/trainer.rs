//! The DAgger loop. Each vector step: the teacher labels every env's state (it reads the first
//! `frame_dim` columns of the row: the frame, without the student's window), the student acts,
//! each env executes the teacher's action with probability β ([`teacher_share`]) and the
//! student's otherwise, the labelled states join the aggregate, the envs step, and the student
//! takes `updates_per_step × num_envs` Adam steps on minibatches of the aggregate.

use std::ops::ControlFlow;

use rand::Rng;

use super::agent::{Dagger, DaggerLosses};
use super::aggregate::{Aggregate, Batch};
use super::config::DaggerConfig;
use super::loss::teacher_share;
use crate::env::{StepBatch, VecEnv};
use crate::loop_time::{timed, LoopTime};
use crate::mirror::Mirror;
use crate::offpolicy::{OffPolicyInitError, Policy, TrainEvent};

/// The labelling side of a DAgger run: a policy over the rows that can say which of its last
/// call's rows a near teacher labelled (`dagger.near_weight` weighs those in the loss).
pub trait Labeller: Policy {
    /// Whether row `i` of the last `act_deterministic` call was labelled by a near teacher.
    /// Default: none was.
    fn labelled_near(&self, _i: usize) -> bool {
        false
    }

    /// Whether row `i` of the last call is left unlabelled (its label is not stored).
    /// Default: every row is labelled.
    fn unlabelled(&self, _i: usize) -> bool {
        false
    }
}

/// Loop state that persists between chunks.
#[derive(Clone, Debug)]
pub struct DaggerTrainer {
    /// Schedule.
    pub cfg: DaggerConfig,
    /// Env transitions so far.
    pub env_steps: u64,
    /// Gradient steps so far.
    pub updates: u64,
    /// Where the wall-clock time of [`Self::run`] went since this trainer was built: acting
    /// (teacher and student), env steps, storing, gradient steps.
    pub time: LoopTime,
    aggregate: Aggregate,
    frame_dim: usize,
    obs: Vec<f32>,
    act: Vec<f32>,
    teacher_in: Vec<f32>,
    teacher_act: Vec<f32>,
    step: StepBatch,
    batch: Batch,
    weights: Vec<f32>,
    mirror: Option<Mirrored>,
}

/// The env's reflection and room for one reflected state and label.
#[derive(Clone, Debug)]
struct Mirrored {
    map: Mirror,
    row: Vec<f32>,
    label: Vec<f32>,
}

impl DaggerTrainer {
    /// Resets `env` with `seed`; the teacher reads the first `frame_dim` columns of each row.
    /// With `cfg.mirror` the env's reflection is taken now (an env without a valid one is a
    /// config error naming `dagger.mirror`).
    pub fn new<E: VecEnv>(
        cfg: DaggerConfig,
        env: &mut E,
        frame_dim: usize,
        seed: u64,
    ) -> Result<Self, OffPolicyInitError<E::Error>> {
        let (n, o, a) = (env.num_envs(), env.obs_dim(), env.act_dim());
        let frame_dim = frame_dim.min(o);
        let mirror = match cfg.mirror {
            true => Some(Mirrored {
                map: Mirror::of_env(env, "dagger.mirror")?,
                row: vec![0.0; o],
                label: vec![0.0; a],
            }),
            false => None,
        };
        let mut obs = vec![0.0; n * o];
        env.reset(seed, &mut obs).map_err(OffPolicyInitError::Env)?;
        Ok(Self {
            aggregate: Aggregate::new(cfg.buffer_size, o, a),
            cfg,
            env_steps: 0,
            updates: 0,
            time: LoopTime::default(),
            frame_dim,
            obs,
            act: vec![0.0; n * a],
            teacher_in: vec![0.0; n * frame_dim],
            teacher_act: vec![0.0; n * a],
            step: StepBatch::new(n, o),
            batch: Batch::default(),
            weights: vec![],
            mirror,
        })
    }

    /// Labelled states gathered (≤ `buffer_size`).
    pub fn aggregate_len(&self) -> usize {
        self.aggregate.len
    }

    /// Runs `vector_steps` vector steps. Returns `Ok(Break)` if the hook asked to stop.
    pub fn run<E: VecEnv>(
        &mut self,
        student: &mut Dagger,
        teacher: &mut dyn Labeller,
        env: &mut E,
        vector_steps: u64,
        hook: &mut dyn FnMut(TrainEvent<'_, DaggerLosses>) -> ControlFlow<()>,
    ) -> Result<ControlFlow<()>, E::Error> {
        let (n, o, a) = (env.num_envs(), env.obs_dim(), env.act_dim());
        for _ in 0..vector_steps {
            let mut time = self.time;
            let beta = teacher_share(self.env_steps, self.cfg.learning_starts, self.cfg.teacher_decay_steps);
            timed(&mut time.act_s, || self.choose_actions(student, teacher, (n, o, a), beta));
            timed(&mut time.store_s, || self.store(teacher, (n, o, a)));
            timed(&mut time.env_s, || env.step(&self.act, &mut self.step))?;
            self.obs.copy_from_slice(&self.step.obs);
            self.env_steps += n as u64;
            self.time = time;
            // Nothing to regress on yet: before `learning_starts`, or every state so far unlabelled.
            if self.env_steps < self.cfg.learning_starts || self.aggregate.len == 0 {
                continue;
            }
            let mut update_s = self.time.update_s;
            let flow = timed(&mut update_s, || self.regress(student, n, beta as f32, hook));
            self.time.update_s = update_s;
            if flow.is_break() {
                return Ok(ControlFlow::Break(()));
            }
        }
        Ok(ControlFlow::Continue(()))
    }

    /// Stores every labelled row with its label (and, with `mirror`, their reflections: the near
    /// rows' too unless `mirror_near` is false).
    fn store(&mut self, teacher: &dyn Labeller, (n, o, a): (usize, usize, usize)) {
        for i in (0..n).filter(|&i| !teacher.unlabelled(i)) {
            let (row, label) = (&self.obs[i * o..(i + 1) * o], &self.teacher_act[i * a..(i + 1) * a]);
            let near = teacher.labelled_near(i);
            self.aggregate.push(row, label, near);
            if let Some(m) = self.mirror.as_mut().filter(|_| self.cfg.mirror_near || !near) {
                m.map.obs.apply(row, &mut m.row);
                m.map.act.apply(label, &mut m.label);
                self.aggregate.push(&m.row, &m.label, near);
            }
        }
    }

    /// The teacher's labels of the current rows, and the executed actions: each env's row is
    /// the teacher's with probability `beta`, else the student's.
    fn choose_actions(
        &mut self,
        student: &mut Dagger,
        teacher: &mut dyn Labeller,
        dims: (usize, usize, usize),
        beta: f64,
    ) {
        let ((n, o, a), d) = (dims, self.frame_dim);
        for i in 0..n {
            self.teacher_in[i * d..(i + 1) * d].copy_from_slice(&self.obs[i * o..i * o + d]);
        }
        teacher.act_deterministic(&self.teacher_in, n, &mut self.teacher_act);
        if beta < 1.0 {
            student.act_deterministic(&self.obs, n, &mut self.act);
        }
        for i in 0..n {
            if beta >= 1.0 || student.rng.gen::<f64>() < beta {
                self.act[i * a..(i + 1) * a].copy_from_slice(&self.teacher_act[i * a..(i + 1) * a]);
            }
        }
    }

    fn regress(
        &mut self,
        student: &mut Dagger,
        n: usize,
        beta: f32,
        hook: &mut dyn FnMut(TrainEvent<'_, DaggerLosses>) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let b = self.cfg.batch_size;
        for _ in 0..self.cfg.updates_per_step * n {
            self.aggregate.sample(b, &mut student.rng, &mut self.batch);
            let w = self.cfg.near_weight;
            self.weights.clear();
            self.weights.extend(self.batch.near.iter().map(|&near| if near { w } else { 1.0 }));
            student.update(&self.batch.rows, &self.batch.labels, &self.weights);
            self.updates += 1;
            let losses = parts(student.row_errors(), &self.batch.near, beta);
            let ev = TrainEvent::Update { env_steps: self.env_steps, updates: self.updates, losses: &losses };
            if hook(ev).is_break() {
                return ControlFlow::Break(());
            }
        }
        ControlFlow::Continue(())
    }
}

/// The minibatch's unweighted imitation loss, split into the near teacher's rows and the rest.
pub(super) fn parts(row_err: &[f32], near: &[bool], teacher_share: f32) -> DaggerLosses {
    let n = row_err.len().max(1) as f32;
    let (mut near_part, mut far_part, mut near_rows) = (0.0, 0.0, 0usize);
    for (&e, &is_near) in row_err.iter().zip(near) {
        if is_near {
            near_part += e;
            near_rows += 1;
        } else {
            far_part += e;
        }
    }
    let (near_part, far_part) = (near_part / n, far_part / n);
    let near_share = near_rows as f32 / n;
    DaggerLosses { imitation_loss: near_part + far_part, near_part, far_part, near_share, teacher_share }
}

impl crate::checkpoint::Checkpoint for DaggerTrainer {
    /// Counters only: a resumed run gathers a fresh aggregate.
    fn save(&self, w: &mut crate::checkpoint::TensorWriter) {
        crate::checkpoint::save_counters(w, self.env_steps, self.updates);
    }

    fn load(
        &mut self,
        r: &crate::checkpoint::TensorReader<'_>,
    ) -> Result<(), crate::checkpoint::CheckpointError> {
        (self.env_steps, self.updates) = crate::checkpoint::load_counters(r)?;
        Ok(())
    }
}
