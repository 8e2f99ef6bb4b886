//! Synthetic traces with known answers, shared by the integration tests.
#![allow(dead_code)]

use hexapod_eval::{Trace, TraceRow};

/// Foot offsets from the torso in the body frame [m]: front, middle, rear on each side.
pub const FEET: [[f64; 2]; 6] = [[0.16, 0.15], [0.0, 0.19], [-0.16, 0.15], [0.16, -0.15], [0.0, -0.19], [-0.16, -0.15]];

/// A trace of `n` steps whose row i is built by `f(t)` = (x, y, z, roll, pitch, speed, ground_z).
pub fn trace_from(dt: f64, n: usize, yaw: f64, f: impl Fn(f64) -> [f64; 7]) -> Trace {
    let (s, c) = yaw.sin_cos();
    let rows = (0..n)
        .map(|i| {
            let t = i as f64 * dt;
            let [x, y, z, roll, pitch, speed, ground_z] = f(t);
            let feet_xy = FEET.map(|[fx, fy]| [x + c * fx - s * fy, y + s * fx + c * fy]);
            TraceRow {
                t,
                pos: [x, y, z],
                rpy: [roll, pitch, yaw],
                speed,
                vert_acc: 0.0,
                feet_xy,
                ground_z,
                joints: [0.0; 18],
            }
        })
        .collect();
    Trace { dt, v_target: 0.4, start_yaw: yaw, rows, fell: false }
}

/// Straight line from (x0, y0) at constant `v` along `yaw`, torso 0.12 m above flat ground, for `secs` seconds.
pub fn straight(v: f64, yaw: f64, x0: f64, y0: f64, secs: f64) -> Trace {
    let dt = 0.02;
    let n = (secs / dt).round() as usize + 1;
    trace_from(dt, n, yaw, |t| [x0 + v * t * yaw.cos(), y0 + v * t * yaw.sin(), 0.12, 0.0, 0.0, v, 0.0])
}
