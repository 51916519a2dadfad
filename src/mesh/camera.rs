//! The camera: an orbit around the mesh's bounding sphere, a perspective projection and the
//! viewport. Camera space is right-handed (x right, y up, the viewer looking down -z); the
//! spans' normals are given in it, so lights fixed to the camera see the same scene at any view.

use crate::reference::vec3::{cross, dot, norm, normalize, sub};
use crate::reference::V3;

/// Vertical field of view (of the shorter image side), degrees.
pub const FOV_DEG: f64 = 35.0;
/// The near plane, as a fraction of the bounding radius (triangles reaching nearer are dropped
/// and counted, not clipped).
const NEAR_FRACTION: f64 = 1e-3;

/// Where the camera is, relative to the mesh (`--view AZ,EL[,DIST]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Degrees around the vertical axis, 0 = looking from +z.
    pub azimuth_deg: f64,
    /// Degrees above the horizontal, in (-90, 90).
    pub elevation_deg: f64,
    /// Distance from the mesh centre in bounding radii; `None`: the mesh just fills the frame.
    pub distance: Option<f64>,
}

impl Default for View {
    fn default() -> Self {
        View {
            azimuth_deg: 20.0,
            elevation_deg: 20.0,
            distance: None,
        }
    }
}

/// A screen-space vertex: pixel coordinates (y down, pixel centres at +0.5) and 1/depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenVertex {
    pub x: f64,
    pub y: f64,
    pub inv_depth: f64,
}

#[derive(Clone, Copy, Debug)]
pub struct Camera {
    pub eye: V3,
    right: V3,
    up: V3,
    back: V3,
    /// Pixels per unit of x/depth.
    focal_px: f64,
    near: f64,
    pub width: u32,
    pub height: u32,
}

impl Camera {
    /// A camera on `view` looking at the centre of `points`' bounding box, for a
    /// `width`×`height` image. With no distance given it backs off just far enough that every
    /// point falls inside the frame with a small margin.
    pub fn fit(points: &[V3], view: &View, width: u32, height: u32) -> Camera {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in points {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let centre = if points.is_empty() {
            [0.0; 3]
        } else {
            [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]))
        };
        let radius = points
            .iter()
            .map(|&p| norm(sub(p, centre)))
            .fold(0.0, f64::max);
        let radius = if radius > 0.0 { radius } else { 1.0 };
        let half_fov = (FOV_DEG / 2.0).to_radians();
        let (az, el) = (
            view.azimuth_deg.to_radians(),
            view.elevation_deg.to_radians(),
        );
        let dir = [el.cos() * az.sin(), el.sin(), el.cos() * az.cos()];
        let back = dir;
        let right = normalize(cross([0.0, 1.0, 0.0], back));
        let up = cross(back, right);
        let focal_px = 0.5 * width.min(height) as f64 / half_fov.tan();
        let dist = match view.distance {
            Some(d) => d * radius,
            None => {
                // Every point at |x|/(dist - z)·focal ≤ 0.45·width (and the same for y), where
                // (x, y, z) is its offset from the centre in camera axes.
                let (tx, ty) = (
                    0.45 * width as f64 / focal_px,
                    0.45 * height as f64 / focal_px,
                );
                points
                    .iter()
                    .map(|&p| {
                        let o = sub(p, centre);
                        let (x, y, z) = (dot(o, right), dot(o, up), dot(o, back));
                        (z + x.abs() / tx).max(z + y.abs() / ty)
                    })
                    .fold(1.05 * radius, f64::max)
            }
        };
        let eye = [0, 1, 2].map(|k| centre[k] + dist * dir[k]);
        Camera {
            eye,
            right,
            up,
            back,
            focal_px,
            near: NEAR_FRACTION * radius,
            width,
            height,
        }
    }

    /// A direction (a normal) in camera space.
    pub fn to_camera_dir(&self, v: V3) -> V3 {
        [dot(v, self.right), dot(v, self.up), dot(v, self.back)]
    }

    /// Project a point; `None` when it is behind the near plane.
    pub fn project(&self, p: V3) -> Option<ScreenVertex> {
        let c = self.to_camera_dir(sub(p, self.eye));
        let depth = -c[2];
        if depth.is_nan() || depth <= self.near {
            return None;
        }
        let inv = 1.0 / depth;
        Some(ScreenVertex {
            x: 0.5 * self.width as f64 + self.focal_px * c[0] * inv,
            y: 0.5 * self.height as f64 - self.focal_px * c[1] * inv,
            inv_depth: inv,
        })
    }
}
