//! The memory of a history actor: a window of past observation frames. The learner's
//! observation is `[frame ‖ window]`, the window `T` frames of the columns `cols` of the
//! frame, `stride` control steps apart, oldest first, zeros before the episode's first frame
//! (the frame-major layout [`hexapod_nn::ConvSpec`] convolves over).
//!
//! The same [`FrameStack`] builds the window for training (one per env, in the adapter), for
//! evaluation and for deployment ([`HistoryPolicy`]), so a policy acts the same run step by step
//! or on stored rows.

use serde::{Deserialize, Serialize};
use std::ops::Range;

use crate::offpolicy::Policy;

/// Shape of the window.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HistoryConfig {
    /// Frame columns each remembered frame keeps, concatenated in order.
    pub cols: Vec<Range<usize>>,
    /// Frames in the window `T` (the newest is the current frame).
    pub frames: usize,
    /// Control steps between remembered frames.
    pub stride: usize,
}

impl HistoryConfig {
    /// Channels per remembered frame.
    pub fn channels(&self) -> usize {
        self.cols.iter().map(|r| r.len()).sum()
    }

    /// Width of the window `T·C`.
    pub fn width(&self) -> usize {
        self.frames * self.channels()
    }

    /// The reflection of the window, given the frame's (`(index read, sign)` per frame column):
    /// each remembered frame is reflected as the frame is. An error names a kept column whose
    /// reflection the window does not keep.
    pub fn mirror(&self, frame: &[(usize, f32)]) -> Result<Vec<(usize, f32)>, String> {
        let kept: Vec<usize> = self.cols.iter().flat_map(|r| r.clone()).collect();
        let mut per_frame = Vec::with_capacity(kept.len());
        for &col in &kept {
            let &(src, sign) = frame.get(col).ok_or(format!("history: column {col} has no reflection"))?;
            let ch = kept.iter().position(|&k| k == src).ok_or(format!(
                "history: column {col} reflects to column {src}, which the window does not keep"
            ))?;
            per_frame.push((ch, sign));
        }
        let c = kept.len();
        Ok((0..self.frames).flat_map(|t| per_frame.iter().map(move |&(ch, g)| (t * c + ch, g))).collect())
    }

    /// Check the shape against a frame of `frame_dim` columns.
    pub fn validate(&self, frame_dim: usize) -> Result<(), String> {
        if self.frames == 0 || self.stride == 0 || self.channels() == 0 {
            return Err("history: frames, stride and the column count must be positive".into());
        }
        match self.cols.iter().find(|r| r.start > r.end || r.end > frame_dim) {
            Some(r) => Err(format!("history: column range {r:?} outside the {frame_dim}-wide frame")),
            None => Ok(()),
        }
    }
}

/// A ring of the last `(T − 1)·stride + 1` frames' kept columns.
#[derive(Clone, Debug)]
pub struct FrameStack {
    cfg: HistoryConfig,
    ring: Vec<f32>,
    /// Frames pushed since the last reset.
    pushed: usize,
}

impl FrameStack {
    /// An empty stack (call [`FrameStack::validate`]d configs only).
    pub fn new(cfg: HistoryConfig) -> Self {
        let slots = (cfg.frames - 1) * cfg.stride + 1;
        Self { ring: vec![0.0; slots * cfg.channels()], cfg, pushed: 0 }
    }

    /// The shape.
    pub fn config(&self) -> &HistoryConfig {
        &self.cfg
    }

    /// Forget every frame (episode start).
    pub fn reset(&mut self) {
        self.pushed = 0;
    }

    fn slots(&self) -> usize {
        (self.cfg.frames - 1) * self.cfg.stride + 1
    }

    /// Remember the kept columns of `frame`.
    pub fn push(&mut self, frame: &[f32]) {
        let (c, slot) = (self.cfg.channels(), self.pushed % self.slots());
        let mut at = slot * c;
        for r in &self.cfg.cols {
            self.ring[at..at + r.len()].copy_from_slice(&frame[r.clone()]);
            at += r.len();
        }
        self.pushed += 1;
    }

