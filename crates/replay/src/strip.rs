//! The paper's Fig. 16 counterpart: a strip of frames of the robot on its terrain, drawn from the
//! replay's own scene (the exported model's geoms, the recorded body poses, the height field) by
//! the rasteriser in [`crate::raster`], so that it needs no browser.

use std::path::Path;

use hexapod_terrain::Heightmap;

use crate::doc::ReplayRun;
use crate::error::{ReplayError, Result};
use crate::model::{GeomKind, RobotModel};
use crate::raster::{Camera, Canvas, V3};

/// Panel size [px] of the strip (drawn at twice this and averaged down).
pub const PANEL: [usize; 2] = [360, 270];
const BACKGROUND: [u8; 3] = [230, 230, 226];
const GAP: usize = 6;

fn rotate(q: [f64; 4], v: V3) -> V3 {
    // v' = v + 2w(u×v) + 2u×(u×v), q = (w, u)
    let (w, u) = (q[0], [q[1], q[2], q[3]]);
    let t = crate::raster::cross(u, v).map(|x| 2.0 * x);
    let c = crate::raster::cross(u, t);
    [v[0] + w * t[0] + c[0], v[1] + w * t[1] + c[1], v[2] + w * t[2] + c[2]]
}

fn quat_mul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

/// Unit-sphere points on a latitude-longitude grid (`lat` × `lon` quads), as triangles.
fn sphere_tris(lat: usize, lon: usize) -> Vec<[V3; 3]> {
    let p = |i: usize, j: usize| {
        let (th, ph) =
            (std::f64::consts::PI * i as f64 / lat as f64, std::f64::consts::TAU * j as f64 / lon as f64);
        [th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()]
    };
    let mut out = Vec::new();
    for i in 0..lat {
        for j in 0..lon {
            out.push([p(i, j), p(i + 1, j), p(i + 1, j + 1)]);
            out.push([p(i, j), p(i + 1, j + 1), p(i, j + 1)]);
        }
    }
    out
}

/// Triangles of one geom in its own frame.
fn geom_tris(kind: GeomKind, s: [f64; 3]) -> Vec<[V3; 3]> {
    let scaled = |tris: Vec<[V3; 3]>, k: V3, dz: f64| -> Vec<[V3; 3]> {
        tris.into_iter().map(|t| t.map(|p| [p[0] * k[0], p[1] * k[1], p[2] * k[2] + dz])).collect()
    };
    match kind {
        GeomKind::Sphere => scaled(sphere_tris(8, 12), [s[0]; 3], 0.0),
        GeomKind::Ellipsoid => scaled(sphere_tris(8, 12), s, 0.0),
        GeomKind::Box => {
            let c = |i: usize| {
                [[-1.0, 1.0][i & 1] * s[0], [-1.0, 1.0][(i >> 1) & 1] * s[1], [-1.0, 1.0][i >> 2] * s[2]]
            };
            let faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
            faces.iter().flat_map(|f| [[c(f[0]), c(f[1]), c(f[2])], [c(f[0]), c(f[2]), c(f[3])]]).collect()
        }
        GeomKind::Capsule | GeomKind::Cylinder => {
            let (r, h) = (s[0], s[1]);
            let ring = |j: usize, z: f64| {
                let a = std::f64::consts::TAU * j as f64 / 12.0;
                [r * a.cos(), r * a.sin(), z]
            };
            let mut out: Vec<[V3; 3]> = (0..12)
                .flat_map(|j| {
                    [
                        [ring(j, -h), ring(j + 1, -h), ring(j + 1, h)],
                        [ring(j, -h), ring(j + 1, h), ring(j, h)],
                    ]
                })
                .collect();
            if kind == GeomKind::Capsule {
                out.extend(scaled(sphere_tris(6, 12), [r; 3], h));
                out.extend(scaled(sphere_tris(6, 12), [r; 3], -h));
            }
            out
        }
    }
}

fn terrain_colour(z: f64, lo: f64, span: f64) -> [f32; 3] {
    // the page's ramp (js/player.js): dark soil → sand → pale grass with height
    let (a, b, c) = ([0.42, 0.34, 0.26], [0.74, 0.69, 0.56], [0.62, 0.72, 0.52]);
    let u = ((z - lo) / span.max(1e-6)).clamp(0.0, 1.0) as f32;
    let (p, q, w) = if u < 0.5 { (a, b, 2.0 * u) } else { (b, c, 2.0 * u - 1.0) };
    [0, 1, 2].map(|i| p[i] + w * (q[i] - p[i]))
}

