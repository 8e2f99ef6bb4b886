//! A small z-buffered triangle rasteriser: enough to draw the replay's scene (terrain and robot
//! geoms) into an RGB image without a browser, for the report's strip of frames.

/// A 3-vector [m].
pub type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// Cross product.
pub fn cross(a: V3, b: V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
/// Unit vector along `a` (`a` itself when it is zero).
pub fn normalise(a: V3) -> V3 {
    let n = dot(a, a).sqrt();
    if n > 0.0 {
        a.map(|v| v / n)
    } else {
        a
    }
}

/// A pinhole camera looking from `eye` at `target`, world z up.
#[derive(Debug, Clone, Copy)]
pub struct Camera {
    eye: V3,
    right: V3,
    up: V3,
    fwd: V3,
    focal: f64,
    cx: f64,
    cy: f64,
}

impl Camera {
    /// Camera at `eye` looking at `target`, vertical field of view `fov` [rad], for a `w`×`h` image.
    pub fn look_at(eye: V3, target: V3, fov: f64, w: usize, h: usize) -> Self {
        let fwd = normalise(sub(target, eye));
        let right = normalise(cross(fwd, [0.0, 0.0, 1.0]));
        let up = cross(right, fwd);
        let focal = 0.5 * h as f64 / (0.5 * fov).tan();
        Self { eye, right, up, fwd, focal, cx: 0.5 * w as f64, cy: 0.5 * h as f64 }
    }

    /// Pixel (x, y) and depth [m] of `p`; `None` behind the near plane (1 cm).
    pub fn project(&self, p: V3) -> Option<[f64; 3]> {
        let d = sub(p, self.eye);
        let z = dot(d, self.fwd);
        (z > 0.01).then(|| {
            [self.cx + self.focal * dot(d, self.right) / z, self.cy - self.focal * dot(d, self.up) / z, z]
        })
    }
}

/// An RGB image with a depth buffer.
pub struct Canvas {
    /// Width [px].
    pub w: usize,
    /// Height [px].
    pub h: usize,
    /// Row-major RGB.
    pub rgb: Vec<u8>,
    depth: Vec<f64>,
}

/// Direction towards the light (world), as in the page: from above, behind and to the right.
const LIGHT: V3 = [-0.29, -0.48, 0.83];

impl Canvas {
    /// A canvas filled with `bg`.
    pub fn new(w: usize, h: usize, bg: [u8; 3]) -> Self {
        Self { w, h, rgb: bg.repeat(w * h), depth: vec![f64::INFINITY; w * h] }
    }

    /// Fill the triangle `tri` (world) with `rgb` in [0, 1], shaded by its facing to the light.
    pub fn triangle(&mut self, cam: &Camera, tri: [V3; 3], rgb: [f32; 3]) {
        let n = normalise(cross(sub(tri[1], tri[0]), sub(tri[2], tri[0])));
        let shade = 0.55 + 0.45 * dot(n, LIGHT).abs();
        let colour = rgb.map(|c| (f64::from(c) * shade * 255.0).round().clamp(0.0, 255.0) as u8);
        let (Some(a), Some(b), Some(c)) = (cam.project(tri[0]), cam.project(tri[1]), cam.project(tri[2]))
        else {
            return;
        };
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if area.abs() < 1e-12 {
            return;
        }
        let x0 = a[0].min(b[0]).min(c[0]).floor().max(0.0) as usize;
        let x1 = (a[0].max(b[0]).max(c[0]).ceil() as usize).min(self.w.saturating_sub(1));
        let y0 = a[1].min(b[1]).min(c[1]).floor().max(0.0) as usize;
        let y1 = (a[1].max(b[1]).max(c[1]).ceil() as usize).min(self.h.saturating_sub(1));
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                let w0 = ((b[0] - px) * (c[1] - py) - (b[1] - py) * (c[0] - px)) / area;
                let w1 = ((c[0] - px) * (a[1] - py) - (c[1] - py) * (a[0] - px)) / area;
                let w2 = 1.0 - w0 - w1;
                if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                    continue;
                }
                // depth interpolated as 1/z, which is linear in screen space
                let z = 1.0 / (w0 / a[2] + w1 / b[2] + w2 / c[2]);
                let i = y * self.w + x;
                if z < self.depth[i] {
                    self.depth[i] = z;
                    self.rgb[3 * i..3 * i + 3].copy_from_slice(&colour);
                }
            }
        }
    }

    /// Halve the size by averaging 2×2 blocks (antialiasing).
    pub fn downsample(&self) -> Vec<u8> {
        let (w, h) = (self.w / 2, self.h / 2);
        let mut out = vec![0u8; w * h * 3];
        for y in 0..h {
            for x in 0..w {
                for ch in 0..3 {
                    let at = |dx: usize, dy: usize| {
                        u32::from(self.rgb[3 * ((2 * y + dy) * self.w + 2 * x + dx) + ch])
                    };
                    out[3 * (y * w + x) + ch] = ((at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1) + 2) / 4) as u8;
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearer_triangle_wins_and_projection_centres_the_target() {
        let cam = Camera::look_at([0.0, -2.0, 0.0], [0.0, 0.0, 0.0], 1.0, 64, 64);
        let c = cam.project([0.0, 0.0, 0.0]).expect("in front");
        assert!((c[0] - 32.0).abs() < 1e-9 && (c[1] - 32.0).abs() < 1e-9 && (c[2] - 2.0).abs() < 1e-9);
        let mut cv = Canvas::new(64, 64, [0, 0, 0]);
        let tri = |y: f64| [[-1.0, y, -1.0], [1.0, y, -1.0], [0.0, y, 1.0]];
        cv.triangle(&cam, tri(0.5), [1.0, 0.0, 0.0]); // farther, red
        cv.triangle(&cam, tri(0.0), [0.0, 1.0, 0.0]); // nearer, green
        cv.triangle(&cam, tri(0.8), [0.0, 0.0, 1.0]); // farthest, drawn last, hidden
        let i = 3 * (32 * 64 + 32);
        assert_eq!(cv.rgb[i], 0);
        assert!(cv.rgb[i + 1] > 100 && cv.rgb[i + 2] == 0, "{:?}", &cv.rgb[i..i + 3]);
    }
}