    /// Write the window (`T·C`, oldest first, zeros before the first frame) into `out`.
    pub fn write(&self, out: &mut [f32]) {
        let (c, t, s, slots) = (self.cfg.channels(), self.cfg.frames, self.cfg.stride, self.slots());
        for k in 0..t {
            // Frame k of the window lies (T − 1 − k)·stride steps back.
            let back = (t - 1 - k) * s;
            let dst = &mut out[k * c..(k + 1) * c];
            if back >= self.pushed {
                dst.fill(0.0);
            } else {
                let slot = (self.pushed - 1 - back) % slots;
                dst.copy_from_slice(&self.ring[slot * c..(slot + 1) * c]);
            }
        }
    }

    /// Push `frame` and write the learner's row `[frame ‖ window]` into `row`.
    pub fn push_row(&mut self, frame: &[f32], row: &mut [f32]) {
        self.push(frame);
        row[..frame.len()].copy_from_slice(frame);
        self.write(&mut row[frame.len()..]);
    }
}

/// A policy over `[frame ‖ window]` rows that takes one frame per call and keeps the window
/// itself: the deployment form of a history actor. Rows of one call are separate robots.
#[derive(Debug)]
pub struct HistoryPolicy<P> {
    /// The policy over full rows.
    pub inner: P,
    proto: FrameStack,
    stacks: Vec<FrameStack>,
    rows: Vec<f32>,
}

impl<P: Policy> HistoryPolicy<P> {
    /// Wrap `inner`, whose rows are a frame followed by `cfg`'s window.
    pub fn new(inner: P, cfg: HistoryConfig) -> Self {
        Self { inner, proto: FrameStack::new(cfg), stacks: Vec::new(), rows: Vec::new() }
    }
}

impl<P: Policy> Policy for HistoryPolicy<P> {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        let frame = obs.len() / n.max(1);
        let row = frame + self.proto.config().width();
        if self.stacks.len() < n {
            self.stacks.resize(n, self.proto.clone());
        }
        self.rows.resize(n * row, 0.0);
        for (i, s) in self.stacks.iter_mut().take(n).enumerate() {
            s.push_row(&obs[i * frame..(i + 1) * frame], &mut self.rows[i * row..(i + 1) * row]);
        }
        self.inner.act_deterministic(&self.rows, n, out);
    }

    fn reset_memory(&mut self) {
        self.stacks.iter_mut().for_each(FrameStack::reset);
        self.inner.reset_memory();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> HistoryConfig {
        HistoryConfig { cols: vec![1..2, 3..4], frames: 3, stride: 2 }
    }

    #[test]
    fn window_holds_every_strideth_frame_oldest_first_zero_padded() {
        let mut s = FrameStack::new(cfg());
        let frame = |k: f32| [k, 10.0 + k, -1.0, 20.0 + k];
        let mut out = [9.0; 6];
        s.push(&frame(0.0));
        s.write(&mut out);
        assert_eq!(out, [0.0, 0.0, 0.0, 0.0, 10.0, 20.0]);
        for k in 1..=5 {
            s.push(&frame(k as f32));
        }
        s.write(&mut out);
        // Newest frame 5, then 3, then 1.
        assert_eq!(out, [11.0, 21.0, 13.0, 23.0, 15.0, 25.0]);
        s.reset();
        s.push(&frame(7.0));
        s.write(&mut out);
        assert_eq!(out, [0.0, 0.0, 0.0, 0.0, 17.0, 27.0]);
    }

    #[test]
    fn the_window_reflects_frame_by_frame_and_refuses_an_unkept_twin() {
        // Frame columns 1 and 3 are each other's twins with a sign flip; 0 and 2 stay.
        let frame = [(0, 1.0), (3, -1.0), (2, 1.0), (1, -1.0)];
        let m = cfg().mirror(&frame).expect("both twins kept");
        assert_eq!(m, vec![(1, -1.0), (0, -1.0), (3, -1.0), (2, -1.0), (5, -1.0), (4, -1.0)]);
        let one = HistoryConfig { cols: vec![1..2], frames: 2, stride: 1 };
        assert!(one.mirror(&frame).expect_err("3 not kept").contains("does not keep"));
    }

    #[test]
    fn bad_columns_are_refused() {
        assert!(cfg().validate(4).is_ok());
        assert!(cfg().validate(3).expect_err("3..4 outside").contains("outside"));
    }
}
