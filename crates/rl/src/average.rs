//! Weight averaging of exported policies: the element-wise mean of the tensors of several policy
//! files of one architecture, written as a policy file of its own.
//!
//! Why: an off-policy learner's actor swings from checkpoint to checkpoint (careful and slow at
//! one, fast with entries at the next) by as much as recipes differ, and the mean of a run's last
//! few checkpoints sits between the swings (stochastic weight averaging, Izmailov et al. 2018,
//! applied to the exported actor). The inputs must come from one run or at least share every
//! metadata entry (architecture, action mapping, history window): a mean of unrelated networks is
//! refused only when their metadata differ, so averaging checkpoints of different runs is the
//! caller's mistake to avoid.

use std::collections::BTreeMap;
use std::path::Path;

use safetensors::tensor::Dtype;

use crate::checkpoint::{read_file, CheckpointError, TensorReader, TensorWriter};
use crate::checksum::CHECKSUM_KEY;
use crate::export::ExportedPolicy;

/// Metadata entry listing the averaged files' checksums (JSON array of hex digests, in input order).
pub const AVERAGED_KEY: &str = "averaged_from";

fn refuse(path: &Path, why: String) -> CheckpointError {
    CheckpointError::Metadata(format!("cannot average: {why}")).in_file(path)
}

/// One input: its metadata (checksum removed) and its tensors as f32 vectors by name.
struct Input {
    meta: BTreeMap<String, String>,
    digest: String,
    tensors: BTreeMap<String, (Vec<usize>, Vec<f32>)>,
}

fn read_input(path: &Path) -> Result<Input, CheckpointError> {
    let bytes = read_file(path)?;
    // Full validation (checksum, architecture) before any tensor is trusted.
    let policy = ExportedPolicy::from_bytes(&bytes).map_err(|e| e.in_file(path))?;
    if policy.meta.obs_norm {
        return Err(refuse(path, "observation statistics do not average with the weights".into()));
    }
    let r = TensorReader::new(&bytes).map_err(|e| e.in_file(path))?;
    let mut meta: BTreeMap<String, String> = r.metadata().clone().into_iter().collect();
    let digest = meta.remove(CHECKSUM_KEY).unwrap_or_default();
    meta.remove(AVERAGED_KEY);
    let mut tensors = BTreeMap::new();
    for (name, _, _) in r.tensor_bytes() {
        let shape = tensor_shape(&r, &name).map_err(|e| e.in_file(path))?;
        let mut data = vec![0.0f32; shape.iter().product()];
        r.f32(&name, &shape, &mut data).map_err(|e| e.in_file(path))?;
        tensors.insert(name, (shape, data));
    }
    Ok(Input { meta, digest, tensors })
}

fn tensor_shape(r: &TensorReader<'_>, name: &str) -> Result<Vec<usize>, CheckpointError> {
    let (dtype, shape) = r.dtype_shape(name)?;
    if dtype != Dtype::F32 {
        return Err(CheckpointError::Mismatch {
            name: name.into(),
            expected: "F32".into(),
            found: format!("{dtype:?}"),
        });
    }
    Ok(shape)
}

/// Writes to `out` the element-wise mean of the policies in `inputs` (at least two, every one
/// sealed, with equal metadata and equal tensor names and shapes) and returns its checksum. The
/// sum runs in f64 in input order, so the result is a function of the inputs and their order.
pub fn average_policy_files(inputs: &[&Path], out: &Path) -> Result<String, CheckpointError> {
    let Some(first_path) = inputs.first() else {
        return Err(CheckpointError::Metadata("cannot average: no input files".into()).in_file(out));
    };
    if inputs.len() < 2 {
        return Err(refuse(first_path, "one file is not an average (give two or more)".into()));
    }
    let first = read_input(first_path)?;
    let mut sums: BTreeMap<&String, Vec<f64>> =
        first.tensors.iter().map(|(n, (_, d))| (n, d.iter().map(|&x| f64::from(x)).collect())).collect();
    let mut digests = vec![first.digest.clone()];
    for path in &inputs[1..] {
        let next = read_input(path)?;
        if next.meta != first.meta {
            return Err(refuse(path, format!("its metadata differ from those of {}", first_path.display())));
        }
        for (name, (shape, _)) in &first.tensors {
            let Some((_, data)) = next.tensors.get(name).filter(|(s, _)| s == shape) else {
                return Err(refuse(path, format!("tensor `{name}` is missing or has another shape")));
            };
            let acc = sums.entry(name).or_default();
            acc.iter_mut().zip(data).for_each(|(a, &x)| *a += f64::from(x));
        }
        if next.tensors.len() != first.tensors.len() {
            return Err(refuse(path, format!("its tensors differ from those of {}", first_path.display())));
        }
        digests.push(next.digest);
    }
    let n = inputs.len() as f64;
    let mut w = TensorWriter::default();
    for (name, (shape, _)) in &first.tensors {
        let mean: Vec<f32> = sums[name].iter().map(|&s| (s / n) as f32).collect();
        w.f32(name, shape.clone(), &mean);
    }
    w.metadata = first.meta.into_iter().collect();
    let listed = serde_json::to_string(&digests).map_err(|e| CheckpointError::Metadata(e.to_string()))?;
    w.metadata.insert(AVERAGED_KEY.into(), listed);
    w.write_atomic(out)?;
    Ok(w.digest())
}
