//! The privileged observation: what the simulator knows and the robot does not. Read only by
//! the critic (asymmetric actor–critic, as in DreamWaQ) — never by a shipped actor, whose input
//! slices the policy file lists (`actor_inputs`).
//!
//! | slice | width | content | units |
//! |---|---|---|---|
//! | `contacts` | 6 | 1 where a foot's sole is within 5 mm of the ground under it, else 0 | – |
//! | `terrain_scan` | 15 | ground height at a 5 × 3 grid in the body's heading frame (x ∈ {−0.1, 0.05, 0.2, 0.35, 0.5} m, y ∈ {−0.2, 0, 0.2} m) minus the ground under the torso, clipped to ±0.3 m | m |
//! | `obstacle` | 4 | the nearest obstacle: kind (−1 pit, +1 hill, 0 none), distance from the torso to its footprint's edge (clipped to [−1, 3] m), sin and cos of its bearing from the body's heading | –, m, – |

use hexapod_terrain::{Obstacle, Terrain};

/// Width of the `contacts` slice.
pub const CONTACTS: usize = 6;
/// Width of the `terrain_scan` slice.
pub const SCAN: usize = 15;
/// Width of the `obstacle` slice.
pub const OBSTACLE: usize = 4;
/// Total width of the privileged slices.
pub const PRIVILEGED_DIM: usize = CONTACTS + SCAN + OBSTACLE;

const SCAN_X: [f64; 5] = [-0.1, 0.05, 0.2, 0.35, 0.5];
const SCAN_Y: [f64; 3] = [-0.2, 0.0, 0.2];
/// A sole this close to the ground counts as touching it [m].
const CONTACT_GAP: f64 = 0.005;

/// The state the privileged slices are computed from.
#[derive(Debug, Clone, Copy)]
pub struct BodyState {
    /// Torso world position [m].
    pub pos: [f64; 3],
    /// Torso yaw [rad].
    pub yaw: f64,
    /// World position of each foot's sole (lowest point) [m].
    pub soles: [[f64; 3]; 6],
}

/// Write the privileged slices of `s` on `terrain` into `out` (`PRIVILEGED_DIM` wide); with
/// `reach` (m), only what lies within it ahead of the torso (`ObsConfig::privileged_reach_m`).
pub fn write_privileged(terrain: &Terrain, s: &BodyState, reach: Option<f64>, out: &mut [f64]) {
    let hm = &terrain.heightmap;
    for (o, p) in out[..CONTACTS].iter_mut().zip(&s.soles) {
        *o = f64::from(u8::from(p[2] - hm.height_at_mujoco(p[0], p[1]) < CONTACT_GAP));
    }
    let ground = hm.height_at_mujoco(s.pos[0], s.pos[1]);
    let (sn, cs) = s.yaw.sin_cos();
    let mut k = CONTACTS;
    for x in SCAN_X {
        for y in SCAN_Y {
            let (wx, wy) = (s.pos[0] + cs * x - sn * y, s.pos[1] + sn * x + cs * y);
            let seen = reach.is_none_or(|r| x <= r);
            out[k] = if seen { (hm.height_at_mujoco(wx, wy) - ground).clamp(-0.3, 0.3) } else { 0.0 };
            k += 1;
        }
    }
    let ob = match reach {
        Some(r) if footprint_distance(terrain, s) > r => [0.0; OBSTACLE],
        _ => obstacle_features(terrain, s),
    };
    out[k..k + OBSTACLE].copy_from_slice(&ob);
}

/// Distance from the torso to the nearest obstacle's footprint (a pit's approach ring
/// included) [m]; infinite without one.
fn footprint_distance(terrain: &Terrain, s: &BodyState) -> f64 {
    let d = |o: &Obstacle| {
        let c = o.centre_m();
        (c[0] - s.pos[0]).hypot(c[1] - s.pos[1]) - o.footprint_radius_m()
    };
    terrain.obstacles.iter().map(d).fold(f64::INFINITY, f64::min)
}

