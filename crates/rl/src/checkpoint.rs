//! Checkpoints in safetensors: named, shaped tensors plus a string metadata map.
//!
//! Writing is atomic: the bytes go to `<path>.tmp`, are fsynced, then renamed over `path`.
//! Loading validates every expected tensor's name, dtype and shape, and reports a truncated
//! file with the first tensor whose data is cut off. Every file written carries a checksum of
//! its tensors and metadata ([`crate::checksum`]); a file that carries one is verified on
//! load, and [`TensorReader::is_sealed`] tells whether it did.

use crate::checksum::{self, TensorBytes, CHECKSUM_KEY};
use hexapod_nn::{Adam, Network};
use rand_chacha::ChaCha8Rng;
use safetensors::tensor::{Dtype, TensorView};
use safetensors::SafeTensors;
use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Checkpoint failure, naming the file or tensor.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// File system error. The cause is part of the message and not a `source`, so that an
    /// error chain printed in full does not repeat it.
    #[error("{path}: {cause}")]
    Io {
        /// File.
        path: PathBuf,
        /// Cause.
        cause: std::io::Error,
    },
    /// The data of a tensor extends beyond the end of the file.
    #[error("truncated checkpoint: tensor `{name}` needs {needed} bytes of data, file has {available}")]
    Truncated {
        /// Tensor.
        name: String,
        /// Bytes needed.
        needed: usize,
        /// Bytes present.
        available: usize,
    },
    /// Not a valid safetensors file.
    #[error("corrupt checkpoint: {0}")]
    Corrupt(String),
    /// An expected tensor is absent.
    #[error("checkpoint has no tensor `{0}`")]
    Missing(String),
    /// A tensor has another shape or dtype than the learner expects.
    #[error("tensor `{name}`: expected {expected}, found {found}")]
    Mismatch {
        /// Tensor.
        name: String,
        /// Expected dtype and shape.
        expected: String,
        /// Found dtype and shape.
        found: String,
    },
    /// Metadata missing or malformed.
    #[error("checkpoint metadata: {0}")]
    Metadata(String),
    /// The tensors or metadata changed since the file was written.
    #[error("checksum mismatch: the file records {stored}, its tensors and metadata hash to {computed}; the file was changed or damaged after it was written")]
    Checksum {
        /// Digest stored in the file.
        stored: String,
        /// Digest of the contents.
        computed: String,
    },
    /// A policy or checkpoint without a checksum (written before checksums existed, or its
    /// checksum entry damaged).
    #[error("no checksum (metadata entry `{CHECKSUM_KEY}`): refusing an unverifiable file; if it is known to be intact (written before checksums existed), add one with `hexapod policy seal FILE`")]
    Unsealed,
    /// Any of the above, with the file it concerns. The cause is part of this message and is
    /// deliberately not an error `source`, so that a printed error chain names it once.
    #[error("{path}: {inner}")]
    File {
        /// File.
        path: PathBuf,
        /// Cause.
        inner: Box<CheckpointError>,
    },
}

impl CheckpointError {
    /// Attaches the file name (unless the error already names it).
    pub fn in_file(self, path: &Path) -> Self {
        match self {
            Self::Io { .. } | Self::File { .. } => self,
            e => Self::File { path: path.to_path_buf(), inner: Box::new(e) },
        }
    }

    /// The error without the file it concerns.
    pub fn cause(&self) -> &Self {
        match self {
            Self::File { inner, .. } => inner.cause(),
            e => e,
        }
    }
}

/// Collects tensors to write.
#[derive(Default, Debug)]
pub struct TensorWriter {
    items: Vec<(String, Dtype, Vec<usize>, Vec<u8>)>,
    /// String metadata (`__metadata__`).
    pub metadata: HashMap<String, String>,
}

impl TensorWriter {
    /// Adds a tensor given as raw little-endian bytes (used to re-write a file unchanged).
    pub fn raw(&mut self, name: &str, dtype: Dtype, shape: Vec<usize>, data: &[u8]) {
        self.items.push((name.to_string(), dtype, shape, data.to_vec()));
    }

    /// Adds an f32 tensor.
    pub fn f32(&mut self, name: &str, shape: Vec<usize>, data: &[f32]) {
        let bytes = data.iter().flat_map(|v| v.to_le_bytes()).collect();
        self.items.push((name.to_string(), Dtype::F32, shape, bytes));
    }

    /// Adds a u64 vector.
    pub fn u64(&mut self, name: &str, data: &[u64]) {
        let bytes = data.iter().flat_map(|v| v.to_le_bytes()).collect();
        self.items.push((name.to_string(), Dtype::U64, vec![data.len()], bytes));
    }

