//! The generated JetHexa model: structure, mass, geometry, standing, servo saturation.

use hexapod_sim::attitude::rpy;
use hexapod_sim::gait::{TripodGait, TripodParams};
use hexapod_sim::kinematics::{foot_position, neutral_pose};
use hexapod_sim::mjcf::{scene_xml, Ground, PhysicsOptions};
use hexapod_sim::robot::RobotSpec;
use hexapod_sim::Sim;

fn flat_sim() -> (RobotSpec, Sim) {
    let spec = RobotSpec::jethexa();
    let xml = scene_xml(&spec, &Ground::Plane, &PhysicsOptions::default()).expect("xml");
    let sim = Sim::from_xml(&xml).expect("model loads");
    (spec, sim)
}

#[test]
fn model_has_18_hinges_18_limited_actuators_and_real_mass() {
    let (_, sim) = flat_sim();
    let m = sim.model().ffi();
    assert_eq!(m.njnt, 19, "free joint + 18 hinges");
    assert_eq!(m.nu, 18);
    let fr = sim.model().actuator_forcerange();
    for (i, r) in fr.iter().enumerate() {
        assert!(r[0] >= -3.43 && r[1] <= 3.43 && r[1] > 3.0, "actuator {i} forcerange {r:?}");
    }
    let mass: f64 = sim.model().body_mass().iter().sum();
    assert!((2.4..=2.8).contains(&mass), "total mass {mass}");
}

fn standing_sim() -> (RobotSpec, Sim) {
    let (spec, mut sim) = flat_sim();
    let q = neutral_pose(&spec).expect("neutral");
    sim.place([0.0, 0.0, spec.stance_height + 0.002], 0.0, &q);
    (spec, sim)
}

#[test]
fn coxa_joints_sit_at_table_1() {
    let (spec, sim) = standing_sim();
    let m = sim.model();
    let torso = sim.torso_pos();
    let table1 =
        [[93.6, 50.805], [0.0, 73.575], [-93.6, 50.805], [93.6, -50.805], [0.0, -73.575], [-93.6, -50.805]];
    for (leg, want) in spec.legs.iter().zip(table1) {
        let name = format!("{}_coxa", leg.id.short());
        let b = m.name_to_id(mujoco_rs::mujoco_c::_mjtObjBase::mjOBJ_BODY, &name).expect("body");
        let p = sim.data().xpos()[b];
        for k in 0..2 {
            let got_mm = (p[k] - torso[k]) * 1000.0;
            assert!((got_mm - want[k]).abs() < 0.1, "{name} axis {k}: {got_mm} mm vs {} mm", want[k]);
        }
    }
}

#[test]
fn every_foot_points_outward_along_its_rest_direction() {
    // MuJoCo's own forward kinematics of the generated MJCF, against the leg's rest direction
    // and against the analytic FK of `kinematics`: catches legs whose hinge axes are built wrong.
    let (spec, sim) = standing_sim();
    let q = neutral_pose(&spec).expect("neutral");
    let torso = sim.torso_pos();
    for (i, leg) in spec.legs.iter().enumerate() {
        let name = format!("{}_foot", leg.id.short());
        let s = sim.model().name_to_id(mujoco_rs::mujoco_c::_mjtObjBase::mjOBJ_SITE, &name).expect("site");
        let f = sim.data().site_xpos()[s];
        let rel = [f[0] - torso[0] - leg.hip[0], f[1] - torso[1] - leg.hip[1]];
        let (sn, c) = leg.rest_yaw.sin_cos();
        let radial = rel[0] * c + rel[1] * sn;
        let tangential = -rel[0] * sn + rel[1] * c;
        assert!(radial > 0.08, "{name} radial {radial}");
        assert!(tangential.abs() < 1e-6, "{name} tangential {tangential}");
        assert!(f[2] - torso[2] < -0.05, "{name} should be below the hip");
        let fk = foot_position(&spec, leg, [q[3 * i], q[3 * i + 1], q[3 * i + 2]]);
        for k in 0..3 {
            let got = f[k] - torso[k];
            assert!((got - fk[k]).abs() < 1e-6, "{name} FK axis {k}: mujoco {got} analytic {}", fk[k]);
        }
    }
}

#[test]
fn robot_stands_still_for_ten_seconds() {
    let (_, mut sim) = standing_sim();
    sim.step_n(500); // settle 1 s
    let z0 = sim.torso_pos()[2];
    let (mut max_tilt, mut max_dz) = (0.0f64, 0.0f64);
    for _ in 0..500 {
        sim.step_n(10);
        let a = rpy(sim.torso_quat());
        max_tilt = max_tilt.max(a[0].abs()).max(a[1].abs());
        max_dz = max_dz.max((sim.torso_pos()[2] - z0).abs());
    }
    assert!(max_tilt < 0.02, "tilt {max_tilt} rad");
    assert!(max_dz < 0.005, "height drift {max_dz} m");
    assert!(!sim.diverged());
}

#[test]
fn actuator_commanded_beyond_range_saturates_at_stall_torque() {
    let (spec, mut sim) = standing_sim();
    let mut q = neutral_pose(&spec).expect("neutral");
    q[0] += 10.0; // far beyond the coxa range: ctrl is clipped to the range, force to ±3.43
    q[4] -= 10.0;
    sim.set_targets(&q);
    sim.data_mut().forward();
    let f = sim.data().actuator_force();
    assert!((f[0] - 3.43).abs() < 1e-9, "force {}", f[0]);
    assert!((f[4] + 3.43).abs() < 1e-9, "force {}", f[4]);
}

fn walk(p: TripodParams) -> hexapod_sim::rollout::WalkStats {
    let (spec, mut sim) = standing_sim();
    let g = TripodGait::new(spec, p);
    hexapod_sim::rollout::walk(&mut sim, &g, 10.0).expect("walk")
}

#[test]
fn tripod_gait_walks_forward_on_flat_ground() {
    let s = walk(TripodParams::default());
    assert!(s.mean_speed_mps >= 0.05, "{s:?}");
    assert_eq!(s.falls, 0, "{s:?}");
    assert!(s.roll_std_rad < 0.05 && s.pitch_std_rad < 0.05, "{s:?}");
}

#[test]
fn fast_gait_reaches_paper_speed_within_servo_speed_limit() {
    let s = walk(TripodParams::fast());
    assert!(s.mean_speed_mps > 0.35, "{s:?}");
    assert_eq!(s.falls, 0);
    // The back-EMF damping caps joint speed at the servo's 5.8 rad/s no-load speed.
    assert!(s.peak_joint_speed_radps < 5.8 * 1.02, "{s:?}");
}

#[test]
fn servo_step_response_is_speed_limited_and_settles() {
    let spec = RobotSpec::jethexa();
    let r = hexapod_sim::servo_response::step_response(&spec, 0, 0.5).expect("response");
    assert!(r.peak_speed_radps <= 5.8 * 1.001, "{r:?}");
    assert!(r.settle_time_s < 0.3, "{r:?}");
    assert!(r.overshoot < 0.1, "{r:?}");
    assert!(r.peak_torque_nm <= 3.43 + 1e-9, "{r:?}");
}
