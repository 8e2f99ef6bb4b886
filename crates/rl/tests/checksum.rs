//! Policy files carry a checksum of their tensors and metadata; a changed byte is refused,
//! a file without a checksum is refused with the command that adds one, and sealing an old
//! file leaves every tensor byte as it was.

// An actor branch is a list of column ranges; a one-range branch is meant.
#![allow(clippy::single_range_in_vec_init)]

use hexapod_rl::checkpoint::{CheckpointError, TensorReader};
use hexapod_rl::checksum::CHECKSUM_KEY;
use hexapod_rl::seal::seal_file;
use hexapod_rl::{ActorArch, ExportedPolicy, Policy, ReplayConfig, Sac, SacConfig};
use std::path::PathBuf;

const O: usize = 9;
const A: usize = 3;

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("hexapod-checksum-{}-{name}.safetensors", std::process::id()))
}

fn exported(name: &str) -> PathBuf {
    let cfg = SacConfig {
        replay: ReplayConfig { batch_size: 32, ..ReplayConfig::default() },
        actor: ActorArch::paper(vec![0..3, 8..9], vec![3..8]),
        critic_hidden: vec![16, 32],
        seed: 5,
        ..SacConfig::default()
    };
    let sac = Sac::new(cfg, O, A, 1).expect("sac");
    let path = tmp(name);
    sac.export_policy(&path, serde_json::json!({"scale": 0.5})).expect("export");
    path
}

/// The same file as written before checksums existed: tensors and metadata, no checksum entry.
fn strip_checksum(path: &PathBuf) {
    let bytes = std::fs::read(path).expect("read");
    let st = safetensors::SafeTensors::deserialize(&bytes).expect("parse");
    let (_, header) = safetensors::SafeTensors::read_metadata(&bytes).expect("parse");
    let mut meta = header.metadata().clone().unwrap_or_default();
    meta.remove(CHECKSUM_KEY);
    let old = safetensors::serialize(st.tensors(), &Some(meta)).expect("serialize");
    std::fs::write(path, old).expect("write");
}

#[test]
fn a_changed_weight_byte_is_refused_naming_the_file() {
    let path = exported("flip");
    let mut bytes = std::fs::read(&path).expect("read");
    let n = bytes.len();
    bytes[n - 7] ^= 0x01; // inside the last tensor's data: a valid file with one weight changed
    std::fs::write(&path, &bytes).expect("write");
    let err = ExportedPolicy::load(&path).expect_err("changed weight");
    assert!(matches!(err.cause(), CheckpointError::Checksum { .. }), "{err}");
    assert!(err.to_string().contains(&path.display().to_string()), "{err}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn a_changed_action_scale_is_refused() {
    let path = exported("meta");
    let bytes = std::fs::read(&path).expect("read");
    let text = String::from_utf8_lossy(&bytes).to_string();
    let at = text.find("\\\"scale\\\":0.5").expect("scale in the header") + "\\\"scale\\\":0.".len();
    let mut changed = bytes.clone();
    changed[at] = b'9';
    std::fs::write(&path, &changed).expect("write");
    let err = ExportedPolicy::load(&path).expect_err("changed scale");
    assert!(matches!(err.cause(), CheckpointError::Checksum { .. }), "{err}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn an_unsealed_policy_is_refused_and_sealing_keeps_every_tensor_byte() {
    let path = exported("seal");
    let mut want = ExportedPolicy::load(&path).expect("load");
    let original = std::fs::read(&path).expect("read");
    strip_checksum(&path);
    let err = ExportedPolicy::load(&path).expect_err("unsealed");
    assert!(matches!(err.cause(), CheckpointError::Unsealed), "{err}");
    assert!(err.to_string().contains("hexapod policy seal"), "{err}");
    // The whole chain, as a binary prints it, names the cause once.
    let mut chain = err.to_string();
    let mut src = std::error::Error::source(&err);
    while let Some(e) = src {
        chain.push_str(&format!(": {e}"));
        src = e.source();
    }
    assert_eq!(chain.matches("no checksum").count(), 1, "{chain}");

    let unsealed = std::fs::read(&path).expect("read");
    let before: Vec<_> = TensorReader::new(&unsealed)
        .expect("parse")
        .tensor_bytes()
        .into_iter()
        .map(|(n, s, d)| (n, s, d.to_vec()))
        .collect();
    let sealed = seal_file(&path).expect("seal");
    assert!(!sealed.already);
    assert_eq!(sealed.digest, TensorReader::new(&original).expect("parse").digest());
    let after_bytes = std::fs::read(&path).expect("read");
    let after: Vec<_> = TensorReader::new(&after_bytes)
        .expect("parse")
        .tensor_bytes()
        .into_iter()
        .map(|(n, s, d)| (n, s, d.to_vec()))
        .collect();
    assert_eq!(before, after);
    let mut got = ExportedPolicy::load(&path).expect("sealed loads");
    let obs: Vec<f32> = (0..O).map(|i| i as f32 * 0.1 - 0.4).collect();
    let (mut a, mut b) = ([0.0; A], [0.0; A]);
    want.act_deterministic(&obs, 1, &mut a);
    got.act_deterministic(&obs, 1, &mut b);
    assert_eq!(a, b);
    assert!(seal_file(&path).expect("again").already);
    std::fs::remove_file(&path).ok();
}

#[test]
fn every_shipped_policy_is_sealed_and_loads() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../policies");
    let mut stack = vec![root];
    let mut n = 0;
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).expect("policies folder") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.file_name().is_some_and(|f| f == "policy.safetensors") {
                ExportedPolicy::load(&p).unwrap_or_else(|e| panic!("{e}"));
                n += 1;
            }
        }
    }
    assert!(n >= 3, "found {n} shipped policies");
}

