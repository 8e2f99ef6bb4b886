//! What the per-step probes of the scripted pit reflex share (`load_probe`, `reach_probe`): the
//! reflex on a gait with a zero residual, stepped over evaluation episodes, each step handed to
//! the probe with the ground truth it prints.

use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::{EnvConfig, HexapodEnv, Step, TaskKind};
use hexapod_sim::gait::TripodParams;
use hexapod_sim::robot::RobotSpec;
use hexapod_terrain::{Heightmap, Pit};
use hexapod_train::evaluate::eval_episode_seed;

pub type Res<T> = Result<T, Box<dyn std::error::Error>>;

/// One step of a probed episode.
pub struct Probe<'a> {
    /// Episode index.
    pub episode: usize,
    /// Control step within the episode.
    pub step: usize,
    /// The episode's pit, if any.
    pub pit: Option<&'a Pit>,
    /// Its height map (ground truth).
    pub heightmap: &'a Heightmap,
    /// Reflex mode: 0 walk, 1 back, 2 turn, 3 skirt.
    pub mode: usize,
    phase0: f64,
    period: f64,
}

impl Probe<'_> {
    /// Gait phase ∈ [0, 1) of leg `leg` at time `t` (tripod 1 runs half a cycle behind).
    pub fn leg_phase(&self, spec: &RobotSpec, leg: usize, t: f64) -> f64 {
        (t / self.period + self.phase0 + 0.5 * spec.legs[leg].id.tripod() as f64).rem_euclid(1.0)
    }

    /// Distance [m] of world point (x, y) outside the pit's rim (9 without a pit).
    pub fn rim_distance(&self, x: f64, y: f64) -> f64 {
        self.pit.map_or(9.0, |p| p.distance(x, y) - p.rim_radius_m)
    }
}

/// Run the reflex on `gait` for `episodes` evaluation episodes of `task` from `seed`, calling
/// `visit` after every step.
pub fn for_each_step(
    task: TaskKind,
    gait: TripodParams,
    seed: u64,
    episodes: usize,
    mut visit: impl FnMut(&Probe, &Step, &mut HexapodEnv) -> Res<()>,
) -> Res<()> {
    let period = gait.period;
    let cfg = EnvConfig {
        task,
        gait_prior: GaitPriorConfig { enabled: true, reflex: true, gait, ..Default::default() },
        ..EnvConfig::default()
    };
    let mut env = HexapodEnv::new(cfg)?;
    let reflex = env.layout().get("reflex").ok_or("no reflex slice")?.range.start;
    for k in 0..episodes {
        env.reset(eval_episode_seed(seed, k))?;
        let pit = env.terrain().pit().cloned();
        let (_, phase0) = env.gait_clock().ok_or("no episode")?;
        let heightmap = env.terrain().heightmap.clone();
        for s in 0..env.max_steps() {
            let st = env.step(&[0.0; 18])?;
            let mode = (0..4).find(|&m| st.obs[reflex + m] > 0.5).unwrap_or(9);
            let probe =
                Probe { episode: k, step: s, pit: pit.as_ref(), heightmap: &heightmap, mode, phase0, period };
            visit(&probe, &st, &mut env)?;
            if st.terminated || st.truncated {
                break;
            }
        }
    }
    Ok(())
}
