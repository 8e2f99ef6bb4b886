//! `[init_actor]`: SAC started from a policy file's actor. While `sac.actor_delay` lasts the
//! actor is exactly the file's (only the critics learn); `log_std` resets the exploration rows;
//! after the delay the actor learns; a policy of another architecture is refused by file and key.

mod common;

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use hexapod_nn::tanh_gaussian::raw_log_std;
use hexapod_rl::export::ExportedPolicy;
use hexapod_rl::Warmup;
use hexapod_train::config::{ActorChoice, InitActor};
use hexapod_train::driver::RunFiles;
use hexapod_train::{train, Algo, TrainConfig};

fn quick(total: u64) -> TrainConfig {
    TrainConfig { eval_every: 0, ..common::quick_blind(total, 100, 300) }
}

fn dir(tag: &str) -> PathBuf {
    common::fresh_dir("init-actor", tag)
}

fn run(cfg: &TrainConfig, tag: &str) -> (PathBuf, ExportedPolicy) {
    let d = dir(tag);
    train(cfg, &d, false, &AtomicBool::new(false)).expect(tag);
    let p = ExportedPolicy::load(&RunFiles::new(&d).policy_last).expect("policy");
    (d, p)
}

fn started_from(source: &Path, log_std: Option<f32>, delay: u64) -> TrainConfig {
    let mut cfg = quick(200);
    cfg.seed = 7;
    cfg.init_actor = Some(InitActor { policy: source.to_path_buf(), log_std });
    cfg.sac.actor_delay = delay;
    cfg.sac.replay.warmup = Warmup::Policy;
    cfg
}

#[test]
fn sac_starts_from_the_files_actor_and_keeps_it_while_the_critics_learn() {
    let (src_dir, src) = run(&quick(200), "source");
    let file = RunFiles::new(&src_dir).policy_last;
    // 101 updates, all inside the delay: the actor is still the file's, bit for bit.
    let (a, kept) = run(&started_from(&file, None, 1000), "kept");
    assert_eq!(kept.actor.params, src.actor.params, "the actor moved during actor_delay");
    // The log-std rows restart from −2 (zero weights, constant bias); the μ rows are the file's.
    let (b, reset) = run(&started_from(&file, Some(-2.0), 1000), "reset");
    let tensors = reset.actor.named_tensors();
    let [.., (_, shape, w), (_, _, bias)] = tensors.as_slice() else { panic!("no output layer") };
    let (act, inp) = (21, shape[1]);
    let h = raw_log_std(-2.0).expect("in range");
    assert!(reset.actor.params[bias.start + act..bias.end].iter().all(|&v| v == h));
    assert!(reset.actor.params[w.start + act * inp..w.end].iter().all(|&v| v == 0.0));
    assert_eq!(
        reset.actor.params[w.start..w.start + act * inp],
        src.actor.params[w.start..w.start + act * inp]
    );
    // A delay shorter than the run: the actor learns after it.
    let (c, moved) = run(&started_from(&file, None, 50), "moved");
    assert_ne!(moved.actor.params, src.actor.params, "the actor never learned after the delay");
    let e = train(&started_from(&file, Some(3.0), 0), &dir("range"), false, &AtomicBool::new(false))
        .expect_err("log_std out of range");
    assert!(e.to_string().contains("log_std") && e.to_string().contains("init_actor.policy"), "{e}");
    for d in [src_dir, a, b, c] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn a_policy_of_another_actor_is_refused_by_file_and_key() {
    let (mlp_dir, _) = run(&TrainConfig { actor: ActorChoice::Config, ..quick(150) }, "mlp");
    let file = RunFiles::new(&mlp_dir).policy_last;
    let e = train(&started_from(&file, None, 0), &dir("refused"), false, &AtomicBool::new(false))
        .expect_err("an MLP over the whole frame is not the blind actor");
    let msg = e.to_string();
    assert!(msg.contains("init_actor.policy") && msg.contains("policy_last.safetensors"), "{msg}");
    let missing = started_from(Path::new("/nonexistent/student.safetensors"), None, 0);
    let e = train(&missing, &dir("missing"), false, &AtomicBool::new(false)).expect_err("no file");
    assert!(e.to_string().contains("/nonexistent/student.safetensors"), "{e}");
    let mut cfg = started_from(&file, None, 0);
    cfg.algo = Algo::Td3;
    assert!(cfg.validate().expect_err("td3").contains("init_actor"));
    let _ = std::fs::remove_dir_all(mlp_dir);
}
