//! Generators against their parameters: determinism, bounds, and measured hill/pit geometry.

use hexapod_terrain::{
    spec_with_overrides, Heightmap, HillParams, NoiseParams, PitParams, SeedRange, TerrainKind, TerrainSpec,
};

const SEEDS: std::ops::Range<u64> = 0..8;

#[test]
fn same_seed_same_terrain_different_seed_different_terrain() {
    for kind in TerrainKind::ALL {
        let spec = TerrainSpec::default_for(kind);
        let a = spec.generate(11).expect("generates");
        assert_eq!(a, spec.generate(11).expect("generates"), "{kind}: not deterministic");
        let b = spec.generate(12).expect("generates");
        if kind == TerrainKind::Flat {
            assert_eq!(a.heightmap, b.heightmap);
        } else {
            assert_ne!(a.heightmap.heights(), b.heightmap.heights(), "{kind}: seed ignored");
            if !a.obstacles.is_empty() {
                assert_ne!(a.obstacles, b.obstacles, "{kind}: same obstacle");
            }
        }
    }
}

#[test]
fn perlin_stays_within_amplitude_and_slope_limit() {
    for amplitude in [0.01, 0.03, 0.1] {
        let set = format!("noise.amplitude_m={amplitude}");
        let spec = spec_with_overrides(TerrainKind::Perlin, &[set.as_str()]).expect("valid");
        for seed in SEEDS {
            let t = spec.generate(seed).expect("generates");
            let peak = t.heightmap.heights().iter().fold(0.0f64, |m, h| m.max(h.abs()));
            let slope = t.heightmap.max_slope_deg();
            assert!(peak <= amplitude + 1e-12 && peak > 0.3 * amplitude, "seed {seed}: peak {peak}");
            assert!(slope <= 15.0, "seed {seed}, amplitude {amplitude}: slope {slope}");
        }
    }
}

#[test]
fn obstacle_terrains_are_walkable_outside_the_obstacle() {
    for kind in [TerrainKind::Hill, TerrainKind::Pit, TerrainKind::Course] {
        let spec =
            spec_with_overrides(kind, &["base.amplitude_m=0.05", "base.max_slope_deg=12"]).expect("valid");
        for seed in SEEDS {
            let t = spec.generate(seed).expect("generates");
            let stats = t.stats();
            assert!(
                stats.max_walkable_slope_deg <= 12.0,
                "{kind} seed {seed}: {}",
                stats.max_walkable_slope_deg
            );
            assert!(stats.max_slope_deg > 30.0, "{kind} seed {seed}: obstacle too gentle");
            // The spawn stays level and clear.
            assert_eq!(t.heightmap.height_at(0.0, 0.0), 0.0);
            assert!(!t.in_obstacle(0.0, 0.0) && !t.in_obstacle(0.3, 0.0));
        }
    }
}

#[test]
fn obstacles_are_drawn_inside_their_ranges() {
    let hill = HillParams::default();
    let pit = PitParams::default();
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for seed in 0..40 {
        let t = TerrainSpec::Hill(hill.clone()).generate(seed).expect("hill");
        let h = t.hill().expect("has a hill");
        assert!(
            in_range(h.centre_m[0], hill.hill.centre_x_m) && in_range(h.centre_m[1], hill.hill.centre_y_m)
        );
        assert!(
            in_range(h.height_m, hill.hill.height_m)
                && in_range(h.flank_slope_deg, hill.hill.flank_slope_deg)
        );
        assert!(h.height_m >= 0.15 && h.flank_slope_deg >= 30.0, "default must be impassable");
        assert!(h.centre_m[0].hypot(h.centre_m[1]) - h.base_radius_m >= 0.35);
        xs.push(h.centre_m[0]);
        ys.push(h.centre_m[1]);
        let t = TerrainSpec::Pit(pit.clone()).generate(seed).expect("pit");
        let p = t.pit().expect("has a pit");
        assert!(in_range(p.depth_m, pit.pit.depth_m) && in_range(p.rim_radius_m, pit.pit.rim_radius_m));
        assert!(
            p.centre_m[0].hypot(p.centre_m[1]) - p.outer_radius_m() >= 0.35,
            "approach ring clear of spawn"
        );
    }
    let spread =
        |v: &[f64]| v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min);
    assert!(spread(&xs) > 0.3 && spread(&ys) > 0.3, "positions barely vary: {xs:?} {ys:?}");
}

fn in_range(v: f64, r: SeedRange) -> bool {
    v >= r.min && v <= r.max
}

