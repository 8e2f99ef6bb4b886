//! The `mixed` task: its course terrain, its longer episode, and bare episodes on the course's map.

use hexapod_env::{EnvConfig, HexapodEnv, TaskKind};

#[test]
fn mixed_runs_a_course_for_fifteen_seconds() {
    let mut env = HexapodEnv::new(EnvConfig { task: TaskKind::Mixed, ..Default::default() }).expect("env");
    assert_eq!(env.max_steps(), 750, "15 s at 50 Hz");
    for seed in 0..5 {
        env.reset(seed).expect("reset");
        let n = env.terrain().obstacles.len();
        assert!((2..=3).contains(&n), "seed {seed}: {n} obstacles");
    }
    let cfg = EnvConfig { task: TaskKind::Mixed, episode_seconds: Some(10.0), ..Default::default() };
    assert_eq!(HexapodEnv::new(cfg).expect("env").max_steps(), 500, "an explicit length wins");
}

#[test]
fn bare_mixed_episodes_use_the_course_map() {
    let cfg = EnvConfig { task: TaskKind::Mixed, obstacle_prob: 0.5, ..Default::default() };
    let mut env = HexapodEnv::new(cfg).expect("env");
    let mut bare = 0;
    for seed in 0..12 {
        env.reset(seed).expect("a bare episode fits the compiled height field");
        let t = env.terrain();
        assert_eq!(t.heightmap.x_range(), [-1.0, 7.0], "seed {seed}");
        bare += usize::from(t.obstacles.is_empty());
        env.step(&[0.0; 18]).expect("step");
    }
    assert!((1..12).contains(&bare), "{bare} of 12 episodes bare at p = 0.5");
}
