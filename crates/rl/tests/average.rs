//! Averaging exported policies: the mean of every tensor, a sealed file that loads as a policy,
//! and clear refusals of inputs that cannot be averaged.

// An actor branch is a list of column ranges; a one-range branch is meant.
#![allow(clippy::single_range_in_vec_init)]

use hexapod_rl::average::{average_policy_files, AVERAGED_KEY};
use hexapod_rl::checkpoint::{read_file, TensorReader};
use hexapod_rl::{ActorArch, ExportedPolicy, ReplayConfig, Sac, SacConfig};
use std::path::{Path, PathBuf};

const O: usize = 9;
const A: usize = 3;

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("hexapod-average-{}-{name}.safetensors", std::process::id()))
}

fn exported(name: &str, seed: u64, hidden: usize, extra: serde_json::Value) -> PathBuf {
    let cfg = SacConfig {
        replay: ReplayConfig { batch_size: 32, ..ReplayConfig::default() },
        actor: ActorArch::Mlp { hidden: vec![hidden] },
        critic_hidden: vec![16, 32],
        seed,
        ..SacConfig::default()
    };
    let sac = Sac::new(cfg, O, A, 1).expect("sac");
    let path = tmp(name);
    sac.export_policy(&path, extra).expect("export");
    path
}

fn tensors(path: &Path) -> Vec<(String, Vec<f32>)> {
    let bytes = read_file(path).expect("read");
    let r = TensorReader::new(&bytes).expect("parse");
    r.tensor_bytes()
        .into_iter()
        .map(|(name, _, data)| {
            (name, data.chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect())
        })
        .collect()
}

#[test]
fn the_average_is_the_mean_of_every_tensor_and_loads_as_a_policy() {
    let extra = serde_json::json!({"scale": 0.5});
    let ins: Vec<PathBuf> = (0..3).map(|k| exported(&format!("in{k}"), 10 + k, 8, extra.clone())).collect();
    let out = tmp("mean");
    let refs: Vec<&Path> = ins.iter().map(PathBuf::as_path).collect();
    let digest = average_policy_files(&refs, &out).expect("average");
    let got = tensors(&out);
    let each: Vec<_> = ins.iter().map(|p| tensors(p)).collect();
    assert!(!got.is_empty());
    for (k, (name, values)) in got.iter().enumerate() {
        assert_eq!(&each[0][k].0, name);
        for (j, v) in values.iter().enumerate() {
            // Reference: (a + b + c) / 3 in f64, rounded once to f32.
            let sum: f64 = each.iter().map(|t| f64::from(t[k].1[j])).sum();
            assert_eq!(*v, (sum / 3.0) as f32, "{name}[{j}]");
        }
    }
    assert!(each[0][0].1 != each[1][0].1, "the inputs must differ for the test to mean anything");
    let policy = ExportedPolicy::load(&out).expect("an average is a sealed, loadable policy");
    assert_eq!(policy.meta.extra, extra);
    let bytes = read_file(&out).expect("read");
    let r = TensorReader::new(&bytes).expect("parse");
    assert_eq!(r.digest(), digest);
    let listed: Vec<String> = serde_json::from_str(&r.metadata()[AVERAGED_KEY]).expect("list");
    assert_eq!(listed.len(), 3);
    // The same inputs in the same order give the same bytes.
    let again = tmp("mean-again");
    average_policy_files(&refs, &again).expect("average");
    assert_eq!(read_file(&out).expect("read"), read_file(&again).expect("read"));
}

#[test]
fn inputs_that_cannot_be_averaged_are_refused_naming_the_file() {
    let a = exported("a", 1, 8, serde_json::json!({"scale": 0.5}));
    let other_scale = exported("scale", 2, 8, serde_json::json!({"scale": 0.25}));
    let other_width = exported("width", 3, 12, serde_json::json!({"scale": 0.5}));
    let out = tmp("refused");
    for (b, why) in [(&other_scale, "metadata differ"), (&other_width, "metadata differ")] {
        let e = average_policy_files(&[&a, b], &out).expect_err("refused").to_string();
        assert!(e.contains(&b.display().to_string()) && e.contains(why), "{e}");
    }
    let e = average_policy_files(&[&a], &out).expect_err("one file").to_string();
    assert!(e.contains("two or more"), "{e}");
    let broken = tmp("broken");
    std::fs::write(&broken, b"not a policy").expect("write");
    let e = average_policy_files(&[&a, &broken], &out).expect_err("broken").to_string();
    assert!(e.contains(&broken.display().to_string()), "{e}");
    assert!(!out.exists(), "nothing is written when an input is refused");
}
