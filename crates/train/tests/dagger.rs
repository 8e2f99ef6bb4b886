//! The teacher–student recipe in miniature: a privileged teacher (`actor = "config"` over the
//! whole frame) trains, `algo = "dagger"` distils it into the blind actor, the student's policy
//! reads no privileged slice and runs like a SAC blind policy; a teacher that does not fit the
//! env is refused with its file and `dagger.teacher` named; a student may start from a blind
//! policy file (`[init_actor]`).

mod common;

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use hexapod_rl::export::ExportedPolicy;
use hexapod_train::blind::NOT_SENSED;
use hexapod_train::config::ActorChoice;
use hexapod_train::driver::RunFiles;
use hexapod_train::{train, Algo, TrainConfig};

fn quick(total: u64) -> TrainConfig {
    let mut cfg = common::quick_blind(total, 100, 300);
    cfg.dagger.learning_starts = 100;
    cfg.dagger.teacher_decay_steps = 100;
    cfg.dagger.buffer_size = 1000;
    cfg
}

fn dir(tag: &str) -> PathBuf {
    common::fresh_dir("dagger", tag)
}

fn teacher(tag: &str) -> PathBuf {
    let d = dir(&format!("teacher-{tag}"));
    let cfg = TrainConfig { actor: ActorChoice::Config, ..quick(200) };
    train(&cfg, &d, false, &AtomicBool::new(false)).expect("teacher");
    RunFiles::new(&d).policy_last
}

fn student_cfg(teacher: &Path) -> TrainConfig {
    let mut cfg = quick(300);
    cfg.algo = Algo::Dagger;
    cfg.dagger.teacher = Some(teacher.to_path_buf());
    cfg
}

