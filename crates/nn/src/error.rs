//! What can go wrong building a [`crate::Network`] from its spec.

/// Error building a network.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum NetError {
    /// A branch column range lies outside the input.
    #[error("branch {branch}: column range {start}..{end} outside input width {inp}")]
    ColumnOutOfRange {
        /// Branch index.
        branch: usize,
        /// Range start.
        start: usize,
        /// Range end.
        end: usize,
        /// Input width.
        inp: usize,
    },
    /// A branch reads no column, or a width is zero.
    #[error("empty branch or zero width in network spec")]
    Empty,
    /// A branch's convolution does not fit its gathered columns.
    #[error("branch {branch}: convolution over {frames} frames × {channels} channels (kernel {kernel}) does not fit {width} columns")]
    ConvShape {
        /// Branch index.
        branch: usize,
        /// Frames.
        frames: usize,
        /// Channels per frame.
        channels: usize,
        /// Kernel length.
        kernel: usize,
        /// Gathered width.
        width: usize,
    },
}
