//! Orientation functions: roll/pitch/yaw from MuJoCo's (w, x, y, z) quaternions.

/// Roll, pitch, yaw [rad] (intrinsic Z-Y-X) of a unit quaternion (w, x, y, z).
pub fn rpy(q: [f64; 4]) -> [f64; 3] {
    let [w, x, y, z] = q;
    let roll = (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y));
    let pitch = (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin();
    let yaw = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
    [roll, pitch, yaw]
}

/// Rotate world vector `v` into the frame of quaternion `q` (i.e. apply q⁻¹).
pub fn world_to_body(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let [w, x, y, z] = q;
    let (qv, vw) = ([-x, -y, -z], w);
    // v' = v + 2·qv × (qv × v + w·v)
    let c1 = cross(qv, v);
    let t = [c1[0] + vw * v[0], c1[1] + vw * v[1], c1[2] + vw * v[2]];
    let c2 = cross(qv, t);
    [v[0] + 2.0 * c2[0], v[1] + 2.0 * c2[1], v[2] + 2.0 * c2[2]]
}

/// Hamilton product a ⊗ b of (w, x, y, z) quaternions.
pub fn quat_mul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

/// The rotation `q` relative to a start heading `yaw0`: R_z(yaw0)⁻¹ ⊗ q.
pub fn relative_to_heading(q: [f64; 4], yaw0: f64) -> [f64; 4] {
    let (s, c) = (0.5 * yaw0).sin_cos();
    quat_mul([c, 0.0, 0.0, -s], q)
}

/// Rotate body vector `v` into the world by quaternion `q`.
pub fn body_to_world(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    world_to_body([q[0], -q[1], -q[2], -q[3]], v)
}

/// Cross product a × b.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// Wrap an angle to (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f64::consts::PI {
        r - t
    } else {
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_of_pure_rotations() {
        let h = 0.3f64;
        let (s, c) = (0.5 * h).sin_cos();
        let r = rpy([c, s, 0.0, 0.0]);
        assert!((r[0] - h).abs() < 1e-12 && r[1].abs() < 1e-12);
        let p = rpy([c, 0.0, s, 0.0]);
        assert!((p[1] - h).abs() < 1e-12 && p[0].abs() < 1e-12);
        let y = rpy([c, 0.0, 0.0, s]);
        assert!((y[2] - h).abs() < 1e-12);
    }

    #[test]
    fn relative_heading_removes_start_yaw() {
        let (s, c) = (0.5f64 * 1.2).sin_cos();
        let r = relative_to_heading([c, 0.0, 0.0, s], 1.2);
        assert!((r[0] - 1.0).abs() < 1e-12 && r[3].abs() < 1e-12);
        let v = body_to_world([c, 0.0, 0.0, s], world_to_body([c, 0.0, 0.0, s], [0.3, -0.2, 0.1]));
        assert!((v[0] - 0.3).abs() < 1e-12 && (v[1] + 0.2).abs() < 1e-12);
    }

    #[test]
    fn world_to_body_undoes_yaw() {
        let (s, c) = (0.25 * std::f64::consts::PI).sin_cos(); // yaw 90°
        let b = world_to_body([c, 0.0, 0.0, s], [0.0, 1.0, 0.0]);
        assert!((b[0] - 1.0).abs() < 1e-12 && b[1].abs() < 1e-12);
    }
}
