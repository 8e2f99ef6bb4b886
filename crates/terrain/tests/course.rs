//! The course generator against its parameters: determinism, count and spacing, the clear spawn, ground truth
//! that agrees with the heights, and validation errors that name the field.

use hexapod_terrain::{
    spec_with_overrides, CourseParams, Obstacle, SeedRange, Terrain, TerrainKind, TerrainSpec,
};

const SEEDS: std::ops::Range<u64> = 0..200;

fn course(seed: u64) -> Terrain {
    TerrainSpec::default_for(TerrainKind::Course).generate(seed).expect("the default course generates")
}

fn in_range(v: f64, r: SeedRange) -> bool {
    v >= r.min - 1e-12 && v <= r.max + 1e-12
}

#[test]
fn same_seed_same_course_other_seed_other_course() {
    let a = course(7);
    assert_eq!(a, course(7), "not deterministic");
    let b = course(8);
    assert_ne!(a.heightmap.heights(), b.heightmap.heights(), "seed ignored by the heights");
    assert_ne!(a.obstacles, b.obstacles, "seed ignored by the layout");
}

#[test]
fn count_kinds_and_spacing_stay_in_their_ranges() {
    let p = CourseParams::default();
    let c = &p.course;
    let (mut counts, mut pits, mut hills) = ([0usize; 4], 0, 0);
    for seed in SEEDS {
        let obstacles = course(seed).obstacles;
        let n = obstacles.len() as u32;
        assert!((c.min_count..=c.max_count).contains(&n), "seed {seed}: {n} obstacles");
        counts[n as usize] += 1;
        let first = &obstacles[0];
        let edge = first.centre_m()[0] - first.footprint_radius_m();
        assert!(in_range(edge, c.first_edge_m), "seed {seed}: first edge at {edge}");
        for o in &obstacles {
            let [_, y] = o.centre_m();
            assert!(in_range(y, c.lateral_m), "seed {seed}: lateral {y}");
            // A straight walk from the spawn along y = 0 crosses the footprint.
            assert!(y.abs() <= o.footprint_radius_m(), "seed {seed}: a straight walk misses {o:?}");
            match o {
                Obstacle::Pit(pit) => {
                    pits += 1;
                    assert!(
                        in_range(pit.depth_m, p.pit.depth_m)
                            && in_range(pit.rim_radius_m, p.pit.rim_radius_m)
                    );
                    assert!(pit.depth_m >= 0.15, "seed {seed}: pit too shallow to trap the robot");
                }
                Obstacle::Hill(hill) => {
                    hills += 1;
                    assert!(in_range(hill.height_m, p.hill.height_m));
                    assert!(
                        hill.height_m >= 0.15 && hill.flank_slope_deg >= 30.0,
                        "seed {seed}: passable hill"
                    );
                }
            }
        }
        for pair in obstacles.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            let (ra, rb) = (a.footprint_radius_m(), b.footprint_radius_m());
            let along_gap = (b.centre_m()[0] - rb) - (a.centre_m()[0] + ra);
            assert!(in_range(along_gap, c.gap_m), "seed {seed}: gap {along_gap} along x");
            let [ax, ay] = a.centre_m();
            let [bx, by] = b.centre_m();
            let clearance = (bx - ax).hypot(by - ay) - ra - rb;
            assert!(clearance >= c.gap_m.min - 1e-12, "seed {seed}: footprints {clearance} m apart");
        }
    }
    assert!(counts[2] > 40 && counts[3] > 40, "both counts are drawn: {counts:?}");
    assert!(pits > 100 && hills > 100, "both kinds are drawn: {pits} pits, {hills} hills");
}

#[test]
fn the_spawn_stays_level_and_clear() {
    let p = CourseParams::default();
    for seed in SEEDS.take(40) {
        let t = course(seed);
        assert_eq!(t.heightmap.height_at(0.0, 0.0), 0.0, "seed {seed}");
        for o in &t.obstacles {
            let [x, y] = o.centre_m();
            let clear = x.hypot(y) - o.footprint_radius_m();
            assert!(clear >= p.course.spawn_clear_m, "seed {seed}: footprint {clear} m from the spawn");
        }
        assert!(!t.in_obstacle(0.0, 0.0) && !t.in_obstacle(0.3, 0.0), "seed {seed}");
    }
}

