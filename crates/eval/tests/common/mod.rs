//! Synthetic traces with known answers, shared by the integration tests.
#![allow(dead_code)]

use hexapod_eval::{Trace, TraceRow};

/// Foot offsets from the torso in the body frame [m]: front, middle, rear on each side.
pub const FEET: [[f64; 2]; 6] =
    [[0.16, 0.15], [0.0, 0.19], [-0.16, 0.15], [0.16, -0.15], [0.0, -0.19], [-0.16, -0.15]];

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

/// A walking-like episode: speed ramps up in 0.4 s with a 4 Hz gait ripple, roll/pitch oscillate, the path bends
/// sideways by `bend(x)` [m] (to go around an obstacle).
pub fn walking(secs: f64, phase: f64, terrain: impl Fn(f64, f64) -> f64, bend: impl Fn(f64) -> f64) -> Trace {
    let dt = 0.02;
    let n = (secs / dt).round() as usize + 1;
    let w = 2.0 * std::f64::consts::PI * 4.0;
    trace_from(dt, n, 0.0, |t| {
        let v = 0.4 * (t / (0.3 + phase)).min(1.0) + 0.03 * (w * t + phase * 9.0).sin();
        let x = 0.4 * (t - 0.2).max(0.0);
        let y = bend(x) + 0.01 * (0.5 * w * t).sin();
        let g = terrain(x, y);
        let a = 1.0 + phase;
        [
            x,
            y,
            g + 0.12 + 0.003 * (w * t).sin(),
            0.03 * a * (0.5 * w * t + phase * 5.0).sin(),
            0.025 * a * (w * t + phase * 3.0).cos(),
            v,
            g,
        ]
    })
}

/// Rough ground: a few sines, ±3 cm.
pub fn rough(x: f64, y: f64) -> f64 {
    0.015 * (3.1 * x).sin() * (2.3 * y).cos() + 0.01 * (7.0 * x + 1.0).sin() + 0.005 * (11.0 * y).sin()
}

/// Heights of `f` on a grid over x ∈ [−1, 5], y ∈ [−2, 2] at 5 cm.
pub fn grid_of(f: impl Fn(f64, f64) -> f64) -> hexapod_eval::figures::HeightGrid {
    let (rows, cols) = (81, 121);
    let z = (0..rows)
        .flat_map(|i| {
            let y = -2.0 + 4.0 * i as f64 / (rows - 1) as f64;
            (0..cols).map(move |j| (-1.0 + 6.0 * j as f64 / (cols - 1) as f64, y))
        })
        .map(|(x, y)| f(x, y))
        .collect();
    hexapod_eval::figures::HeightGrid { rows, cols, half_x: 3.0, half_y: 2.0, centre: [2.0, 0.0], z }
}
