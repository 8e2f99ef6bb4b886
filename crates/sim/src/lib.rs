//! hexapod-sim
