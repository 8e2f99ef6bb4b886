//! Probe of the front feet under the scripted pit reflex (optionally reaching, `TripodParams::reach`):
//! per control step and front leg, the foot's commanded and measured (encoder forward kinematics)
//! height in the torso frame, the leg's servo tracking errors and joint speeds, the IMU's gyro and
//! accelerometer, and as ground truth the foot's gap to the ground under it and its distance to
//! the pit's rim.
//! `cargo run --release -p hexapod-train --example reach_probe -- TASK SEED EPISODES REACH > out.csv`

use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::{EnvConfig, HexapodEnv, TaskKind};
use hexapod_sim::gait::TripodParams;
use hexapod_sim::kinematics::foot_position;
use hexapod_sim::robot::RobotSpec;
use hexapod_terrain::Obstacle;
use hexapod_train::evaluate::eval_episode_seed;

/// Gait phase offset of each leg (LF, LM, LR, RF, RM, RR): tripod 1 runs half a cycle behind.
const LEG_PHASE: [f64; 6] = [0.0, 0.5, 0.0, 0.5, 0.0, 0.5];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: reach_probe TASK SEED EPISODES REACH";
    let task = TaskKind::parse(args.get(1).ok_or(usage)?).ok_or("unknown task")?;
    let seed: u64 = args.get(2).ok_or(usage)?.parse()?;
    let episodes: usize = args.get(3).ok_or(usage)?.parse()?;
    let reach: f64 = args.get(4).ok_or(usage)?.parse()?;
    let gait = TripodParams { reach, ..TripodParams::short_step() };
    let period = gait.period;
    let cfg = EnvConfig {
        task,
        gait_prior: GaitPriorConfig { enabled: true, reflex: true, gait, ..Default::default() },
        ..EnvConfig::default()
    };
    let spec = RobotSpec::jethexa();
    let mut env = HexapodEnv::new(cfg)?;
    let reflex = env.layout().get("reflex").ok_or("no reflex slice")?.range.start;
    println!("ep,step,t,leg,phase,z_cmd,z_meas,gap,rim_d,in_pit,roll,pitch,mode,ec,ef,et,vc,vf,vt,gx,gy,gz,ax,ay,az");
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
            let (ctrl, q, qd) = (sim.data().ctrl().to_vec(), sim.joint_angles(), sim.joint_velocities());
            let idx = sim.indices();
            let (gyro, acc) = (sim.sensor::<3>(idx.imu_adr[1]), sim.sensor::<3>(idx.imu_adr[2]));
            for leg in [0usize, 3] {
                let geom = sim.indices().foot_geoms[leg];
                let p = sim.data().geom_xpos()[geom];
                let rim_d = pit.as_ref().map_or(9.0, |pp| pp.distance(p[0], p[1]) - pp.rim_radius_m);
                let j = 3 * leg;
                let mount = &spec.legs[leg];
                let zc = foot_position(&spec, mount, [ctrl[j], ctrl[j + 1], ctrl[j + 2]])[2];
                let zm = foot_position(&spec, mount, [q[j], q[j + 1], q[j + 2]])[2];
                println!(
                    "{k},{s},{:.3},{leg},{:.3},{zc:.4},{zm:.4},{:.4},{rim_d:.3},{},{:.4},{:.4},{mode},{:.4},{:.4},{:.4},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3},{:.2},{:.2},{:.2}",
                    st.info.t,
                    (st.info.t / period + phase0 + LEG_PHASE[leg]).rem_euclid(1.0),
                    p[2] - spec.foot_radius - hm.height_at_mujoco(p[0], p[1]),
                    u8::from(rim_d < 0.0),
                    st.info.rpy[0],
                    st.info.rpy[1],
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
            if st.terminated || st.truncated {
                break;
            }
        }
    }
    Ok(())
}
