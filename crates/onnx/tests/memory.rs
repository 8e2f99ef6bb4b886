//! The exported graph of a history policy, run by the reference interpreter (`interp`), acts
//! like the Rust policy step by step: memory fed back from `history_out` to `history`, zeros
//! at every reset, several robots per batch. The policy is a seeded tiny actor built here.

// Column lists of a single range are what the branch API takes, not a mistaken range-to-Vec.
#![allow(clippy::single_range_in_vec_init)]

mod interp;

use hexapod_nn::Activation;
use hexapod_onnx::policy_graph;
use hexapod_rl::export::{export_actor, PolicyHead};
use hexapod_rl::{ActorArch, BranchConfig, ConvConfig, ExportedPolicy, HistoryConfig, Policy, RunningNorm};
use interp::Tensor;
use rand::{Rng, SeedableRng};

const FRAME: usize = 7;
const ACT: usize = 3;

fn history(frames: usize, stride: usize) -> HistoryConfig {
    HistoryConfig { cols: vec![1..3, 4..6], frames, stride }
}

/// A sealed policy file: a frame branch, a convolution branch over the window, a trunk, and an
/// observation normaliser with non-trivial statistics.
fn tiny_policy(tag: &str, h: &HistoryConfig, kernel: usize) -> ExportedPolicy {
    let d = FRAME + h.width();
    let conv = ConvConfig { frames: h.frames, channels: h.channels(), kernel, stride: 2, filters: 3 };
    let arch = ActorArch::Split {
        branches: vec![
            BranchConfig { cols: vec![0..FRAME], widths: vec![8], conv: None },
            BranchConfig { cols: vec![FRAME..d], widths: vec![6], conv: Some(conv) },
        ],
        hidden: vec![10],
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let actor = arch.build(d, 2 * ACT, Activation::Identity, &mut rng).expect("actor");
    let mut norm = RunningNorm::new(d, 5.0);
    let sample: Vec<f32> = (0..64 * d).map(|_| rng.gen_range(-2.0..3.0)).collect();
    norm.update(&sample, 64);
    let path = std::env::temp_dir().join(format!("hexapod-onnx-{tag}-{}.safetensors", std::process::id()));
    let head = PolicyHead::TanhGaussian;
    let extra = serde_json::json!({});
    export_actor(&path, "sac", head, &actor, ACT, &arch, Some(&norm), extra, Some(h.clone()))
        .expect("export");
    let p = ExportedPolicy::load(&path).expect("load");
    let _ = std::fs::remove_file(&path);
    p
}

/// Frames of `robots` robots for `steps` steps, `[steps][robots·FRAME]`.
fn frames(steps: usize, robots: usize, seed: u64) -> Vec<Vec<f32>> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    (0..steps).map(|_| (0..robots * FRAME).map(|_| rng.gen_range(-3.0..3.0)).collect()).collect()
}

fn tensor(rows: usize, v: &[f32]) -> Tensor {
    Tensor::new(vec![rows, v.len() / rows], v.iter().map(|&x| x as f64).collect())
}

/// The graph stepped over `obs`, memory zeroed at each index in `resets`.
fn graph_actions(p: &ExportedPolicy, obs: &[Vec<f32>], robots: usize, resets: &[usize]) -> Vec<Vec<f32>> {
    let g = policy_graph(p).expect("graph");
    let width = g.inputs.iter().find(|(n, _)| n == "history").map_or(0, |(_, w)| *w);
    let mut memory = vec![0.0f32; robots * width];
    let mut out = Vec::new();
    for (i, o) in obs.iter().enumerate() {
        if resets.contains(&i) {
            memory.iter_mut().for_each(|v| *v = 0.0);
        }
        let mut ins = vec![("obs", tensor(robots, o))];
        if width > 0 {
            ins.push(("history", tensor(robots, &memory)));
        }
        let y = interp::run(&g, &ins);
        if width > 0 {
            memory = y["history_out"].data.iter().map(|&v| v as f32).collect();
        }
        out.push(y["action"].data.iter().map(|&v| v as f32).collect());
    }
    out
}

/// The Rust policy stepped over `obs`, memory reset at each index in `resets`.
fn rust_actions(p: &mut ExportedPolicy, obs: &[Vec<f32>], robots: usize, resets: &[usize]) -> Vec<Vec<f32>> {
    obs.iter()
        .enumerate()
        .map(|(i, o)| {
            if resets.contains(&i) {
                p.reset_memory();
            }
            let mut a = vec![0.0; robots * ACT];
            p.act_deterministic(o, robots, &mut a);
            a
        })
        .collect()
}

fn max_diff(x: &[Vec<f32>], y: &[Vec<f32>]) -> f32 {
    x.iter().flatten().zip(y.iter().flatten()).map(|(a, b)| (a - b).abs()).fold(0.0, f32::max)
}

#[test]
fn the_graph_carries_the_window_as_state_and_names_its_shapes() {
    let h = history(5, 2);
    let p = tiny_policy("names", &h, 3);
    let g = policy_graph(&p).expect("graph");
    let width = (5 - 1) * 2 * h.channels();
    assert_eq!(g.inputs, vec![("obs".to_string(), FRAME), ("history".to_string(), width)]);
    assert_eq!(g.outputs, vec![("action".to_string(), ACT), ("history_out".to_string(), width)]);
    assert_eq!(g.nodes.iter().filter(|n| n.op == "Conv").count(), 1);
}

#[test]
fn stepped_graph_matches_the_rust_policy_over_resets_and_robots() {
    let h = history(5, 2);
    let mut p = tiny_policy("steps", &h, 3);
    let (robots, resets) = (2, [0, 23]);
    let obs = frames(50, robots, 9);
    let want = rust_actions(&mut p, &obs, robots, &resets);
    let got = graph_actions(&p, &obs, robots, &resets);
    let worst = max_diff(&want, &got);
    assert!(worst <= 1e-5, "graph and Rust policy differ by {worst}");
}

#[test]
fn after_a_reset_the_same_frames_give_the_same_actions_and_memory_matters() {
    let h = history(4, 3);
    let mut p = tiny_policy("reset", &h, 2);
    let mut obs = frames(20, 1, 11);
    obs.extend(obs.clone());
    let run = graph_actions(&p, &obs, 1, &[0, 20]);
    assert!(max_diff(&run[..20], &run[20..]) <= 1e-6, "a reset must restart the memory");
    let unreset = graph_actions(&p, &obs, 1, &[0]);
    assert!(max_diff(&run[20..], &unreset[20..]) > 1e-3, "the window must change the action");
    let rust = rust_actions(&mut p, &obs, 1, &[0, 20]);
    assert!(max_diff(&run, &rust) <= 1e-5);
}

#[test]
fn a_one_frame_window_has_no_memory_pair() {
    let h = history(1, 1);
    let mut p = tiny_policy("one", &h, 1);
    let g = policy_graph(&p).expect("graph");
    assert_eq!(g.inputs, vec![("obs".to_string(), FRAME)]);
    assert_eq!(g.outputs, vec![("action".to_string(), ACT)]);
    let obs = frames(5, 3, 2);
    let worst = max_diff(&rust_actions(&mut p, &obs, 3, &[0]), &graph_actions(&p, &obs, 3, &[0]));
    assert!(worst <= 1e-5, "{worst}");
}
