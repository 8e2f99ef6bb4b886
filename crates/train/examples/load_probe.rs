//! Per-step, per-leg probe of the scripted pit reflex: gait phase, servo tracking errors and
//! femur torque, the foot's height above the ground under it and its distance to the pit's rim.
//! The analysis of where feet cross the rim (docs/experiments/pit.md, EXP-pit-12) comes from it.
//! `cargo run --release -p hexapod-train --example load_probe -- TASK SEED EPISODES [fast|short] > out.csv`

mod common;

use hexapod_env::TaskKind;
use hexapod_sim::gait::TripodParams;
use hexapod_sim::robot::RobotSpec;

fn main() -> common::Res<()> {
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
    let spec = RobotSpec::jethexa();
    println!("ep,step,t,leg,phase,ef,et,ec,ff,foot_z,ground_z,rim_d,in_pit,roll,pitch,mode");
    common::for_each_step(task, gait, seed, episodes, |pr, st, env| {
        let sim = env.sim_mut();
        let (ctrl, q) = (sim.data().ctrl().to_vec(), sim.joint_angles());
        let force = sim.data().actuator_force()[..18].to_vec();
        for (leg, &geom) in sim.indices().foot_geoms.iter().enumerate() {
            let p = sim.data().geom_xpos()[geom];
            let rim_d = pr.rim_distance(p[0], p[1]);
            let j = 3 * leg;
            println!(
                "{},{},{:.3},{leg},{:.3},{:.4},{:.4},{:.4},{:.3},{:.4},{:.4},{rim_d:.3},{},{:.4},{:.4},{}",
                pr.episode,
                pr.step,
                st.info.t,
                pr.leg_phase(&spec, leg, st.info.t),
                ctrl[j + 1] - q[j + 1],
                ctrl[j + 2] - q[j + 2],
                ctrl[j] - q[j],
                force[j + 1],
                p[2],
                pr.heightmap.height_at_mujoco(p[0], p[1]),
                u8::from(rim_d < 0.0),
                st.info.rpy[0],
                st.info.rpy[1],
                pr.mode,
            );
        }
        Ok(())
    })
}