/// Least-squares slope [deg] of `map` along a ray from `centre` in direction `angle`, over distances [d0, d1].
fn ray_slope_deg(map: &Heightmap, centre: [f64; 2], angle: f64, d0: f64, d1: f64) -> f64 {
    let n = 40;
    let pts: Vec<(f64, f64)> = (0..=n)
        .map(|i| {
            let d = d0 + (d1 - d0) * i as f64 / n as f64;
            (d, map.height_at(centre[0] + d * angle.cos(), centre[1] + d * angle.sin()))
        })
        .collect();
    let (md, mh) = pts.iter().fold((0.0, 0.0), |(a, b), (d, h)| (a + d, b + h));
    let (md, mh) = (md / pts.len() as f64, mh / pts.len() as f64);
    let num: f64 = pts.iter().map(|(d, h)| (d - md) * (h - mh)).sum();
    let den: f64 = pts.iter().map(|(d, _)| (d - md) * (d - md)).sum();
    (num / den).abs().atan().to_degrees()
}

/// First distance along a ray (in steps of a tenth of a cell) where `pred(height)` holds.
fn first_distance(map: &Heightmap, centre: [f64; 2], angle: f64, pred: impl Fn(f64) -> bool) -> f64 {
    let step = map.resolution() / 10.0;
    (0..20_000)
        .map(|i| i as f64 * step)
        .find(|d| pred(map.height_at(centre[0] + d * angle.cos(), centre[1] + d * angle.sin())))
        .unwrap_or(f64::NAN)
}

#[test]
fn hill_measures_as_its_parameters() {
    for base_amplitude in [0.0, 0.03] {
        let sets = [
            "hill.height_m=0.2",
            "hill.flank_slope_deg=40",
            "hill.top_radius_m=0.2",
            "hill.centre_x_m=1.23",
            "hill.centre_y_m=0.11",
        ];
        let mut sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        sets.push(format!("base.amplitude_m={base_amplitude}"));
        let t = spec_with_overrides(TerrainKind::Hill, &sets).expect("valid").generate(5).expect("generates");
        let (m, h) = (&t.heightmap, t.hill().expect("hill"));
        let cell = m.resolution();
        let base_r = 0.2 + 0.2 / 40f64.to_radians().tan();
        assert!((h.base_radius_m - base_r).abs() < 1e-12);
        let top = m.heights().iter().cloned().fold(f64::MIN, f64::max);
        assert!((top - 0.2).abs() < 1e-9, "height {top}");
        for k in 0..16 {
            let a = std::f64::consts::TAU * k as f64 / 16.0;
            let slope = ray_slope_deg(m, h.centre_m, a, 0.2 + cell, base_r - cell);
            assert!((slope - 40.0).abs() < 0.5, "ray {k}: flank slope {slope}");
            let top_r = first_distance(m, h.centre_m, a, |z| z < 0.2 - 1e-6);
            assert!((top_r - 0.2).abs() <= cell, "ray {k}: top radius {top_r}");
            if base_amplitude == 0.0 {
                let foot = first_distance(m, h.centre_m, a, |z| z <= 1e-6);
                assert!((foot - base_r).abs() <= cell, "ray {k}: base radius {foot}");
            }
        }
        // On the footprint the surface is the exact profile, base noise or not.
        for r in 0..m.rows() {
            for c in 0..m.cols() {
                let (x, y) = (m.x_of_col(c), m.y_of_row(r));
                if h.contains(x, y) {
                    assert!((m.get(r, c) - h.profile(x, y)).abs() < 1e-12);
                }
            }
        }
        assert!(t.on_hill(h.centre_m[0], h.centre_m[1], 0.19));
        assert!(t.on_hill(h.centre_m[0] + base_r - 0.01, h.centre_m[1], 0.0));
        assert!(!t.on_hill(h.centre_m[0] + 0.3, h.centre_m[1], 0.15), "0.3 m out the hill is below 0.15 m");
        assert!(!t.inside_pit(h.centre_m[0], h.centre_m[1]));
    }
}

/// A pit 0.2 m deep, rim radius 0.4 m, 60° walls, centred at `centre`, on flat ground.
fn fixed_pit(centre: [f64; 2]) -> PitParams {
    let base = NoiseParams { amplitude_m: 0.0, ..NoiseParams::default() };
    let mut p = PitParams { base, ..PitParams::default() };
    p.pit.depth_m = SeedRange::fixed(0.2);
    p.pit.rim_radius_m = SeedRange::fixed(0.4);
    p.pit.wall_slope_deg = SeedRange::fixed(60.0);
    p.pit.centre_x_m = SeedRange::fixed(centre[0]);
    p.pit.centre_y_m = SeedRange::fixed(centre[1]);
    p
}

