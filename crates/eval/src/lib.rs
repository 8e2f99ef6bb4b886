//! hexapod-eval