/// Kind, edge distance and bearing (sin, cos) of the nearest obstacle; zeros without one.
fn obstacle_features(terrain: &Terrain, s: &BodyState) -> [f64; OBSTACLE] {
    // A pit's edge is its rim (the approach ring is walkable), a hill's its base.
    let shape = |o: &Obstacle| match o {
        Obstacle::Pit(p) => (-1.0, p.centre_m, p.rim_radius_m),
        Obstacle::Hill(h) => (1.0, h.centre_m, h.base_radius_m),
    };
    let edge = |o: &Obstacle| {
        let (_, c, r) = shape(o);
        (c[0] - s.pos[0]).hypot(c[1] - s.pos[1]) - r
    };
    let nearest = terrain.obstacles.iter().min_by(|a, b| edge(a).total_cmp(&edge(b)));
    let Some(o) = nearest else { return [0.0; OBSTACLE] };
    let (kind, centre, radius) = shape(o);
    let (dx, dy) = (centre[0] - s.pos[0], centre[1] - s.pos[1]);
    let bearing = dy.atan2(dx) - s.yaw;
    [kind, (dx.hypot(dy) - radius).clamp(-1.0, 3.0), bearing.sin(), bearing.cos()]
}

#[cfg(test)]
mod tests {
    use super::*;
    use hexapod_terrain::{TerrainKind, TerrainSpec};

    fn state_at(x: f64, y: f64, z: f64, yaw: f64) -> BodyState {
        BodyState { pos: [x, y, z], yaw, soles: [[x, y, z]; 6] }
    }

    #[test]
    fn flat_ground_scans_zero_and_feet_on_it_touch() {
        let t = TerrainSpec::default_for(TerrainKind::Flat).generate(0).expect("flat");
        let mut out = [9.0; PRIVILEGED_DIM];
        let mut s = state_at(0.0, 0.0, 0.1, 0.3);
        s.soles = [[0.1, 0.0, 0.001]; 6];
        s.soles[2][2] = 0.05;
        write_privileged(&t, &s, None, &mut out);
        assert_eq!(&out[..CONTACTS], &[1.0, 1.0, 0.0, 1.0, 1.0, 1.0]);
        assert!(out[CONTACTS..CONTACTS + SCAN].iter().all(|h| h.abs() < 1e-9));
        assert_eq!(&out[CONTACTS + SCAN..], &[0.0; OBSTACLE]);
    }

    #[test]
    fn pit_ahead_is_seen_in_the_scan_and_the_obstacle_slice() {
        let t = TerrainSpec::default_for(TerrainKind::Pit).generate(3).expect("pit");
        let p = t.pit().expect("a pit terrain has a pit");
        // Stand 0.3 m before the rim, facing the centre.
        let (cx, cy) = (p.centre_m[0], p.centre_m[1]);
        let d = p.rim_radius_m + 0.3;
        let z = t.heightmap.height_at_mujoco(cx - d, cy) + 0.1;
        let mut out = [0.0; PRIVILEGED_DIM];
        write_privileged(&t, &state_at(cx - d, cy, z, 0.0), None, &mut out);
        let ob = &out[CONTACTS + SCAN..];
        assert_eq!(ob[0], -1.0);
        assert!((ob[1] - 0.3).abs() < 1e-9, "edge distance {}", ob[1]);
        assert!(ob[2].abs() < 1e-9 && (ob[3] - 1.0).abs() < 1e-9, "dead ahead");
        // The farthest scan row (0.5 m ahead, centre column) lies over the pit.
        let far_centre = out[CONTACTS + 4 * 3 + 1];
        assert!(far_centre < -0.05, "scan over the pit: {far_centre}");
    }

    /// With a reach of 0.2 m: 0.3 m before the rim (0.05 m outside the 0.25-m approach ring)
    /// the pit is seen; 0.6 m farther back it is not, and scan rows beyond 0.2 m read 0.
    #[test]
    fn a_reach_hides_what_lies_beyond_it() {
        let t = TerrainSpec::default_for(TerrainKind::Pit).generate(3).expect("pit");
        let p = t.pit().expect("a pit terrain has a pit");
        let (cx, cy) = (p.centre_m[0], p.centre_m[1]);
        let at = |d: f64| {
            let z = t.heightmap.height_at_mujoco(cx - d, cy) + 0.1;
            let mut out = [0.0; PRIVILEGED_DIM];
            write_privileged(&t, &state_at(cx - d, cy, z, 0.0), Some(0.2), &mut out);
            out
        };
        let near = at(p.rim_radius_m + 0.3);
        assert_eq!(near[CONTACTS + SCAN], -1.0, "seen from 0.05 m outside the ring");
        assert!(
            near[CONTACTS + 3 * 3..CONTACTS + SCAN].iter().all(|&h| h == 0.0),
            "rows at 0.35, 0.5 m hidden"
        );
        let far = at(p.rim_radius_m + 0.9);
        assert_eq!(&far[CONTACTS + SCAN..], &[0.0; OBSTACLE]);
    }
}
