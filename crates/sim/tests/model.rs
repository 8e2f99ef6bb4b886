//! The generated JetHexa model: structure, mass, geometry, standing, servo saturation.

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
        assert!(
            r[0] >= -3.43 && r[1] <= 3.43 && r[1] > 3.0,
            "actuator {i} forcerange {r:?}"
        );
    }
    let mass: f64 = sim.model().body_mass().iter().sum();
    assert!((2.4..=2.8).contains(&mass), "total mass {mass}");
}
