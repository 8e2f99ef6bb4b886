//! The four mutations of a valid file.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// How a mutant differs from its source.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MutationKind {
    /// 1 to 4 random bits flipped.
    Flip,
    /// Cut at a random length (0 to len − 1).
    Truncate,
    /// 1 to 16 random bytes inserted at a random place.
    Insert,
    /// A run of 1 to 16 bytes set to zero.
    Zero,
}

/// Every kind, in the order [`mutate`] cycles through them.
pub const KINDS: [MutationKind; 4] =
    [MutationKind::Flip, MutationKind::Truncate, MutationKind::Insert, MutationKind::Zero];

/// A mutant of `src` of the given kind (`src` must not be empty).
pub fn mutate(src: &[u8], kind: MutationKind, rng: &mut ChaCha8Rng) -> Vec<u8> {
    let mut out = src.to_vec();
    let n = src.len();
    match kind {
        MutationKind::Flip => {
            for _ in 0..rng.gen_range(1..=4) {
                out[rng.gen_range(0..n)] ^= 1 << rng.gen_range(0..8);
            }
        }
        MutationKind::Truncate => out.truncate(rng.gen_range(0..n)),
        MutationKind::Insert => {
            let at = rng.gen_range(0..=n);
            let bytes: Vec<u8> = (0..rng.gen_range(1..=16)).map(|_| rng.gen()).collect();
            out.splice(at..at, bytes);
        }
        MutationKind::Zero => {
            let at = rng.gen_range(0..n);
            let end = (at + rng.gen_range(1..=16)).min(n);
            out[at..end].fill(0);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn each_kind_changes_what_it_says_and_seeds_repeat() {
        let src: Vec<u8> = (1..=200).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let flip = mutate(&src, MutationKind::Flip, &mut rng);
        assert_eq!(flip.len(), src.len());
        assert!((1..=4).contains(&flip.iter().zip(&src).filter(|(a, b)| a != b).count()));
        assert!(mutate(&src, MutationKind::Truncate, &mut rng).len() < src.len());
        let ins = mutate(&src, MutationKind::Insert, &mut rng);
        assert!((src.len() + 1..=src.len() + 16).contains(&ins.len()));
        let zero = mutate(&src, MutationKind::Zero, &mut rng);
        assert!(zero.contains(&0) && zero.len() == src.len());
        let again = mutate(&src, MutationKind::Flip, &mut ChaCha8Rng::seed_from_u64(3));
        assert_eq!(again, flip);
    }
}