#[test]
fn ground_truth_agrees_with_the_heights() {
    // The base noise peaks at 0.02 m and fades to 0 over every footprint, so a vertex more than 0.05 m below or
    // above the datum must lie on some pit or some hill, and inside each rim / on each base the profile rules.
    for seed in SEEDS.take(30) {
        let t = course(seed);
        let m = &t.heightmap;
        assert!(t.pit().is_some() || t.hill().is_some());
        for r in 0..m.rows() {
            let y = m.y_of_row(r);
            for c in 0..m.cols() {
                let (x, h) = (m.x_of_col(c), m.get(r, c));
                for pit in t.pits() {
                    if pit.contains(x, y) {
                        assert!(h <= -pit.rim_drop_m() + 1e-12, "seed {seed}: ({x}, {y}) in a pit at {h}");
                        assert!(t.inside_pit(x, y));
                    }
                }
                for hill in t.hills() {
                    if hill.contains(x, y) {
                        assert!(h > 0.0, "seed {seed}: ({x}, {y}) on a hill at {h}");
                    }
                }
                if h < -0.05 {
                    assert!(t.in_obstacle(x, y), "seed {seed}: ({x}, {y}) at {h} is on no pit");
                    assert!(t.pits().any(|p| p.distance(x, y) < p.outer_radius_m()), "seed {seed}");
                }
                if h > 0.05 {
                    assert!(t.on_hill(x, y, 0.0), "seed {seed}: ({x}, {y}) at {h} is on no hill");
                }
            }
        }
        // The deepest point of each pit is its bottom, the highest of each hill its top.
        for pit in t.pits() {
            let bottom = m.height_at(pit.centre_m[0], pit.centre_m[1]);
            assert!((bottom + pit.rim_drop_m() + pit.depth_m).abs() < 1e-9, "seed {seed}: bottom {bottom}");
        }
        for hill in t.hills() {
            let top = m.height_at(hill.centre_m[0], hill.centre_m[1]);
            assert!((top - hill.height_m).abs() < 1e-9, "seed {seed}: top {top}");
        }
    }
}

#[test]
fn inside_pit_holds_for_every_pit_of_a_course() {
    let t = (0..50).map(course).find(|t| t.pits().count() >= 2).expect("some course has two pits");
    for pit in t.pits() {
        assert!(t.inside_pit(pit.centre_m[0], pit.centre_m[1]));
        assert!(!t.inside_pit(pit.centre_m[0] + pit.rim_radius_m + 0.01, pit.centre_m[1]));
    }
}

#[test]
fn bad_course_parameters_are_rejected_by_name() {
    let cases = [
        ("course.max_count=1", "course.max_count"),
        ("course.min_count=0", "course.min_count"),
        ("course.max_count=7", "course.max_count"),
        ("course.lateral_m=[-0.9, 0.9]", "course.lateral_m"),
        ("course.first_edge_m=0.1", "course.first_edge_m"),
        ("course.gap_m=[0.1, 0.5]", "course.gap_m"),
        ("course.pit_probability=1.5", "course.pit_probability"),
        ("grid.x_max_m=4", "grid.x_max_m"),
        ("grid.half_width_m=0.5", "grid.half_width_m"),
        ("pit.wall_slope_deg=20", "pit.depth_m"),
        ("hill.height_m=2", "hill.height_m"),
    ];
    for (set, field) in cases {
        let e = spec_with_overrides(TerrainKind::Course, &[set]).expect_err(set);
        assert!(e.to_string().contains(&format!("`{field}`")), "{set}: {e}");
    }
    let typo = "kind = \"course\"\n[course]\nmax_obstacles = 3\n";
    let e = toml::from_str::<TerrainSpec>(typo).expect_err("unknown field");
    assert!(e.to_string().contains("max_obstacles"), "{e}");
    let ok = "kind = \"course\"\n[course]\nmin_count = 3\n[pit]\napproach_width_m = 0.1\n";
    let spec: TerrainSpec = toml::from_str(ok).expect("a partial table takes the defaults");
    spec.validate().expect("valid");
    assert!(spec.generate(1).expect("generates").obstacles.len() == 3);
}

#[test]
fn every_kind_can_share_the_course_map() {
    let grid = TerrainSpec::default_for(TerrainKind::Course).grid().clone();
    for kind in TerrainKind::ALL {
        let spec = TerrainSpec::default_for(kind).with_grid(&grid);
        assert_eq!(spec.kind(), kind);
        let t = spec.generate(4).expect("generates on the course map");
        assert_eq!((t.heightmap.rows(), t.heightmap.cols()), grid.dims(), "{kind}");
    }
}
