//! Height-field scenes: orientation and scale of the field in MuJoCo, in-place terrain swaps,
//! and spawning on uneven ground.

use hexapod_sim::attitude::rpy;
use hexapod_sim::mjcf::PhysicsOptions;
use hexapod_sim::robot::RobotSpec;
use hexapod_sim::scene::{build, hfield_ground, spawn};
use hexapod_sim::Sim;
use hexapod_terrain::{spec_with_overrides, Terrain, TerrainKind};
use rand::{Rng, SeedableRng};

fn terrain(kind: TerrainKind, seed: u64, sets: &[&str]) -> Terrain {
    spec_with_overrides(kind, sets).expect("spec").generate(seed).expect("terrain")
}

fn scene(t: &Terrain) -> (RobotSpec, Sim) {
    let spec = RobotSpec::jethexa();
    let sim = build(&spec, &hfield_ground(&t.heightmap.to_mujoco_hfield()), &PhysicsOptions::default())
        .expect("scene");
    (spec, sim)
}

fn assert_rays_match(sim: &mut Sim, t: &Terrain, seed: u64) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let [xr, yr] = [t.heightmap.x_range(), t.heightmap.y_range()];
    for _ in 0..100 {
        let x = rng.gen_range(xr[0] + 0.05..xr[1] - 0.05);
        let y = rng.gen_range(yr[0] + 0.05..yr[1] - 0.05);
        let d = sim.ray_down(x, y, 2.0).expect("ray hits the terrain");
        let (got, want) = (2.0 - d, t.heightmap.height_at_mujoco(x, y));
        assert!((got - want).abs() < 0.002, "at ({x:.3}, {y:.3}): mujoco {got:.4} m, map {want:.4} m");
    }
}

#[test]
fn mj_ray_sees_the_generated_heights() {
    // A hill off-centre makes a transposed or mirrored field fail loudly.
    let t = terrain(TerrainKind::Hill, 3, &[]);
    let (_, mut sim) = scene(&t);
    // The robot stands at the origin; move it out of the rays' way.
    sim.place([0.0, 0.0, 5.0], 0.0, &[0.0; 18]);
    assert_rays_match(&mut sim, &t, 1);
}

#[test]
fn terrain_swaps_in_place() {
    let a = terrain(TerrainKind::Perlin, 1, &[]);
    let b = terrain(TerrainKind::Perlin, 2, &[]);
    let (_, mut sim) = scene(&a);
    // Same vertical range for both, so the swap is a pure data copy.
    let (lo, hi) = (-0.2, 0.4);
    let hb = b.heightmap.to_mujoco_hfield_in_range(lo, hi, 0.1).expect("range");
    let ha = a.heightmap.to_mujoco_hfield_in_range(lo, hi, 0.1).expect("range");
    let mut sim2 =
        build(&RobotSpec::jethexa(), &hfield_ground(&ha), &PhysicsOptions::default()).expect("scene");
    sim2.set_hfield(&hb.data).expect("swap");
    sim2.place([0.0, 0.0, 5.0], 0.0, &[0.0; 18]);
    assert_rays_match(&mut sim2, &b, 2);
    assert!(sim.set_hfield(&hb.data[1..]).is_err(), "wrong size is rejected");
}

fn settle_and_check(t: &Terrain, x: f64, y: f64, yaw: f64) {
    let (spec, mut sim) = scene(t);
    spawn(&mut sim, &spec, &t.heightmap, x, y, yaw).expect("spawn");
    let z_spawn = sim.torso_pos()[2];
    let mut peak_z = z_spawn;
    for _ in 0..100 {
        sim.step_n(10);
        peak_z = peak_z.max(sim.torso_pos()[2]);
    }
    let a = rpy(sim.torso_quat());
    let p = sim.torso_pos();
    let ground = t.heightmap.height_at_mujoco(p[0], p[1]);
    assert!(peak_z - z_spawn < 0.01, "launched: rose {:.3} m", peak_z - z_spawn);
    assert!(!sim.torso_touches_ground(), "torso on the ground");
    assert!(p[2] - ground > 0.06, "torso {:.3} m above ground", p[2] - ground);
    assert!(a[0].abs() < 0.35 && a[1].abs() < 0.35, "tilted {a:?}");
    let v: f64 = sim.data().qvel()[..3].iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!(v < 0.02, "still moving at {v} m/s");
    assert!(!sim.diverged());
}

#[test]
fn robot_spawned_on_a_slope_comes_to_rest_standing() {
    let t = terrain(
        TerrainKind::Hill,
        5,
        &["base.amplitude_m=0.0", "hill.flank_slope_deg=15.0", "hill.height_m=0.15", "hill.centre_x_m=1.5"],
    );
    let h = t.hill().expect("hill");
    // On the hill's flank, half way up, facing along the contour.
    let c = h.centre_m;
    let r = 0.5 * (h.base_radius_m + h.top_radius_m);
    settle_and_check(&t, c[0] - r, c[1], 0.7);
}

#[test]
fn robot_spawned_on_bumpy_ground_comes_to_rest_standing() {
    let t = terrain(TerrainKind::Perlin, 9, &[]);
    for (x, y, yaw) in [(1.0, 0.3, 0.0), (2.0, -0.5, 2.0), (-0.5, 1.0, -1.0)] {
        settle_and_check(&t, x, y, yaw);
    }
}
