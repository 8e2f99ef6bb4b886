//! hexapod-env