    /// Adds a network's per-layer tensors under `prefix.`.
    pub fn network(&mut self, prefix: &str, net: &Network) {
        for (name, shape, r) in net.named_tensors() {
            self.f32(&format!("{prefix}.{name}"), shape, &net.params[r]);
        }
    }

    /// Adds Adam moments and step count under `prefix.`.
    pub fn adam(&mut self, prefix: &str, opt: &Adam) {
        self.f32(&format!("{prefix}.m"), vec![opt.m.len()], &opt.m);
        self.f32(&format!("{prefix}.v"), vec![opt.v.len()], &opt.v);
        self.u64(&format!("{prefix}.t"), &[opt.t]);
    }

    /// Adds a ChaCha generator's full state (seed, stream, word position).
    pub fn rng(&mut self, prefix: &str, rng: &ChaCha8Rng) {
        let seed: Vec<u64> =
            rng.get_seed().chunks(8).map(|c| u64::from_le_bytes(c.try_into().unwrap_or([0; 8]))).collect();
        let pos = rng.get_word_pos();
        self.u64(&format!("{prefix}.seed"), &seed);
        self.u64(&format!("{prefix}.pos"), &[rng.get_stream(), pos as u64, (pos >> 64) as u64]);
    }

    /// Hex checksum of the tensors and metadata collected so far.
    pub fn digest(&self) -> String {
        let tensors = self
            .items
            .iter()
            .map(|(name, dtype, shape, data)| TensorBytes { name, dtype: *dtype, shape, data })
            .collect();
        checksum::digest(tensors, &self.metadata)
    }

    /// Serialises (with the checksum) and writes atomically (temp file, fsync, rename).
    pub fn write_atomic(&self, path: &Path) -> Result<(), CheckpointError> {
        let mut metadata = self.metadata.clone();
        metadata.insert(CHECKSUM_KEY.into(), self.digest());
        let views = self
            .items
            .iter()
            .map(|(n, d, s, b)| TensorView::new(*d, s.clone(), b).map(|v| (n.clone(), v)))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| CheckpointError::Corrupt(e.to_string()))?;
        let bytes = safetensors::serialize(views, &Some(metadata.clone()))
            .map_err(|e| CheckpointError::Corrupt(e.to_string()))?;
        let bytes = sorted_metadata(bytes, &metadata)?;
        let mut tmp = path.as_os_str().to_owned();
        tmp.push(".tmp");
        let tmp = PathBuf::from(tmp);
        let io = |cause, p: &Path| CheckpointError::Io { path: p.to_path_buf(), cause };
        let mut f = std::fs::File::create(&tmp).map_err(|e| io(e, &tmp))?;
        f.write_all(&bytes).and_then(|_| f.sync_all()).map_err(|e| io(e, &tmp))?;
        std::fs::rename(&tmp, path).map_err(|e| io(e, path))
    }
}

/// `bytes` (a serialised file whose header holds `metadata`) with the metadata entries in
/// sorted order. `safetensors::serialize` writes them in the `HashMap`'s iteration order, which
/// differs from map to map, so two runs with the same seed wrote the same tensors and entries in
/// different bytes; sorted, the file is a function of its contents. Same entries, same length.
fn sorted_metadata(
    mut bytes: Vec<u8>,
    metadata: &HashMap<String, String>,
) -> Result<Vec<u8>, CheckpointError> {
    let corrupt = |e: String| CheckpointError::Corrupt(format!("sorting the metadata: {e}"));
    let written = serde_json::to_string(metadata).map_err(|e| corrupt(e.to_string()))?;
    let sorted: std::collections::BTreeMap<_, _> = metadata.iter().collect();
    let sorted = serde_json::to_string(&sorted).map_err(|e| corrupt(e.to_string()))?;
    let n = bytes.get(..8).map(|b| u64::from_le_bytes(b.try_into().unwrap_or([0; 8])) as usize);
    let header = n.and_then(|n| bytes.get(8..8 + n)).ok_or_else(|| corrupt("short header".into()))?;
    let at = header
        .windows(written.len())
        .position(|w| w == written.as_bytes())
        .ok_or_else(|| corrupt("metadata not found in the header".into()))?;
    bytes[8 + at..8 + at + sorted.len()].copy_from_slice(sorted.as_bytes());
    Ok(bytes)
}

/// Validating reader over a checkpoint's bytes.
pub struct TensorReader<'a> {
    st: SafeTensors<'a>,
    metadata: HashMap<String, String>,
    sealed: bool,
}

