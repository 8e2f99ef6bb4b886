//! Physics throughput of model variants (frictionloss, leg-leg contacts, cone, femur contacts)
//! with the fast tripod gait: the measurement behind `Servo::friction = 0` in robot.rs.
use hexapod_sim::gait::{TripodGait, TripodParams};
use hexapod_sim::kinematics::neutral_pose;
use hexapod_sim::mjcf::{scene_xml, Ground, PhysicsOptions};
use hexapod_sim::robot::RobotSpec;
use hexapod_sim::Sim;
fn main() {
    let spec = RobotSpec::jethexa();
    let base = scene_xml(&spec, &Ground::Plane, &PhysicsOptions::default()).expect("probe");
    let variants: Vec<(&str, String)> = vec![
        ("base", base.clone()),
        ("nofrictionloss", base.replace("frictionloss=\"0.02\"", "frictionloss=\"0\"")),
        ("noleglegs", base.replace("conaffinity=\"3\"", "conaffinity=\"1\"")),
        (
            "both",
            base.replace("frictionloss=\"0.02\"", "frictionloss=\"0\"")
                .replace("conaffinity=\"3\"", "conaffinity=\"1\""),
        ),
        (
            "both+elliptic",
            base.replace("frictionloss=\"0.02\"", "frictionloss=\"0\"")
                .replace("conaffinity=\"3\"", "conaffinity=\"1\"")
                .replace("cone=\"pyramidal\"", "cone=\"elliptic\""),
        ),
        (
            "both+nofemur",
            base.replace("frictionloss=\"0.02\"", "frictionloss=\"0\"")
                .replace("conaffinity=\"3\"", "conaffinity=\"1\"")
                .replace(
                    "<default class=\"body\"><geom contype=\"4\"",
                    "<default class=\"body\"><geom contype=\"0\"",
                ),
        ),
    ];
    for (name, xml) in variants {
        let mut sim = Sim::from_xml(&xml).expect("probe");
        sim.place([0.0, 0.0, 0.102], 0.0, &neutral_pose(&spec).expect("probe"));
        let g = TripodGait::new(spec.clone(), TripodParams::fast());
        let t = std::time::Instant::now();
        let s = hexapod_sim::rollout::walk(&mut sim, &g, 10.0).expect("probe");
        let w = t.elapsed().as_secs_f64();
        println!(
            "{name}: {:.0} steps/s speed {:.3} ncon {}",
            5000.0 / w,
            s.mean_speed_mps,
            sim.data().ffi().ncon
        );
    }
}
