//! Adding a checksum to a tensor file written before checksums existed, without changing a
//! single tensor byte: the file is parsed, every tensor's raw bytes are copied as they are,
//! and the re-written file is read back and compared byte for byte before the call returns.

use crate::checkpoint::{read_file, CheckpointError, TensorReader};
use std::path::Path;

/// What [`seal_file`] did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sealed {
    /// Checksum of the contents (hex SHA-256), now stored in the file.
    pub digest: String,
    /// Whether the file already carried it (then it was left untouched).
    pub already: bool,
    /// Number of tensors, each verified unchanged.
    pub tensors: usize,
}

/// Seals `path` in place (atomic rewrite). A file whose stored checksum does not match is
/// refused, never re-sealed.
pub fn seal_file(path: &Path) -> Result<Sealed, CheckpointError> {
    let before = read_file(path)?;
    let r = TensorReader::new(&before).map_err(|e| e.in_file(path))?;
    let digest = r.digest();
    let tensors = r.tensor_bytes().len();
    if r.is_sealed() {
        return Ok(Sealed { digest, already: true, tensors });
    }
    r.to_writer().write_atomic(path)?;
    let after = read_file(path)?;
    let s = TensorReader::new(&after).map_err(|e| e.in_file(path))?;
    if s.tensor_bytes() != r.tensor_bytes() || s.digest() != digest {
        return Err(CheckpointError::Corrupt(format!(
            "{}: re-written tensors differ from the original",
            path.display()
        ))
        .in_file(path));
    }
    Ok(Sealed { digest, already: false, tensors })
}
