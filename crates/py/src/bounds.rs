//! The observation's bounds, slice by slice, for Gymnasium's `Box` space.
//!
//! Only what the env guarantees is bounded: unit quaternion components, the clamped previous
//! action, the gait phase's sine and cosine, and the commanded speed (within its validated range).
//! Velocities and joint offsets have no hard limit (MuJoCo's joint limits are soft), and a
//! slice this table does not know stays unbounded rather than risk a value outside its box.

use hexapod_env::obs::ObsLayout;

/// `(low, high)` of a slice's entries.
fn slice_bounds(name: &str) -> (f32, f32) {
    match name {
        "orientation" | "prev_action" | "gait_phase" => (-1.0, 1.0),
        // v_target: EnvConfig::validate keeps it in [0, 2] m/s.
        "command" => (0.0, 2.0),
        _ => (f32::NEG_INFINITY, f32::INFINITY),
    }
}

/// Per-entry `(low, high)` of an observation with this layout.
pub fn bounds(layout: &ObsLayout) -> (Vec<f32>, Vec<f32>) {
    let (mut lo, mut hi) = (vec![0.0; layout.dim], vec![0.0; layout.dim]);
    for s in &layout.slices {
        let (l, h) = slice_bounds(s.name);
        lo[s.range.clone()].fill(l);
        hi[s.range.clone()].fill(h);
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use hexapod_env::config::ObsConfig;

    #[test]
    fn bounded_slices_get_their_ranges() {
        let cfg = ObsConfig { prev_action: true, command: true, ..Default::default() };
        let layout = ObsLayout::new(&cfg, true, false);
        let (lo, hi) = bounds(&layout);
        let at = |name: &str| layout.get(name).expect("slice").range.start;
        assert_eq!((lo[at("orientation")], hi[at("orientation")]), (-1.0, 1.0));
        assert_eq!((lo[at("command")], hi[at("command")]), (0.0, 2.0));
        assert_eq!(hi[at("joint_vel")], f32::INFINITY);
        assert_eq!(lo.len(), layout.dim);
    }
}