#[test]
fn pit_measures_as_its_parameters() {
    let mut p = fixed_pit([1.17, -0.13]);
    p.pit.approach_width_m = 0.0;
    let t = TerrainSpec::Pit(p).generate(9).expect("generates");
    let (m, pit) = (&t.heightmap, t.pit().expect("pit"));
    let cell = m.resolution();
    let bottom_r = 0.4 - 0.2 / 60f64.to_radians().tan();
    assert!((pit.bottom_radius_m - bottom_r).abs() < 1e-12);
    let low = m.heights().iter().cloned().fold(f64::MAX, f64::min);
    assert!((low + 0.2).abs() < 1e-9, "depth {low}");
    for k in 0..16 {
        let a = std::f64::consts::TAU * k as f64 / 16.0;
        let slope = ray_slope_deg(m, pit.centre_m, a, bottom_r + cell, 0.4 - cell);
        assert!((slope - 60.0).abs() < 0.5, "ray {k}: wall slope {slope}");
    }
    // Rim radius from the vertices: the farthest depressed vertex and the nearest undisturbed one.
    let (mut inner, mut outer) = (0.0f64, f64::MAX);
    for r in 0..m.rows() {
        for c in 0..m.cols() {
            let d = pit.distance(m.x_of_col(c), m.y_of_row(r));
            if m.get(r, c) < -1e-9 {
                inner = inner.max(d);
            } else {
                outer = outer.min(d);
            }
        }
    }
    assert!(inner < 0.4 && inner >= 0.4 - cell, "farthest depressed vertex at {inner}");
    assert!(outer >= 0.4 && outer <= 0.4 + cell, "nearest level vertex at {outer}");
    assert!(t.inside_pit(pit.centre_m[0], pit.centre_m[1]));
    assert!(t.inside_pit(pit.centre_m[0] + 0.39, pit.centre_m[1]));
    assert!(!t.inside_pit(pit.centre_m[0] + 0.41, pit.centre_m[1]));
    for v in pit.rim_polygon(32) {
        assert!(((v[0] - pit.centre_m[0]).hypot(v[1] - pit.centre_m[1]) - 0.4).abs() < 1e-12);
    }
}

#[test]
fn pit_approach_ring_slopes_down_to_the_rim() {
    let p = fixed_pit([1.3, 0.1]);
    let t = TerrainSpec::Pit(p.clone()).generate(4).expect("generates");
    let (m, pit) = (&t.heightmap, t.pit().expect("pit"));
    let (w, s) = (p.pit.approach_width_m, p.pit.approach_slope_deg);
    assert!(w > 0.0 && s > 0.0, "the default pit is a valley");
    let drop = w * s.to_radians().tan();
    assert!((pit.rim_drop_m() - drop).abs() < 1e-12);
    let cell = m.resolution();
    for k in 0..8 {
        let a = std::f64::consts::TAU * k as f64 / 8.0;
        let slope = ray_slope_deg(m, pit.centre_m, a, 0.4 + cell, 0.4 + w - cell);
        assert!((slope - s).abs() < 0.5, "ray {k}: approach slope {slope}");
    }
    let low = m.heights().iter().cloned().fold(f64::MAX, f64::min);
    assert!((low + drop + 0.2).abs() < 1e-9, "bottom {low}");
    let at = |d: f64| m.height_at(pit.centre_m[0] + d, pit.centre_m[1]);
    assert!(at(0.4 + w + 2.0 * cell).abs() < 1e-9, "level beyond the ring");
    assert!(!t.inside_pit(pit.centre_m[0] + 0.41, pit.centre_m[1]), "the ring is outside the pit");
}

#[test]
fn impossible_obstacle_ranges_are_rejected_by_name() {
    let cases: [(TerrainKind, &str, &str); 6] = [
        (TerrainKind::Pit, "grid.x_max_m=1.5", "pit.centre_x_m"),
        (TerrainKind::Hill, "hill.flank_slope_deg=[2, 40]", "hill.flank_slope_deg"),
        (TerrainKind::Hill, "hill.centre_x_m=0.2", "hill.centre_x_m"),
        (TerrainKind::Hill, "hill.centre_y_m=1.9", "hill.centre_y_m"),
        (TerrainKind::Pit, "pit.wall_slope_deg=20", "pit.depth_m"),
        (TerrainKind::Pit, "grid.half_width_m=0.3", "pit.centre_y_m"),
    ];
    for (kind, set, field) in cases {
        let e = spec_with_overrides(kind, &[set]).expect_err(set);
        assert!(e.to_string().contains(field), "{set}: {e}");
    }
}