fn draw_terrain(cv: &mut Canvas, cam: &Camera, map: &Heightmap, around: V3, half: f64) {
    let range = map.height_range();
    let col =
        |x: f64| ((x - map.x_of_col(0)) / map.dx()).round().clamp(0.0, (map.cols() - 1) as f64) as usize;
    let row =
        |y: f64| ((y - map.y_of_row(0)) / map.dy()).round().clamp(0.0, (map.rows() - 1) as f64) as usize;
    let v = |r: usize, c: usize| [map.x_of_col(c), map.y_of_row(r), map.get(r, c)];
    for r in row(around[1] - half)..row(around[1] + half) {
        for c in col(around[0] - half)..col(around[0] + half) {
            let z = 0.25 * (map.get(r, c) + map.get(r + 1, c) + map.get(r, c + 1) + map.get(r + 1, c + 1));
            let rgb = terrain_colour(z, range.min, range.max - range.min);
            cv.triangle(cam, [v(r, c), v(r, c + 1), v(r + 1, c + 1)], rgb);
            cv.triangle(cam, [v(r, c), v(r + 1, c + 1), v(r + 1, c)], rgb);
        }
    }
}

/// One frame: the robot of `run` at frame `f`, seen from behind-left and above, on its terrain.
pub fn render_frame(model: &RobotModel, run: &ReplayRun, f: usize) -> Vec<u8> {
    let [w, h] = PANEL.map(|v| 2 * v);
    let fr = &run.frames;
    let pose = |b: usize| -> (V3, [f64; 4]) {
        let p = fr.pose(f, b);
        ([p[0], p[1], p[2]].map(f64::from), [p[3], p[4], p[5], p[6]].map(f64::from))
    };
    let (torso, _) = pose(0);
    let (az, el, dist) = (-2.2f64, 0.45f64, 0.95);
    let eye = [
        torso[0] + dist * el.cos() * az.cos(),
        torso[1] + dist * el.cos() * az.sin(),
        torso[2] + dist * el.sin(),
    ];
    let cam = Camera::look_at(eye, torso, 45f64.to_radians(), w, h);
    let mut cv = Canvas::new(w, h, BACKGROUND);
    draw_terrain(&mut cv, &cam, &run.terrain, torso, 1.2);
    for g in &model.geoms {
        let (bp, bq) = pose(g.body);
        let (gp, gq) = (g.pos.map(f64::from), g.quat.map(f64::from));
        let q = quat_mul(bq, gq);
        let o = rotate(bq, gp);
        let origin = [bp[0] + o[0], bp[1] + o[1], bp[2] + o[2]];
        let rgb = [g.rgba[0], g.rgba[1], g.rgba[2]];
        for t in geom_tris(g.kind, g.size.map(f64::from)) {
            let world = t.map(|p| {
                let r = rotate(q, p);
                [origin[0] + r[0], origin[1] + r[1], origin[2] + r[2]]
            });
            cv.triangle(&cam, world, rgb);
        }
    }
    cv.downsample()
}

/// Frame indices of `n` panels spread evenly over the run (first and last included).
pub fn panel_frames(run: &ReplayRun, n: usize) -> Vec<usize> {
    let last = run.frames.len().saturating_sub(1);
    (0..n).map(|k| if n > 1 { k * last / (n - 1) } else { 0 }).collect()
}

/// Write the strip of `n` panels of `run` as a PNG; returns the panel times [s].
pub fn write_strip(model: &RobotModel, run: &ReplayRun, n: usize, path: &Path) -> Result<Vec<f64>> {
    if run.frames.is_empty() || n == 0 {
        return Err(ReplayError::Input(format!("run `{}`: nothing to draw", run.name)));
    }
    let frames = panel_frames(run, n);
    let [pw, ph] = PANEL;
    let w = n * pw + (n - 1) * GAP;
    let mut img = [255u8; 3].repeat(w * ph);
    for (k, f) in frames.iter().enumerate() {
        let panel = render_frame(model, run, *f);
        for y in 0..ph {
            let dst = 3 * (y * w + k * (pw + GAP));
            img[dst..dst + 3 * pw].copy_from_slice(&panel[3 * y * pw..3 * (y + 1) * pw]);
        }
    }
    let file = std::fs::File::create(path).map_err(|e| ReplayError::io("cannot write", path, e))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), w as u32, ph as u32);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let png_err = |e: png::EncodingError| ReplayError::Other(format!("`{}`: {e}", path.display()));
    enc.write_header().and_then(|mut wr| wr.write_image_data(&img)).map_err(png_err)?;
    Ok(frames.iter().map(|f| run.frames.t[*f]).collect())
}
