//! The checksum a tensor file carries: SHA-256 over every tensor (name, dtype, shape, bytes)
//! and every other metadata entry, in sorted order, stored as hex in the metadata entry
//! [`CHECKSUM_KEY`]. A policy whose weights or action scales changed on disk no longer
//! matches its checksum and is refused; on a robot that is a safety matter.
//!
//! The digest covers the metadata too because a policy's metadata holds its action mapping:
//! a changed scale moves the servos as surely as a changed weight.

use safetensors::tensor::Dtype;
use sha2::{Digest, Sha256};
use std::collections::HashMap;

/// Metadata key of the checksum (64 lowercase hex digits).
pub const CHECKSUM_KEY: &str = "hexapod_sha256";

/// Domain tag hashed first, so that a digest of another layout can never match.
const TAG: &[u8] = b"hexapod-tensor-checksum/1\n";

/// One tensor as hashed: name, dtype, shape and little-endian bytes.
pub struct TensorBytes<'a> {
    /// Tensor name.
    pub name: &'a str,
    /// Element type.
    pub dtype: Dtype,
    /// Shape.
    pub shape: &'a [usize],
    /// Raw little-endian data.
    pub data: &'a [u8],
}

fn put(h: &mut Sha256, bytes: &[u8]) {
    // Length-prefixed, so that ("ab", "c") and ("a", "bc") hash apart.
    h.update((bytes.len() as u64).to_le_bytes());
    h.update(bytes);
}

/// Hex SHA-256 of `tensors` and `metadata` (the entry [`CHECKSUM_KEY`] itself excluded).
pub fn digest(mut tensors: Vec<TensorBytes<'_>>, metadata: &HashMap<String, String>) -> String {
    let mut h = Sha256::new();
    h.update(TAG);
    let mut keys: Vec<&String> = metadata.keys().filter(|k| k.as_str() != CHECKSUM_KEY).collect();
    keys.sort();
    h.update((keys.len() as u64).to_le_bytes());
    for k in keys {
        put(&mut h, k.as_bytes());
        put(&mut h, metadata[k].as_bytes());
    }
    tensors.sort_by(|a, b| a.name.cmp(b.name));
    h.update((tensors.len() as u64).to_le_bytes());
    for t in tensors {
        put(&mut h, t.name.as_bytes());
        put(&mut h, format!("{:?}", t.dtype).as_bytes());
        h.update((t.shape.len() as u64).to_le_bytes());
        t.shape.iter().for_each(|&d| h.update((d as u64).to_le_bytes()));
        put(&mut h, t.data);
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one<'a>(name: &'a str, shape: &'a [usize], data: &'a [u8]) -> TensorBytes<'a> {
        TensorBytes { name, dtype: Dtype::F32, shape, data }
    }

    #[test]
    fn digest_ignores_order_and_its_own_entry_but_sees_every_byte() {
        let (a, b) = ([0u8, 0, 128, 63], [0u8, 0, 0, 64]);
        let mut meta = HashMap::from([("policy".to_string(), "{}".to_string())]);
        let d = digest(vec![one("x", &[1], &a), one("y", &[1], &b)], &meta);
        assert_eq!(d.len(), 64);
        assert_eq!(d, digest(vec![one("y", &[1], &b), one("x", &[1], &a)], &meta));
        meta.insert(CHECKSUM_KEY.into(), d.clone());
        assert_eq!(d, digest(vec![one("x", &[1], &a), one("y", &[1], &b)], &meta));
        let flipped = [0u8, 0, 128, 62];
        assert_ne!(d, digest(vec![one("x", &[1], &flipped), one("y", &[1], &b)], &meta));
        assert_ne!(d, digest(vec![one("x", &[1, 1], &a), one("y", &[1], &b)], &meta));
        meta.insert("policy".into(), "{ }".into());
        assert_ne!(d, digest(vec![one("x", &[1], &a), one("y", &[1], &b)], &meta));
    }
}
