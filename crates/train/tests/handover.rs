//! The handover diagnostic (`hexapod eval --controller handover`): two blind policies over the
//! same rows, switched by the simulator's distance to the nearest obstacle. Within reach of
//! every obstacle it is the near policy, on bare ground the far one, episode for episode;
//! shadowed, the far one drives and the near one's gap to it is logged; two policies that read
//! other rows are refused.

mod common;

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use hexapod_env::{EnvConfig, TaskKind};
use hexapod_rl::export::ExportedPolicy;
use hexapod_train::driver::RunFiles;
use hexapod_train::evaluate::{evaluate, Controller, PolicyController};
use hexapod_train::handover::HandoverController;
use hexapod_train::{train, TrainConfig};

fn blind(tag: &str, seed: u64) -> (PathBuf, TrainConfig) {
    let d = common::fresh_dir("handover", tag);
    let cfg = TrainConfig { seed, ..common::quick_blind(200, 100, 200) };
    train(&cfg, &d, false, &AtomicBool::new(false)).expect("blind sac");
    (RunFiles::new(&d).policy_last, cfg)
}

fn load(p: &Path) -> ExportedPolicy {
    ExportedPolicy::load(p).expect("policy")
}

/// The returns of two episodes on `task`, bit for bit.
fn returns(cfg: &EnvConfig, task: TaskKind, ctrl: &mut dyn Controller) -> Vec<u64> {
    let cfg = EnvConfig { task, terrain: None, ..cfg.clone() };
    let (_, eps) = evaluate(&cfg, ctrl, 5, 2).expect("episodes");
    eps.iter().map(|e| e.ret.to_bits()).collect()
}

fn plain(cfg: &EnvConfig, task: TaskKind, p: &Path) -> Vec<u64> {
    let mut policy = load(p);
    returns(cfg, task, &mut PolicyController { policy: &mut policy, name: "plain".into() })
}

#[test]
fn the_handover_is_the_near_policy_by_an_obstacle_and_the_far_one_elsewhere() {
    let ((a, cfg), (b, _)) = (blind("a", 1), blind("b", 2));
    let env = &cfg.env;
    let (pit_a, pit_b) = (plain(env, TaskKind::AvoidPit, &a), plain(env, TaskKind::AvoidPit, &b));
    assert_ne!(pit_a, pit_b, "the two policies must walk apart");
    // The obstacle slice clips the distance at 3 m: within 3 m of it is everywhere.
    let mut always_near = HandoverController::new(load(&a), load(&b), 3.0).expect("same rows");
    assert_eq!(returns(env, TaskKind::AvoidPit, &mut always_near), pit_b);
    assert!(always_near.near_steps > 0);
    // Bare ground has no obstacle: the far policy drives throughout.
    let mut bare = HandoverController::new(load(&a), load(&b), 0.8).expect("same rows");
    assert_eq!(returns(env, TaskKind::Walk, &mut bare), plain(env, TaskKind::Walk, &a));
    assert_eq!(bare.near_steps, 0);
    // Shadowed, the far policy drives everywhere; the near one's gap to it is logged by band.
    let mut shadow = HandoverController::new(load(&a), load(&b), 3.0).expect("same rows").shadow();
    assert_eq!(returns(env, TaskKind::AvoidPit, &mut shadow), pit_a);
    let steps: u64 = shadow.gap.steps.iter().sum();
    assert!(steps > 0 && steps == shadow.near_steps, "{:?}", shadow.gap);
    assert!(shadow.gap.sum.iter().sum::<f64>() > 0.0, "two policies apart");
    // The 3 steering entries' mean gap is part of the 21 entries' mean: at most 7 times it.
    let g = &shadow.gap;
    assert!(g.steer_sum.iter().sum::<f64>() > 0.0, "the steering entries differ too: {g:?}");
    assert!(g.steer_sum.iter().zip(&g.sum).all(|(s, a)| *s <= 7.0 * a + 1e-9), "{g:?}");
    let mut itself = HandoverController::new(load(&a), load(&a), 3.0).expect("same rows").shadow();
    returns(env, TaskKind::AvoidPit, &mut itself);
    assert!(
        itself.near_steps > 0 && itself.gap.sum.iter().chain(&itself.gap.steer_sum).all(|&g| g == 0.0),
        "{:?}",
        itself.gap
    );
    let walk = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../policies/walk/policy.safetensors");
    let e = HandoverController::new(load(&a), load(&walk), 0.8).err().expect("other rows");
    assert!(e.contains("other rows"), "{e}");
    let e = HandoverController::new(load(&a), load(&b), 4.0).err().expect("too far");
    assert!(e.contains("outside"), "{e}");
    for p in [a, b] {
        let _ = std::fs::remove_dir_all(p.parent().expect("run"));
    }
}
