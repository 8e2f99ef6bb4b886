//! hexapod-rl
