//! Mirror-symmetry augmentation of off-policy data (not in the paper).
//!
//! A robot that is symmetric about its sagittal plane, on terrain whose distribution is too, has a
//! mirror twin for every transition: reflect the state, the action and the next state, keep the
//! reward. Storing both in replay doubles the data for free and, more to the point, leaves the
//! learner no reason to prefer one side: a policy fitted to mirrored data cannot settle on a fixed
//! detour to the left on ground that gives no cue, the failure docs/experiments/slope.md records for
//! the avoid tasks (EXP-slope-01; mirroring fixed it in EXP-slope-03). The environment supplies the reflection (see [`crate::VecEnv::mirror`]).

use crate::RlError;

/// `out[i] = sign[i] · x[src[i]]`: a permutation with sign flips, its own inverse.
#[derive(Clone, Debug, PartialEq)]
pub struct SignedPerm {
    src: Vec<usize>,
    sign: Vec<f32>,
}

impl SignedPerm {
    /// Builds the map from `(source index, sign)` per output entry. Rejects anything that is not
    /// a permutation, a sign other than ±1, or a map that is not an involution (mirroring twice
    /// must give back the original).
    pub fn new(entries: &[(usize, f32)]) -> Result<Self, RlError> {
        let n = entries.len();
        let mut seen = vec![false; n];
        for (i, &(s, g)) in entries.iter().enumerate() {
            if s >= n || std::mem::replace(&mut seen[s], true) {
                return Err(RlError::Config(format!(
                    "mirror: entry {i} reads index {s}, not a permutation of {n}"
                )));
            }
            if g != 1.0 && g != -1.0 {
                return Err(RlError::Config(format!("mirror: entry {i} has sign {g}, expected ±1")));
            }
        }
        for (i, &(s, g)) in entries.iter().enumerate() {
            let (back, g2) = entries[s];
            if back != i || g * g2 != 1.0 {
                return Err(RlError::Config(format!("mirror: entry {i} does not map back to itself")));
            }
        }
        Ok(Self { src: entries.iter().map(|e| e.0).collect(), sign: entries.iter().map(|e| e.1).collect() })
    }

    /// Width of the vectors it maps.
    pub fn len(&self) -> usize {
        self.src.len()
    }

    /// Whether it maps empty vectors.
    pub fn is_empty(&self) -> bool {
        self.src.is_empty()
    }

    /// Writes the reflection of `x` into `out` (both [`Self::len`] wide).
    pub fn apply(&self, x: &[f32], out: &mut [f32]) {
        debug_assert!(x.len() == self.len() && out.len() == self.len());
        for ((o, &s), &g) in out.iter_mut().zip(&self.src).zip(&self.sign) {
            *o = g * x[s];
        }
    }
}

/// An environment's reflection as it declares it: `(index read, sign)` per output entry, for the
/// observation and the action. Checked by [`Mirror::new`].
#[derive(Clone, Debug, PartialEq)]
pub struct MirrorMap {
    /// Observation entries.
    pub obs: Vec<(usize, f32)>,
    /// Action entries.
    pub act: Vec<(usize, f32)>,
}

/// The checked reflection of an environment's observations and actions.
#[derive(Clone, Debug, PartialEq)]
pub struct Mirror {
    /// Observation map.
    pub obs: SignedPerm,
    /// Action map.
    pub act: SignedPerm,
}

impl Mirror {
    /// Checks both halves of `map` (see [`SignedPerm::new`]).
    pub fn new(map: &MirrorMap) -> Result<Self, RlError> {
        Ok(Self { obs: SignedPerm::new(&map.obs)?, act: SignedPerm::new(&map.act)? })
    }

    /// The checked reflection `env` declares, for the config key `knob` that asked for it: an
    /// env without one, an invalid one, or one whose widths are not the env's is a config error
    /// naming `knob`.
    pub fn of_env<E: crate::VecEnv>(env: &E, knob: &str) -> Result<Self, RlError> {
        let declared = env
            .mirror()
            .ok_or_else(|| RlError::Config(format!("`{knob}`: this env has no mirror symmetry")))?;
        let map = Self::new(&declared)
            .map_err(|e| RlError::Config(format!("`{knob}`: the env's reflection is invalid: {e}")))?;
        let (o, a) = (env.obs_dim(), env.act_dim());
        if map.obs.len() != o || map.act.len() != a {
            return Err(RlError::Config(format!(
                "`{knob}`: the env's reflection maps {}/{} values, the env has {o}/{a}",
                map.obs.len(),
                map.act.len()
            )));
        }
        Ok(map)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn swap_with_sign_is_its_own_inverse() {
        let m = SignedPerm::new(&[(1, 1.0), (0, 1.0), (2, -1.0)]).expect("valid");
        let x = [1.0, 2.0, 3.0];
        let mut y = [0.0; 3];
        m.apply(&x, &mut y);
        assert_eq!(y, [2.0, 1.0, -3.0]);
        let mut z = [0.0; 3];
        m.apply(&y, &mut z);
        assert_eq!(z, x);
    }

    #[test]
    fn rejects_non_permutations_bad_signs_and_non_involutions() {
        assert!(SignedPerm::new(&[(0, 1.0), (0, 1.0)]).is_err(), "index read twice");
        assert!(SignedPerm::new(&[(0, 1.0), (2, 1.0)]).is_err(), "index out of range");
        assert!(SignedPerm::new(&[(0, 0.5)]).is_err(), "sign not ±1");
        assert!(SignedPerm::new(&[(1, 1.0), (2, 1.0), (0, 1.0)]).is_err(), "3-cycle");
        assert!(SignedPerm::new(&[(1, 1.0), (0, -1.0)]).is_err(), "swap whose signs do not cancel");
    }
}
