//! Probe of the front feet under the scripted pit reflex (optionally reaching, `TripodParams::reach`):
//! per control step and front leg, the foot's commanded and measured (encoder forward kinematics)
//! height in the torso frame, the leg's servo tracking errors and joint speeds, the IMU's gyro and
//! accelerometer, and as ground truth the foot's gap to the ground under it and its distance to
//! the pit's rim.
//! `cargo run --release -p hexapod-train --example reach_probe -- TASK SEED EPISODES REACH > out.csv`

mod common;

use hexapod_env::TaskKind;
use hexapod_sim::gait::TripodParams;
use hexapod_sim::kinematics::foot_position;
use hexapod_sim::robot::RobotSpec;

fn main() -> common::Res<()> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: reach_probe TASK SEED EPISODES REACH";
    let task = TaskKind::parse(args.get(1).ok_or(usage)?).ok_or("unknown task")?;
    let seed: u64 = args.get(2).ok_or(usage)?.parse()?;
    let episodes: usize = args.get(3).ok_or(usage)?.parse()?;
    let reach: f64 = args.get(4).ok_or(usage)?.parse()?;
    let gait = TripodParams { reach, ..TripodParams::short_step() };
    let spec = RobotSpec::jethexa();
    println!("ep,step,t,leg,phase,z_cmd,z_meas,gap,rim_d,in_pit,roll,pitch,mode,ec,ef,et,vc,vf,vt,gx,gy,gz,ax,ay,az");
    common::for_each_step(task, gait, seed, episodes, |pr, st, env| {
        let sim = env.sim_mut();
        let (ctrl, q, qd) = (sim.data().ctrl().to_vec(), sim.joint_angles(), sim.joint_velocities());
        let idx = sim.indices();
        let (gyro, acc) = (sim.sensor::<3>(idx.imu_adr[1]), sim.sensor::<3>(idx.imu_adr[2]));
        for leg in [0usize, 3] {
            let p = sim.data().geom_xpos()[idx.foot_geoms[leg]];
            let rim_d = pr.rim_distance(p[0], p[1]);
            let j = 3 * leg;
            let mount = &spec.legs[leg];
            let zc = foot_position(&spec, mount, [ctrl[j], ctrl[j + 1], ctrl[j + 2]])[2];
            let zm = foot_position(&spec, mount, [q[j], q[j + 1], q[j + 2]])[2];
            println!(
                "{},{},{:.3},{leg},{:.3},{zc:.4},{zm:.4},{:.4},{rim_d:.3},{},{:.4},{:.4},{},{:.4},{:.4},{:.4},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3},{:.2},{:.2},{:.2}",
                pr.episode,
                pr.step,
                st.info.t,
                pr.leg_phase(&spec, leg, st.info.t),
                p[2] - spec.foot_radius - pr.heightmap.height_at_mujoco(p[0], p[1]),
                u8::from(rim_d < 0.0),
                st.info.rpy[0],
                st.info.rpy[1],
                pr.mode,
                ctrl[j] - q[j],
                ctrl[j + 1] - q[j + 1],
                ctrl[j + 2] - q[j + 2],
                qd[j],
                qd[j + 1],
                qd[j + 2],
                gyro[0],
                gyro[1],
                gyro[2],
                acc[0],
                acc[1],
                acc[2],
            );
        }
        Ok(())
    })
}
