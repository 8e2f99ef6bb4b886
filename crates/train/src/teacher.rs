//! DAgger's labels: the privileged teacher alone, or split by the simulator's distance to the
//! nearest obstacle between it and a second, blind teacher (`dagger.near_teacher`). A teacher
//! that sees a pit coming turns where no blind student can know of it; near an obstacle the
//! blind teacher's actions follow from the student's own observations, so there the student is
//! taught what it can learn, and the privileged teacher's straight walk everywhere else.

use hexapod_rl::{ExportedPolicy, Labeller, Policy};

/// Where the obstacle slice's kind and edge distance sit in a frame (`crate::privileged`'s
/// `obstacle`: kind −1 pit / +1 hill / 0 none, then the distance to its edge in metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObstacleCols {
    /// Column of the obstacle's kind.
    pub kind: usize,
    /// Column of the distance from the torso to the obstacle's edge \[m\].
    pub distance: usize,
}

impl ObstacleCols {
    /// The columns of `layout`'s obstacle slice; `None` if its frame has none (no
    /// `env.obs.privileged`).
    pub fn of(layout: &hexapod_env::obs::ObsLayout) -> Option<Self> {
        let start = layout.get("obstacle")?.range.start;
        Some(Self { kind: start, distance: start + 1 })
    }

    /// Whether `frame` has an obstacle whose edge lies within `near_m` of the torso.
    pub fn is_near(&self, frame: &[f32], near_m: f32) -> bool {
        frame[self.kind] != 0.0 && frame[self.distance] <= near_m
    }
}

/// The blind teacher of the states near an obstacle.
#[derive(Debug)]
struct Near {
    policy: ExportedPolicy,
    cols: ObstacleCols,
    near_m: f32,
    unlabelled_to_m: f32,
    frames: Vec<f32>,
    far_act: Vec<f32>,
    near_act: Vec<f32>,
    close: Vec<bool>,
    skipped: Vec<bool>,
    labelled: u64,
}

/// The labelling teacher of a DAgger run.
#[derive(Debug)]
pub struct Teacher {
    far: ExportedPolicy,
    near: Option<Near>,
}

impl Teacher {
    /// The privileged teacher `far` alone: it reads each row's frame.
    pub fn single(far: ExportedPolicy) -> Self {
        Self { far, near: None }
    }

    /// `far` labels every state but those whose frame (`cols`) has an obstacle within `near_m`
    /// metres, which `near` labels from the student's whole row (frame and window).
    pub fn split(far: ExportedPolicy, near: ExportedPolicy, cols: ObstacleCols, near_m: f32) -> Self {
        let near = Near {
            policy: near,
            cols,
            near_m,
            unlabelled_to_m: 0.0,
            frames: vec![],
            far_act: vec![],
            near_act: vec![],
            close: vec![],
            skipped: vec![],
            labelled: 0,
        };
        Self { far, near: Some(near) }
    }

    /// With a split: the states whose obstacle lies farther than `near_m` but within `to_m`
    /// metres are left unlabelled (`dagger.unlabelled_to_m`; 0: none).
    pub fn with_unlabelled_to(mut self, to_m: f32) -> Self {
        if let Some(n) = self.near.as_mut() {
            n.unlabelled_to_m = to_m;
        }
        self
    }

    /// How many of a row's leading columns the teacher reads: the frame alone, or the
    /// student's whole row when a blind teacher shares the labels.
    pub fn row_width(&self) -> usize {
        self.near.as_ref().map_or(self.far.meta.obs_dim, |n| n.policy.meta.obs_dim)
    }

    /// States the blind teacher has labelled so far (0 without one).
    pub fn near_labels(&self) -> u64 {
        self.near.as_ref().map_or(0, |n| n.labelled)
    }
}

impl Policy for Teacher {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        let Some(near) = self.near.as_mut() else { return self.far.act_rows(obs, n, out) };
        let (row, frame, a) = (near.policy.meta.obs_dim, self.far.meta.obs_dim, self.far.meta.act_dim);
        near.frames.clear();
        for i in 0..n {
            near.frames.extend_from_slice(&obs[i * row..i * row + frame]);
        }
        near.close.clear();
        near.skipped.clear();
        for i in 0..n {
            let f = &near.frames[i * frame..(i + 1) * frame];
            let close = near.cols.is_near(f, near.near_m);
            near.close.push(close);
            near.skipped.push(!close && near.cols.is_near(f, near.unlabelled_to_m));
        }
        let closes = near.close.iter().filter(|&&c| c).count();
        near.labelled += closes as u64;
        // Each teacher runs only where it labels something (one env: one of the two).
        near.far_act.resize(n * a, 0.0);
        near.near_act.resize(n * a, 0.0);
        if closes < n {
            self.far.act_rows(&near.frames, n, &mut near.far_act);
        }
        if closes > 0 {
            near.policy.act_rows(obs, n, &mut near.near_act);
        }
        for (i, &c) in near.close.iter().enumerate() {
            let src = if c { &near.near_act } else { &near.far_act };
            out[i * a..(i + 1) * a].copy_from_slice(&src[i * a..(i + 1) * a]);
        }
    }
}

impl Labeller for Teacher {
    fn labelled_near(&self, i: usize) -> bool {
        self.near.as_ref().is_some_and(|n| n.close.get(i).copied().unwrap_or(false))
    }

    fn unlabelled(&self, i: usize) -> bool {
        self.near.as_ref().is_some_and(|n| n.skipped.get(i).copied().unwrap_or(false))
    }
}

#[cfg(test)]
mod tests {
    use super::ObstacleCols;

    #[test]
    fn only_an_obstacle_within_reach_is_near() {
        let cols = ObstacleCols { kind: 0, distance: 1 };
        assert!(cols.is_near(&[-1.0, 0.5], 0.8), "a pit 0.5 m ahead");
        assert!(cols.is_near(&[1.0, -0.2], 0.8), "on a hill's flank");
        assert!(!cols.is_near(&[-1.0, 0.9], 0.8), "a pit beyond reach");
        // No obstacle: the slice reads zeros, distance 0 included.
        assert!(!cols.is_near(&[0.0, 0.0], 0.8));
    }
}
