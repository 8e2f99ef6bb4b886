//! The guided recipe in one command (`[guide.teacher]`): the teacher stage and the guided stage
//! give the bits of the two commands they stand for, a run stopped in the teacher stage goes on
//! from there with `--resume`, a fresh start over a teacher's checkpoint is refused, and
//! `handover = "average"` guides with the teacher's averaged policy.

mod common;

use std::path::Path;
use std::sync::atomic::AtomicBool;

use hexapod_train::config::ActorChoice;
use hexapod_train::driver::RunFiles;
use hexapod_train::guide::GuideConfig;
use hexapod_train::staged::{student_config, teacher_config, teacher_dir, Handover, TeacherStage};
use hexapod_train::{train, train_staged, TrainConfig};

fn staged_cfg() -> TrainConfig {
    let mut cfg = common::quick_blind(300, 100, 300);
    let teacher = TeacherStage { total_steps: 200, buffer_size: 1000, ..TeacherStage::default() };
    cfg.guide =
        GuideConfig { share: 1.0, decay_steps: 10_000, near_m: 5.0, teacher: Some(teacher), policy: None };
    cfg
}

fn bytes(run: &Path) -> Vec<u8> {
    std::fs::read(RunFiles::new(run).policy_last).expect("policy")
}

#[test]
fn one_staged_command_gives_the_two_commands_bits() {
    let cfg = staged_cfg();
    let stage = cfg.guide.teacher.clone().expect("stage");
    let tcfg = teacher_config(&cfg, &stage);
    assert_eq!(tcfg.actor, ActorChoice::Config);
    assert_eq!((tcfg.total_steps, tcfg.learner_threads), (200, 2));
    assert!(tcfg.sac.replay.overlap_env_step && !tcfg.sac.replay.mirror && tcfg.guide.policy.is_none());
    let (one, two) = (common::fresh_dir("staged", "one"), common::fresh_dir("staged", "two"));
    let s = train_staged(&cfg, &one, false, &AtomicBool::new(false)).expect("staged");
    assert_eq!(s.env_steps, 300, "the summary is the guided stage's");
    train(&tcfg, &teacher_dir(&two), false, &AtomicBool::new(false)).expect("teacher");
    train(&student_config(&cfg, &teacher_dir(&two)), &two, false, &AtomicBool::new(false)).expect("student");
    assert_eq!(bytes(&teacher_dir(&one)), bytes(&teacher_dir(&two)), "teacher stage = teacher command");
    assert_eq!(bytes(&one), bytes(&two), "guided stage = guided command");
    // The guided stage's resolved config names its guide and no stage: `--resume` trains on.
    let written = TrainConfig::load(&RunFiles::new(&one).config).expect("config");
    assert_eq!(written.guide.policy, Some(RunFiles::new(&teacher_dir(&one)).policy_last));
    assert!(written.guide.teacher.is_none());
    for d in [one, two] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn a_run_stopped_in_the_teacher_stage_resumes_there() {
    let cfg = staged_cfg();
    let d = common::fresh_dir("staged", "stopped");
    let s = train_staged(&cfg, &d, false, &AtomicBool::new(true)).expect("stopped");
    assert!(s.stopped && s.env_steps == 0, "stopped at once: {s:?}");
    assert!(!RunFiles::new(&d).checkpoint.exists(), "no guided stage yet");
    let e = train_staged(&cfg, &d, false, &AtomicBool::new(false)).expect_err("fresh over a teacher");
    assert!(e.to_string().contains("teacher/checkpoint.safetensors"), "{e}");
    // `--resume` reads the staged config the run folder holds.
    let staged = TrainConfig::load(&RunFiles::new(&d).config).expect("staged config");
    assert_eq!(staged, cfg);
    let s = train_staged(&staged, &d, true, &AtomicBool::new(false)).expect("resumed");
    assert_eq!(s.env_steps, 300);
    let teacher = std::fs::read_to_string(teacher_dir(&d).join("summary.json")).expect("teacher summary");
    assert!(teacher.contains("\"env_steps\": 200"), "{teacher}");
    let mut bad = staged_cfg();
    bad.guide.policy = Some("t.safetensors".into());
    assert!(bad.validate().is_err_and(|e| e.contains("guide.teacher")), "a stage and a file: refused");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn the_teacher_stage_explores_with_its_own_noise() {
    // The guided stage's pink noise (EXP-blind-48) must not reach the teacher: the two-command
    // form trains the teacher with white noise.
    let mut cfg = staged_cfg();
    cfg.sac.exploration.beta = 1.0;
    let stage = cfg.guide.teacher.clone().expect("stage");
    assert_eq!(teacher_config(&cfg, &stage).sac.exploration.beta, 0.0, "white by default");
    let tdir = common::fresh_dir("staged", "noise");
    assert_eq!(student_config(&cfg, &tdir).sac.exploration.beta, 1.0, "the student keeps its own");
    let mut pink = stage.clone();
    pink.exploration.beta = 2.0;
    assert_eq!(teacher_config(&cfg, &pink).sac.exploration.beta, 2.0, "a stage may choose");
    let parsed: TeacherStage = toml::from_str("[exploration]\nbeta = 1.0\n").expect("toml");
    assert_eq!(parsed.exploration.beta, 1.0);
    pink.exploration.beta = 5.0;
    cfg.guide.teacher = Some(pink);
    assert!(cfg.validate().is_err_and(|e| e.contains("guide.teacher") && e.contains("beta")), "out of range");
    let _ = std::fs::remove_dir_all(tdir);
}

#[test]
fn the_averaged_handover_guides_with_the_teachers_mean_policy() {
    let mut cfg = staged_cfg();
    // The teacher keeps its policies at 100 and 200 env steps; the guide is their mean.
    (cfg.checkpoint_every, cfg.policy_average) = (100, 2);
    let mut stage = cfg.guide.teacher.clone().expect("stage");
    stage.handover = Handover::Average;
    cfg.guide.teacher = Some(stage);
    let d = common::fresh_dir("staged", "average");
    train_staged(&cfg, &d, false, &AtomicBool::new(false)).expect("staged");
    let teacher = RunFiles::new(&teacher_dir(&d));
    let written = TrainConfig::load(&RunFiles::new(&d).config).expect("config");
    assert_eq!(written.guide.policy.as_ref(), Some(&teacher.policy_avg), "the guide is the mean");
    let (avg, last) = (std::fs::read(&teacher.policy_avg).expect("avg"), bytes(&teacher_dir(&d)));
    assert_ne!(avg, last, "the mean of two kept policies is not the last one");
    // The default keeps the recipe's file and its resolved config's bytes.
    assert_eq!(student_config(&staged_cfg(), &teacher_dir(&d)).guide.policy, Some(teacher.policy_last));
    assert!(!toml::to_string(&TeacherStage::default()).expect("toml").contains("handover"));
    let parsed: TeacherStage = toml::from_str("handover = \"average\"\n").expect("toml");
    assert_eq!(parsed.handover, Handover::Average);
    let e = toml::from_str::<TeacherStage>("handover = \"best\"\n").expect_err("unknown");
    assert!(e.to_string().contains("handover"), "{e}");
    cfg.policy_average = 0;
    let e = cfg.validate().expect_err("no average to hand over");
    assert!(e.contains("guide.teacher.handover") && e.contains("policy_average"), "{e}");
    let _ = std::fs::remove_dir_all(d);
}
