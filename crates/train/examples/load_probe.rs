//! Per-step, per-leg probe of the scripted pit reflex: gait phase, servo tracking errors and
//! femur torque, the foot's height above the ground under it and its distance to the pit's rim.
//! The session-6 analysis of where feet cross the rim (docs/experiments.md) comes from it.
//! `cargo run --release -p hexapod-train --example load_probe -- TASK SEED EPISODES [fast|short] > out.csv`

use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::{EnvConfig, HexapodEnv, TaskKind};
use hexapod_sim::gait::TripodParams;
use hexapod_terrain::Obstacle;
use hexapod_train::evaluate::eval_episode_seed;

/// Gait phase offset of each leg (LF, LM, LR, RF, RM, RR): tripod 1 runs half a cycle behind.
const LEG_PHASE: [f64; 6] = [0.0, 0.5, 0.0, 0.5, 0.0, 0.5];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: load_probe TASK SEED EPISODES [fast|short]";
    let task = TaskKind::parse(args.get(1).ok_or(usage)?).ok_or("unknown task")?;
    let seed: u64 = args.get(2).ok_or(usage)?.parse()?;
    let episodes: usize = args.get(3).ok_or(usage)?.parse()?;
    let gait = match args.get(4).map_or("short", String::as_str) {
        "fast" => TripodParams::fast(),
        "short" => TripodParams::short_step(),
        other => return Err(format!("unknown gait `{other}`").into()),
    };
    let period = gait.period;
    let cfg = EnvConfig {
        task,
        gait_prior: GaitPriorConfig { enabled: true, reflex: true, gait, ..Default::default() },
        ..EnvConfig::default()
    };
    let mut env = HexapodEnv::new(cfg)?;
    let reflex = env.layout().get("reflex").ok_or("no reflex slice")?.range.start;
    println!("ep,step,t,leg,phase,ef,et,ec,ff,foot_z,ground_z,rim_d,in_pit,roll,pitch,mode");
    for k in 0..episodes {
        env.reset(eval_episode_seed(seed, k))?;
        let pit = match &env.terrain().obstacle {
            Some(Obstacle::Pit(p)) => Some(p.clone()),
            _ => None,
        };
        let (_, phase0) = env.gait_clock().ok_or("no episode")?;
        let hm = env.terrain().heightmap.clone();
        for s in 0..env.max_steps() {
            let st = env.step(&[0.0; 18])?;
            let mode = (0..4).find(|&m| st.obs[reflex + m] > 0.5).unwrap_or(9);
            let sim = env.sim_mut();
            let (ctrl, q) = (sim.data().ctrl().to_vec(), sim.joint_angles());
            let force = sim.data().actuator_force()[..18].to_vec();
            for (leg, &geom) in sim.indices().foot_geoms.iter().enumerate() {
                let p = sim.data().geom_xpos()[geom];
                let rim_d = pit.as_ref().map_or(9.0, |pp| pp.distance(p[0], p[1]) - pp.rim_radius_m);
                let j = 3 * leg;
                println!(
                    "{k},{s},{:.3},{leg},{:.3},{:.4},{:.4},{:.4},{:.3},{:.4},{:.4},{rim_d:.3},{},{:.4},{:.4},{mode}",
                    st.info.t,
                    (st.info.t / period + phase0 + LEG_PHASE[leg]).rem_euclid(1.0),
                    ctrl[j + 1] - q[j + 1],
                    ctrl[j + 2] - q[j + 2],
                    ctrl[j] - q[j],
                    force[j + 1],
                    p[2],
                    hm.height_at_mujoco(p[0], p[1]),
                    u8::from(rim_d < 0.0),
                    st.info.rpy[0],
                    st.info.rpy[1],
                );
            }
            if st.terminated || st.truncated {
                break;
            }
        }
    }
    Ok(())
}
