//! TD3 (Fujimoto et al. 2018): clipped double Q, target policy smoothing, delayed actor and
//! target updates, Gaussian exploration noise.
//!
//! Target: `a' = clip(π'(s') + clip(N(0, σ̃²), −c, c), −1, 1)`,
//! `ŷ = r + γ(1 − d)·min_i Q'_i(s', a')`; critics minimise eq. 4; every `policy_delay`
//! updates the actor maximises `mean Q_1(s, π(s))` and all targets move by Polyak τ.

mod agent;

pub use agent::{Td3, Td3Config, Td3Losses};