#[test]
fn the_student_trains_reads_no_privileged_slice_and_repeats_for_a_seed() {
    let t = teacher("a");
    let inputs = |p: &Path| -> Vec<String> {
        let policy = ExportedPolicy::load(p).expect("policy");
        serde_json::from_value(policy.meta.extra["actor_inputs"].clone()).expect("list")
    };
    assert!(inputs(&t).iter().any(|n| n == "obstacle"), "the teacher reads the privileged frame");
    let (a, b) = (dir("student-a"), dir("student-b"));
    for d in [&a, &b] {
        let s = train(&student_cfg(&t), d, false, &AtomicBool::new(false)).expect("student");
        assert_eq!(s.env_steps, 300);
        // One gradient step per env step from the 100th (learning_starts) on: 300 − 100 + 1.
        assert_eq!(s.updates, 201);
    }
    let p = RunFiles::new(&a).policy_last;
    let names = inputs(&p);
    for name in &names {
        assert!(!NOT_SENSED.contains(&name.trim_start_matches("history/")), "the student reads `{name}`");
    }
    let student = ExportedPolicy::load(&p).expect("student policy");
    assert!(student.meta.history.is_some(), "the student keeps its window");
    assert_eq!(student.meta.act_dim, 21);
    let bytes = |d: &Path| std::fs::read(RunFiles::new(d).policy_last).expect("read");
    assert_eq!(bytes(&a), bytes(&b), "same seed, same student");
    let scalars = std::fs::read_to_string(a.join("scalars.csv")).expect("scalars");
    assert!(scalars.contains("losses/imitation_loss") && scalars.contains("losses/teacher_share"));
    for d in [a, b, t.parent().expect("run").to_path_buf()] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn a_teacher_that_does_not_fit_is_refused_by_file_and_key() {
    let missing = Path::new("/nonexistent/teacher.safetensors");
    let e =
        train(&student_cfg(missing), &dir("missing"), false, &AtomicBool::new(false)).expect_err("no file");
    assert!(e.to_string().contains("/nonexistent/teacher.safetensors"), "{e}");
    // A blind SAC policy keeps a window: not a teacher.
    let blind = dir("blind-teacher");
    train(&quick(200), &blind, false, &AtomicBool::new(false)).expect("blind sac");
    let p = RunFiles::new(&blind).policy_last;
    let e = train(&student_cfg(&p), &dir("windowed"), false, &AtomicBool::new(false)).expect_err("windowed");
    let msg = e.to_string();
    assert!(msg.contains("dagger.teacher") && msg.contains("policy_last.safetensors"), "{msg}");
    // The same layout with other contents: a teacher trained seeing everything, a student run
    // that limits the privileged slices.
    let t = teacher("b");
    let mut cfg = student_cfg(&t);
    cfg.env.obs.privileged_reach_m = Some(0.2);
    let e = train(&cfg, &dir("reach"), false, &AtomicBool::new(false)).expect_err("other obs");
    assert!(e.to_string().contains("[env.obs]"), "{e}");
    let _ = std::fs::remove_dir_all(blind);
    let _ = std::fs::remove_dir_all(t.parent().expect("run"));
}

/// The split student's loss parts add up and its near rows are there; weighing them more trains
/// another student from the same labels.
fn near_rows_are_logged_apart_and_weighed(cfg: &TrainConfig, sd: &Path, wd: &Path) {
    let s = train(cfg, sd, false, &AtomicBool::new(false)).expect("student");
    assert_eq!(s.env_steps, 300);
    let scalars = std::fs::read_to_string(sd.join("scalars.csv")).expect("scalars");
    let last = |tag: &str| -> f64 {
        let line = scalars.lines().rfind(|l| l.contains(tag)).expect(tag);
        line.rsplit(',').next().and_then(|v| v.parse().ok()).expect("value")
    };
    let (near_part, far_part) = (last("losses/near_part"), last("losses/far_part"));
    assert!((near_part + far_part - last("losses/imitation_loss")).abs() < 1e-5);
    assert!(last("losses/near_share") > 0.0, "the run's states by the obstacle are labelled near");
    let mut cfg = cfg.clone();
    cfg.dagger.near_weight = 4.0;
    let w = train(&cfg, wd, false, &AtomicBool::new(false)).expect("weighted");
    let (p1, p4) = (RunFiles::new(sd).policy_last, RunFiles::new(wd).policy_last);
    assert_ne!(std::fs::read(p1).expect("p1"), std::fs::read(p4).expect("p4"), "near_weight must act");
    assert_eq!(w.env_steps, 300);
}

#[test]
fn a_blind_near_teacher_labels_the_states_by_an_obstacle_and_must_share_the_window() {
    use hexapod_rl::Policy as _;
    use hexapod_train::teacher::{ObstacleCols, Teacher};
    let t = teacher("c");
    let blind = dir("near-blind");
    train(&quick(200), &blind, false, &AtomicBool::new(false)).expect("blind sac");
    let near = RunFiles::new(&blind).policy_last;
    let (mut far, mut nearp) =
        (ExportedPolicy::load(&t).expect("t"), ExportedPolicy::load(&near).expect("n"));
    let (row, frame, a) = (nearp.meta.obs_dim, far.meta.obs_dim, far.meta.act_dim);
    let k = common::obstacle_start(&far);
    // Two rows alike but for the obstacle: a pit's rim 0.3 m ahead, then 2 m ahead.
    let mut rows: Vec<f32> = (0..2 * row).map(|i| ((i % 17) as f32 * 0.1 - 0.8).sin() * 0.5).collect();
    rows[k..k + 2].copy_from_slice(&[-1.0, 0.3]);
    rows[row + k..row + k + 2].copy_from_slice(&[-1.0, 2.0]);
    let (mut want_near, mut want_far) = (vec![0.0; a], vec![0.0; a]);
    nearp.act_rows(&rows[..row], 1, &mut want_near);
    far.act_rows(&rows[row..row + frame], 1, &mut want_far);
    assert_ne!(want_near, want_far, "the two teachers must tell apart");
    let cols = ObstacleCols { kind: k, distance: k + 1 };
    let mut split = Teacher::split(far, nearp, cols, 0.8);
    assert_eq!(split.row_width(), row, "the split reads the student's whole row");
    let mut got = vec![0.0; 2 * a];
    split.act_deterministic(&rows, 2, &mut got);
    assert_eq!(&got[..a], &want_near[..], "the pit 0.3 m ahead: the blind teacher labels");
    assert_eq!(&got[a..], &want_far[..], "the pit 2 m ahead: the privileged teacher labels");
    assert_eq!(split.near_labels(), 1);
    use hexapod_rl::Labeller as _;
    assert!(split.labelled_near(0) && !split.labelled_near(1), "each row says who labelled it");
    assert!(!split.unlabelled(0) && !split.unlabelled(1));
    let mut split = split.with_unlabelled_to(2.5);
    split.act_deterministic(&rows, 2, &mut got);
    assert!(split.labelled_near(0) && !split.unlabelled(0), "0.3 m: still the blind teacher's");
    assert!(split.unlabelled(1) && !split.labelled_near(1), "2 m, inside 2.5 m: left unlabelled");
    // The student trains with the split labels, the near rows' loss logged apart.
    let mut cfg = student_cfg(&t);
    cfg.dagger.near_teacher = Some(near.clone());
    let (sd, wd) = (dir("near-student"), dir("near-weighted"));
    near_rows_are_logged_apart_and_weighed(&cfg, &sd, &wd);
    cfg.dagger.near_m = 5.0;
    let e = train(&cfg, &dir("near-far"), false, &AtomicBool::new(false)).expect_err("near_m");
    assert!(e.to_string().contains("dagger.near_m"), "{e}");
    cfg.dagger.near_m = 0.8;
    cfg.dagger.unlabelled_to_m = 0.5;
    let e = train(&cfg, &dir("near-far"), false, &AtomicBool::new(false)).expect_err("inside near_m");
    assert!(e.to_string().contains("dagger.unlabelled_to_m"), "{e}");
    cfg.dagger.unlabelled_to_m = 0.0;
    // The privileged teacher keeps no window: not a near teacher.
    cfg.dagger.near_teacher = Some(t.clone());
    let e = train(&cfg, &dir("near-windowless"), false, &AtomicBool::new(false)).expect_err("no window");
    let msg = e.to_string();
    assert!(msg.contains("dagger.near_teacher") && msg.contains("policy_last.safetensors"), "{msg}");
    for d in [blind, sd, wd, dir("near-far"), t.parent().expect("run").to_path_buf()] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn a_student_starts_from_a_blind_policy_file_and_learns_from_there() {
    use hexapod_train::config::InitActor;
    let t = teacher("d");
    let blind = dir("init-blind");
    train(&quick(200), &blind, false, &AtomicBool::new(false)).expect("blind sac");
    let file = RunFiles::new(&blind).policy_last;
    let src = ExportedPolicy::load(&file).expect("source");
    let student = |cfg: &TrainConfig, tag: &str| {
        let d = dir(tag);
        train(cfg, &d, false, &AtomicBool::new(false)).expect(tag);
        (ExportedPolicy::load(&RunFiles::new(&d).policy_last).expect("student"), d)
    };
    let mut cfg = student_cfg(&t);
    cfg.init_actor = Some(InitActor { policy: file.clone(), log_std: None });
    // No gradient step before learning_starts: the student is the file's actor, bit for bit.
    cfg.dagger.learning_starts = 1000;
    let (kept, a) = student(&cfg, "init-kept");
    assert_eq!(kept.actor.params, src.actor.params, "the student did not start from the file");
    cfg.dagger.learning_starts = 100;
    let (moved, b) = student(&cfg, "init-moved");
    assert_ne!(moved.actor.params, src.actor.params, "the student never learned from its start");
    // The student acts by its mean: a log-std to restart from means nothing to it.
    cfg.init_actor = Some(InitActor { policy: file.clone(), log_std: Some(-2.0) });
    let e = train(&cfg, &dir("init-logstd"), false, &AtomicBool::new(false)).expect_err("log_std");
    assert!(e.to_string().contains("init_actor.log_std"), "{e}");
    // The privileged teacher's MLP over the whole frame is not the student's actor.
    cfg.init_actor = Some(InitActor { policy: t.clone(), log_std: None });
    let e = train(&cfg, &dir("init-mlp"), false, &AtomicBool::new(false)).expect_err("another actor");
    let msg = e.to_string();
    assert!(msg.contains("init_actor.policy") && msg.contains("policy_last.safetensors"), "{msg}");
    for d in [blind, a, b, dir("init-logstd"), dir("init-mlp"), t.parent().expect("run").to_path_buf()] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn dagger_needs_the_blind_actor_and_a_teacher() {
    let mut cfg = quick(100);
    cfg.algo = Algo::Dagger;
    assert!(cfg.validate().expect_err("no teacher").contains("dagger.teacher"));
    cfg.dagger.teacher = Some("t.safetensors".into());
    cfg.actor = ActorChoice::Paper;
    assert!(cfg.validate().expect_err("not blind").contains("actor = \"blind\""));
}
