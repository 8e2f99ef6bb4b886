//! hexapod-nn
