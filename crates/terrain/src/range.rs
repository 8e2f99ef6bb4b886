//! A closed interval from which a seeded generator draws a value.

use rand::Rng;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::ser::{SerializeSeq, Serializer};
use serde::{Deserialize, Serialize};

use crate::error::{Result, TerrainError};

/// A closed interval `[min, max]`, drawn uniformly. Written `[min, max]` in TOML/JSON, or a single number for
/// a fixed value (`--set hill.height_m=0.2` or `--set hill.height_m=[0.15,0.25]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeedRange {
    /// Lower bound (inclusive).
    pub min: f64,
    /// Upper bound (inclusive).
    pub max: f64,
}

impl SeedRange {
    /// The interval `[min, max]`.
    pub const fn new(min: f64, max: f64) -> Self {
        Self { min, max }
    }

    /// The single value `v`.
    pub const fn fixed(v: f64) -> Self {
        Self { min: v, max: v }
    }

    /// A uniform draw; always `min` when the interval is a point (so no randomness is consumed).
    pub fn sample(&self, rng: &mut impl Rng) -> f64 {
        if self.max > self.min {
            rng.gen_range(self.min..=self.max)
        } else {
            self.min
        }
    }

    /// Checks `lo ≤ min ≤ max ≤ hi` with finite bounds, naming `field`.
    pub fn validate(&self, field: &str, lo: f64, hi: f64) -> Result<()> {
        let ok = self.min.is_finite() && self.max.is_finite() && self.min <= self.max;
        if ok && self.min >= lo && self.max <= hi {
            return Ok(());
        }
        Err(TerrainError::param(field, self, format!("must be min ≤ max within [{lo}, {hi}]")))
    }

    /// The smallest |v| over the interval.
    pub fn min_abs(&self) -> f64 {
        if self.min <= 0.0 && self.max >= 0.0 {
            0.0
        } else {
            self.min.abs().min(self.max.abs())
        }
    }

    /// The largest |v| over the interval.
    pub fn max_abs(&self) -> f64 {
        self.min.abs().max(self.max.abs())
    }
}

impl std::fmt::Display for SeedRange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "[{}, {}]", self.min, self.max)
    }
}

impl Serialize for SeedRange {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(2))?;
        seq.serialize_element(&self.min)?;
        seq.serialize_element(&self.max)?;
        seq.end()
    }
}

impl<'de> Deserialize<'de> for SeedRange {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        d.deserialize_any(RangeVisitor)
    }
}

struct RangeVisitor;

impl<'de> Visitor<'de> for RangeVisitor {
    type Value = SeedRange;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a number or a two-element array [min, max]")
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> std::result::Result<SeedRange, E> {
        Ok(SeedRange::fixed(v))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> std::result::Result<SeedRange, E> {
        Ok(SeedRange::fixed(v as f64))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> std::result::Result<SeedRange, E> {
        Ok(SeedRange::fixed(v as f64))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<SeedRange, A::Error> {
        let min: f64 = seq.next_element()?.ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let max: f64 = seq.next_element()?.ok_or_else(|| de::Error::invalid_length(1, &self))?;
        if seq.next_element::<f64>()?.is_some() {
            return Err(de::Error::invalid_length(3, &self));
        }
        Ok(SeedRange::new(min, max))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize)]
    struct Holder {
        r: SeedRange,
    }

    #[test]
    fn parses_numbers_and_pairs() {
        let h: Holder = toml::from_str("r = 0.5").expect("float");
        assert_eq!(h.r, SeedRange::fixed(0.5));
        let h: Holder = toml::from_str("r = 2").expect("integer");
        assert_eq!(h.r, SeedRange::fixed(2.0));
        let h: Holder = toml::from_str("r = [0.1, 0.3]").expect("pair");
        assert_eq!(h.r, SeedRange::new(0.1, 0.3));
        assert!(toml::from_str::<Holder>("r = [0.1, 0.3, 0.5]").is_err());
        assert!(toml::from_str::<Holder>("r = \"big\"").is_err());
    }

    #[test]
    fn validate_rejects_inverted_and_out_of_bounds() {
        assert!(SeedRange::new(0.3, 0.1).validate("x", 0.0, 1.0).is_err());
        assert!(SeedRange::new(0.1, 2.0).validate("x", 0.0, 1.0).is_err());
        assert!(SeedRange::new(0.1, 0.2).validate("x", 0.0, 1.0).is_ok());
        assert_eq!(SeedRange::new(-0.3, 0.2).min_abs(), 0.0);
        assert_eq!(SeedRange::new(0.6, 1.5).min_abs(), 0.6);
    }
}
