//! The left–right reflection of the blind recipe's rows (`[frame ‖ window]`, 21 actions): a
//! valid involution whose window part is the window of the reflected frames, and both learners
//! that store reflections (`sac.replay.mirror`, `dagger.mirror`) run on it.

mod common;

use std::path::Path;
use std::sync::atomic::AtomicBool;

use hexapod_rl::{FrameStack, Mirror, StepBatch, VecEnv};
use hexapod_train::adapter::RlEnv;
use hexapod_train::config::ActorChoice;
use hexapod_train::driver::RunFiles;
use hexapod_train::{train, Algo, TrainConfig};

/// The window of the reflected row is the window built from the reflected frames: the
/// reflection is applied frame by frame, oldest to newest, zeros staying zeros.
#[test]
fn the_reflected_row_holds_the_window_of_the_reflected_frames() {
    let cfg = common::quick_blind(0, 100, 300);
    let env0 = RlEnv::new(&cfg.env, 1, 1).expect("env");
    let layout = env0.inner().first().layout().clone();
    let history = cfg.blind.resolve(&layout).expect("blind actor").history.expect("a window");
    let mut env = env0.with_history(history.clone());
    let m = Mirror::of_env(&env, "test").expect("the blind row reflects");
    let (d, f) = (env.obs_dim(), layout.dim);
    let frame_m = Mirror::new(&hexapod_rl::MirrorMap {
        obs: hexapod_env::mirror::obs_mirror(&layout).expect("frame"),
        act: vec![],
    })
    .expect("frame map");
    let (mut row, mut mirrored, mut frame) = (vec![0.0; d], vec![0.0; d], vec![0.0; f]);
    env.reset(3, &mut row).expect("reset");
    let mut twin = FrameStack::new(history);
    let (mut out, mut window) = (StepBatch::new(1, d), vec![0.0; d - f]);
    for k in 0..80 {
        frame_m.obs.apply(&row[..f], &mut frame);
        twin.push(&frame);
        twin.write(&mut window);
        m.obs.apply(&row, &mut mirrored);
        assert_eq!(mirrored[..f], frame[..], "step {k}: the frame part");
        assert_eq!(mirrored[f..], window[..], "step {k}: the window part");
        let act: Vec<f32> = (0..21).map(|i| ((k * 7 + i) as f32 * 0.37).sin()).collect();
        env.step(&act, &mut out).expect("step");
        assert!(!out.done(0), "a 2-s episode outlasts 80 steps");
        row.copy_from_slice(&out.obs);
    }
}

fn trained(cfg: &TrainConfig, tag: &str) -> Vec<u8> {
    let d = common::fresh_dir("mirror", tag);
    train(cfg, &d, false, &AtomicBool::new(false)).expect("train");
    let bytes = std::fs::read(RunFiles::new(&d).policy_last).expect("policy");
    let _ = std::fs::remove_dir_all(&d);
    bytes
}

#[test]
fn sac_and_dagger_store_the_blind_rows_reflected() {
    // The recipe stores reflections by default; the plain run turns them off.
    let mut sac = common::quick_blind(300, 100, 300);
    sac.sac.replay.mirror = false;
    let plain = trained(&sac, "sac-plain");
    sac.sac.replay.mirror = true;
    assert_ne!(trained(&sac, "sac-mirror"), plain, "reflected transitions change the learner");

    let teacher_dir = common::fresh_dir("mirror", "teacher");
    let t = TrainConfig { actor: ActorChoice::Config, ..common::quick_blind(200, 100, 300) };
    train(&t, &teacher_dir, false, &AtomicBool::new(false)).expect("teacher");
    let mut student = common::quick_blind(300, 100, 300);
    student.algo = Algo::Dagger;
    student.dagger.teacher = Some(RunFiles::new(&teacher_dir).policy_last);
    student.dagger.learning_starts = 100;
    let plain = trained(&student, "student-plain");
    student.dagger.mirror = true;
    assert_ne!(trained(&student, "student-mirror"), plain, "reflected labels change the student");
    let _ = std::fs::remove_dir_all(Path::new(&teacher_dir));
}