/// Reads a whole file.
pub fn read_file(path: &Path) -> Result<Vec<u8>, CheckpointError> {
    std::fs::read(path).map_err(|cause| CheckpointError::Io { path: path.to_path_buf(), cause })
}

fn contents_digest(st: &SafeTensors<'_>, metadata: &HashMap<String, String>) -> String {
    let views = st.tensors();
    let tensors = views
        .iter()
        .map(|(name, v)| TensorBytes { name, dtype: v.dtype(), shape: v.shape(), data: v.data() })
        .collect();
    checksum::digest(tensors, metadata)
}

/// Finds the first tensor whose data lies beyond the buffer (for a truncated file).
fn find_truncated(bytes: &[u8]) -> Option<CheckpointError> {
    let n = u64::from_le_bytes(bytes.get(..8)?.try_into().ok()?) as usize;
    let header: serde_json::Map<String, serde_json::Value> =
        serde_json::from_slice(bytes.get(8..8 + n)?).ok()?;
    let available = bytes.len() - 8 - n;
    let mut ends: Vec<(usize, &String)> = header
        .iter()
        .filter_map(|(k, v)| Some((v.get("data_offsets")?.get(1)?.as_u64()? as usize, k)))
        .collect();
    ends.sort();
    let (needed, name) = ends.into_iter().find(|(end, _)| *end > available)?;
    Some(CheckpointError::Truncated { name: name.clone(), needed, available })
}

impl<'a> TensorReader<'a> {
    /// Parses `bytes` (header and offsets validated).
    pub fn new(bytes: &'a [u8]) -> Result<Self, CheckpointError> {
        let st = SafeTensors::deserialize(bytes).map_err(|e| {
            let truncated = matches!(e, safetensors::SafeTensorError::MetadataIncompleteBuffer);
            truncated
                .then(|| find_truncated(bytes))
                .flatten()
                .unwrap_or_else(|| CheckpointError::Corrupt(e.to_string()))
        })?;
        let (_, meta) =
            SafeTensors::read_metadata(bytes).map_err(|e| CheckpointError::Corrupt(e.to_string()))?;
        let metadata = meta.metadata().clone().unwrap_or_default();
        let sealed = match metadata.get(CHECKSUM_KEY) {
            Some(stored) => {
                let computed = contents_digest(&st, &metadata);
                if *stored != computed {
                    return Err(CheckpointError::Checksum { stored: stored.clone(), computed });
                }
                true
            }
            None => false,
        };
        Ok(Self { st, metadata, sealed })
    }

    /// Whether the file carried a checksum (it then matched: [`Self::new`] refuses a mismatch).
    pub fn is_sealed(&self) -> bool {
        self.sealed
    }

    /// Checksum of the file's tensors and metadata as they are now.
    pub fn digest(&self) -> String {
        contents_digest(&self.st, &self.metadata)
    }

    /// Every tensor as (name, dtype and shape, raw bytes), sorted by name.
    pub fn tensor_bytes(&self) -> Vec<(String, String, &'a [u8])> {
        let mut v: Vec<_> = self
            .st
            .tensors()
            .into_iter()
            .map(|(n, t)| (n, format!("{:?} {:?}", t.dtype(), t.shape()), t.data()))
            .collect();
        v.sort_by(|a, b| a.0.cmp(&b.0));
        v
    }

    /// Every tensor as a writer that re-writes the file with its bytes unchanged.
    pub fn to_writer(&self) -> TensorWriter {
        let mut w = TensorWriter::default();
        for (name, v) in self.st.tensors() {
            w.raw(&name, v.dtype(), v.shape().to_vec(), v.data());
        }
        w.metadata = self.metadata.clone();
        w.metadata.remove(CHECKSUM_KEY);
        w
    }

    /// Dtype and shape of tensor `name`.
    pub fn dtype_shape(&self, name: &str) -> Result<(Dtype, Vec<usize>), CheckpointError> {
        let v = self.st.tensor(name).map_err(|_| CheckpointError::Missing(name.to_string()))?;
        Ok((v.dtype(), v.shape().to_vec()))
    }

    /// String metadata.
    pub fn metadata(&self) -> &HashMap<String, String> {
        &self.metadata
    }