#[test]
fn a_checkpoint_whose_checksum_key_and_a_weight_changed_is_refused() {
    // Regression: 1 of 10 000 mutants (`hexapod bench fuzz`) flipped a bit of the checksum's
    // key and one of a weight, and the checkpoint loaded as an old file without a checksum.
    use hexapod_rl::checkpoint::{load, save};
    let cfg = SacConfig {
        actor: ActorArch::Mlp { hidden: vec![8] },
        critic_hidden: vec![8],
        ..SacConfig::default()
    };
    let sac = Sac::new(cfg.clone(), O, A, 1).expect("sac");
    let path = tmp("ckpt-key");
    save(&path, &[&sac], Default::default()).expect("save");
    let mut bytes = std::fs::read(&path).expect("read");
    let key = bytes.windows(CHECKSUM_KEY.len()).position(|w| w == CHECKSUM_KEY.as_bytes()).expect("key");
    bytes[key + CHECKSUM_KEY.len() - 1] ^= 0x01;
    let n = bytes.len();
    bytes[n - 3] ^= 0x20;
    std::fs::write(&path, &bytes).expect("write");
    let mut other = Sac::new(cfg, O, A, 1).expect("sac");
    let err = load(&path, &mut [&mut other]).expect_err("unverifiable");
    assert!(matches!(err.cause(), CheckpointError::Unsealed), "{err}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn the_same_contents_give_the_same_bytes_whatever_the_metadata_map_order() {
    use hexapod_rl::checkpoint::TensorWriter;
    let dir = std::env::temp_dir().join(format!("hexapod-meta-order-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let files: Vec<Vec<u8>> = (0..6)
        .map(|k| {
            // A fresh map each time: its hasher's random keys give another iteration order.
            let mut w = TensorWriter::default();
            w.f32("w", vec![2, 2], &[1.0, 2.0, 3.0, 4.0]);
            for i in 0..12 {
                w.metadata.insert(format!("key{i}"), format!("value {i}"));
            }
            let path = dir.join(format!("f{k}.safetensors"));
            w.write_atomic(&path).expect("write");
            std::fs::read(&path).expect("read")
        })
        .collect();
    for f in &files[1..] {
        assert_eq!(f, &files[0], "the header's bytes depend on the metadata map's order");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
