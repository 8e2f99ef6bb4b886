//! hexapod-terrain