    fn view(&self, name: &str, dtype: Dtype, shape: &[usize]) -> Result<TensorView<'a>, CheckpointError> {
        let v = self.st.tensor(name).map_err(|_| CheckpointError::Missing(name.to_string()))?;
        if v.dtype() != dtype || v.shape() != shape {
            return Err(CheckpointError::Mismatch {
                name: name.to_string(),
                expected: format!("{dtype:?} {shape:?}"),
                found: format!("{:?} {:?}", v.dtype(), v.shape()),
            });
        }
        Ok(v)
    }

    /// Reads an f32 tensor of exactly `shape` into `out`.
    pub fn f32(&self, name: &str, shape: &[usize], out: &mut [f32]) -> Result<(), CheckpointError> {
        let v = self.view(name, Dtype::F32, shape)?;
        for (o, c) in out.iter_mut().zip(v.data().chunks_exact(4)) {
            *o = f32::from_le_bytes([c[0], c[1], c[2], c[3]]);
        }
        Ok(())
    }

    /// Reads a u64 vector of length `len`.
    pub fn u64(&self, name: &str, len: usize) -> Result<Vec<u64>, CheckpointError> {
        let v = self.view(name, Dtype::U64, &[len])?;
        Ok(v.data()
            .chunks_exact(8)
            .map(|c| u64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
            .collect())
    }

    /// Reads a network's per-layer tensors (shapes from `net`'s architecture).
    pub fn network(&self, prefix: &str, net: &mut Network) -> Result<(), CheckpointError> {
        for (name, shape, r) in net.named_tensors() {
            self.f32(&format!("{prefix}.{name}"), &shape, &mut net.params[r])?;
        }
        Ok(())
    }

    /// Reads Adam state.
    pub fn adam(&self, prefix: &str, opt: &mut Adam) -> Result<(), CheckpointError> {
        let n = opt.m.len();
        self.f32(&format!("{prefix}.m"), &[n], &mut opt.m)?;
        self.f32(&format!("{prefix}.v"), &[n], &mut opt.v)?;
        opt.t = self.u64(&format!("{prefix}.t"), 1)?[0];
        Ok(())
    }

    /// Restores a ChaCha generator.
    pub fn rng(&self, prefix: &str) -> Result<ChaCha8Rng, CheckpointError> {
        use rand::SeedableRng;
        let seed_words = self.u64(&format!("{prefix}.seed"), 4)?;
        let pos = self.u64(&format!("{prefix}.pos"), 3)?;
        let mut seed = [0u8; 32];
        for (dst, w) in seed.chunks_mut(8).zip(&seed_words) {
            dst.copy_from_slice(&w.to_le_bytes());
        }
        let mut rng = ChaCha8Rng::from_seed(seed);
        rng.set_stream(pos[0]);
        rng.set_word_pos(u128::from(pos[1]) | (u128::from(pos[2]) << 64));
        Ok(rng)
    }
}

/// A learner part that can be saved into / restored from a checkpoint.
pub trait Checkpoint {
    /// Writes this part's tensors.
    fn save(&self, w: &mut TensorWriter);
    /// Restores this part's tensors (validating names and shapes).
    fn load(&mut self, r: &TensorReader<'_>) -> Result<(), CheckpointError>;
}

/// A training loop's (env steps, gradient steps), as the `trainer.counters` tensor.
pub(crate) fn save_counters(w: &mut TensorWriter, env_steps: u64, updates: u64) {
    w.u64("trainer.counters", &[env_steps, updates]);
}

/// The (env steps, gradient steps) [`save_counters`] wrote.
pub(crate) fn load_counters(r: &TensorReader<'_>) -> Result<(u64, u64), CheckpointError> {
    let c = r.u64("trainer.counters", 2)?;
    Ok((c[0], c[1]))
}

/// Saves `parts` into `path` atomically, with `metadata`.
pub fn save(
    path: &Path,
    parts: &[&dyn Checkpoint],
    metadata: HashMap<String, String>,
) -> Result<(), CheckpointError> {
    let mut w = TensorWriter { metadata, ..TensorWriter::default() };
    parts.iter().for_each(|p| p.save(&mut w));
    w.write_atomic(path)
}

/// Restores `parts` from `path` (its checksum verified; a file without one is refused);
/// returns the metadata.
pub fn load(
    path: &Path,
    parts: &mut [&mut dyn Checkpoint],
) -> Result<HashMap<String, String>, CheckpointError> {
    let bytes = read_file(path)?;
    let r = TensorReader::new(&bytes).map_err(|e| e.in_file(path))?;
    // Refused like a policy: a flipped bit in the checksum's own key would otherwise turn a
    // damaged file into an "old" one that loads unverified (1 of 10 000 mutants did).
    if !r.is_sealed() {
        return Err(CheckpointError::Unsealed.in_file(path));
    }
    for p in parts.iter_mut() {
        p.load(&r).map_err(|e| e.in_file(path))?;
    }
    Ok(r.metadata().clone())
}
