//! A history policy's window (`hexapod_rl::history::FrameStack`) as graph state: the memory
//! comes in as one input and leaves, updated, as one output, so that the caller feeds each
//! step's `history_out` back as the next step's `history`.
//!
//! With `T` frames `stride` steps apart of `C` kept channels, the memory is the kept columns of
//! the last `L = (T − 1)·stride` frames, oldest first: `[batch, L·C]`, all zeros at episode
//! start (the frame stack's zeros before the first frame). One step:
//! `kept = Gather(obs, history columns)` `[batch, C]`,
//! `full = Concat(history, kept)` `[batch, (L + 1)·C]` (frame `i` lies `L − i` steps back),
//! `window = Gather(full, frames 0, stride, …, L)` `[batch, T·C]` (oldest first, as the frame
//! stack writes it), `history_out = Gather(full, frames 1 … L)`, and the actor's row is
//! `Concat(obs, window)`. A one-frame window needs no memory: the graph then has no pair.

use crate::graph::{Attr, Graph};
use crate::model::{INPUT_NAME, MEMORY_IN_NAME};
use hexapod_rl::HistoryConfig;

/// Width `L·C` of the memory of `h` (0 for a one-frame window).
pub fn memory_width(h: &HistoryConfig) -> usize {
    (h.frames - 1) * h.stride * h.channels()
}

/// Adds the inputs (`obs` `[batch, frame_dim]`, and the memory) and the ops that build the
/// actor's row; returns the row and, with a memory, the next memory's value and width.
pub(crate) fn window_row(
    g: &mut Graph,
    h: &HistoryConfig,
    frame_dim: usize,
) -> (String, Option<(String, usize)>) {
    g.inputs.push((INPUT_NAME.into(), frame_dim));
    let kept_cols = h.cols.iter().flat_map(|r| r.clone()).map(|c| c as i64).collect();
    let kept = g.gather_cols(INPUT_NAME.into(), kept_cols, "history.cols".into());
    let (c, width) = (h.channels(), memory_width(h));
    if width == 0 {
        let row = g.node("Concat", vec![INPUT_NAME.into(), kept], vec![("axis", Attr::Int(1))]);
        return (row, None);
    }
    g.inputs.push((MEMORY_IN_NAME.into(), width));
    let full = g.node("Concat", vec![MEMORY_IN_NAME.into(), kept], vec![("axis", Attr::Int(1))]);
    let frames = |fs: Vec<usize>| -> Vec<i64> {
        fs.iter().flat_map(|i| i * c..(i + 1) * c).map(|v| v as i64).collect()
    };
    let picked = frames((0..h.frames).map(|k| k * h.stride).collect());
    let window = g.gather_cols(full.clone(), picked, "history.window".into());
    let next = g.gather_cols(full, frames((1..=width / c).collect()), "history.shift".into());
    let row = g.node("Concat", vec![INPUT_NAME.into(), window], vec![("axis", Attr::Int(1))]);
    (row, Some((next, width)))
}
