//! The scanline rasterizer: triangles in, spans out, in triangle order then top to bottom.
//!
//! * Back faces (clockwise on screen) are culled; triangles reaching behind the near plane are
//!   dropped and counted.
//! * Top-left fill rule on pixel centres (x + 0.5, y + 0.5): a row is covered from
//!   ceil(y_top - 0.5) up to but not including ceil(y_bottom - 0.5), a pixel from
//!   ceil(x_left - 0.5) up to but not including ceil(x_right - 0.5). Triangles sharing an edge
//!   then cover each pixel once.
//! * Normals (camera space) and 1/depth are interpolated along the edges to each row's crossing
//!   points, perspective-correct (N/depth and 1/depth are linear on screen), then along the row
//!   to the centres of the span's first and last pixels, and normalised: those are the span's
//!   Nl and Np, the datapath's whole input with its length.
//! * A row longer than the unit's `max_len` is split into consecutive spans.
//!
//! Every value is computed directly from the triangle's vertices (no incremental stepping), so
//! a span's inputs do not depend on where the triangle sits in the mesh.

use super::camera::{Camera, ScreenVertex};
use super::Mesh;
use crate::reference::vec3::{norm, scale};
use crate::reference::V3;

/// One span on screen: its row, first column and length, its end normals (unit, camera space)
/// and 1/depth at its first and last pixel centres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterSpan {
    pub y: u32,
    pub x0: u32,
    pub len: u32,
    pub nl: V3,
    pub np: V3,
    pub z0: f64,
    pub z1: f64,
}

impl RasterSpan {
    /// 1/depth at pixel `i` (linear on screen).
    #[inline]
    pub fn inv_depth(&self, i: u32) -> f64 {
        if self.len > 1 {
            self.z0 + (self.z1 - self.z0) * (i as f64 / (self.len - 1) as f64)
        } else {
            self.z0
        }
    }
}

/// What the rasterizer did with the triangles.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct RasterStats {
    pub triangles: usize,
    pub back_facing: usize,
    pub behind_near: usize,
    /// Front-facing triangles that cover no pixel centre (too small, or off screen).
    pub no_pixels: usize,
    /// Rows longer than the unit's max length, split.
    pub split_rows: usize,
    /// Spans whose end normals cancel (opposite vertex normals): no direction, dropped.
    pub zero_normal: usize,
}

pub struct Raster {
    pub width: u32,
    pub height: u32,
    pub spans: Vec<RasterSpan>,
    pub stats: RasterStats,
}

/// Attributes interpolated across a triangle: N/depth (3) and 1/depth.
type Attr = [f64; 4];

#[derive(Clone, Copy)]
struct Vert {
    x: f64,
    y: f64,
    a: Attr,
}

fn lerp(a: &Attr, b: &Attr, s: f64) -> Attr {
    [0, 1, 2, 3].map(|k| a[k] + (b[k] - a[k]) * s)
}

/// Where the edge a→b (a.y < b.y) crosses the row through `yc`.
fn cross_row(a: &Vert, b: &Vert, yc: f64) -> (f64, Attr) {
    let s = (yc - a.y) / (b.y - a.y);
    (a.x + (b.x - a.x) * s, lerp(&a.a, &b.a, s))
}

fn unit_normal(a: &Attr) -> Option<V3> {
    let n = [a[0] / a[3], a[1] / a[3], a[2] / a[3]];
    let l = norm(n);
    (l > 1e-12 && l.is_finite()).then(|| scale(n, 1.0 / l))
}

/// Rasterize every triangle of `mesh` seen by `cam` into spans of at most `max_len` pixels.
pub fn rasterize(mesh: &Mesh, cam: &Camera, max_len: u32) -> Raster {
    let max_len = max_len.max(1);
    let screen: Vec<Option<ScreenVertex>> =
        mesh.positions.iter().map(|&p| cam.project(p)).collect();
    let normals: Vec<V3> = mesh.normals.iter().map(|&n| cam.to_camera_dir(n)).collect();
    let (w, h) = (cam.width, cam.height);
    let mut stats = RasterStats {
        triangles: mesh.triangles.len(),
        ..RasterStats::default()
    };
    let mut spans = Vec::new();
    for t in &mesh.triangles {
        let mut v = [Vert {
            x: 0.0,
            y: 0.0,
            a: [0.0; 4],
        }; 3];
        let mut behind = false;
        for (k, &i) in t.iter().enumerate() {
            match screen[i as usize] {
                Some(s) => {
                    let n = normals[i as usize];
                    v[k] = Vert {
                        x: s.x,
                        y: s.y,
                        a: [
                            n[0] * s.inv_depth,
                            n[1] * s.inv_depth,
                            n[2] * s.inv_depth,
                            s.inv_depth,
                        ],
                    };
                }
                None => behind = true,
            }
        }
        if behind {
            stats.behind_near += 1;
            continue;
        }
        // Twice the signed area with y down: negative for a triangle counter-clockwise as seen.
        let area2 = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
        if area2 >= 0.0 || area2.is_nan() {
            stats.back_facing += 1;
            continue;
        }
        let before = spans.len();
        // Top to bottom; a stable sort keeps ties in vertex order (deterministic).
        v.sort_by(|a, b| a.y.total_cmp(&b.y));
        let [top, mid, bot] = v;
        let row_lo = ((top.y - 0.5).ceil().max(0.0)) as u32;
        let row_hi = ((bot.y - 0.5).ceil().min(h as f64).max(0.0)) as u32;
        for y in row_lo..row_hi {
            let yc = y as f64 + 0.5;
            let long = cross_row(&top, &bot, yc);
            let short = if yc < mid.y {
                cross_row(&top, &mid, yc)
            } else {
                cross_row(&mid, &bot, yc)
            };
            let (l, r) = if long.0 <= short.0 {
                (long, short)
            } else {
                (short, long)
            };
            let x_lo = (l.0 - 0.5).ceil().max(0.0);
            let x_hi = (r.0 - 0.5).ceil().min(w as f64);
            if x_hi <= x_lo {
                continue;
            }
            let (x_lo, x_hi) = (x_lo as u32, x_hi as u32);
            if x_hi - x_lo > max_len {
                stats.split_rows += 1;
            }
            let at = |x: u32| lerp(&l.1, &r.1, (x as f64 + 0.5 - l.0) / (r.0 - l.0));
            let mut x0 = x_lo;
            while x0 < x_hi {
                let len = (x_hi - x0).min(max_len);
                let (a, b) = (at(x0), at(x0 + len - 1));
                match (unit_normal(&a), unit_normal(&b)) {
                    (Some(nl), Some(np)) => spans.push(RasterSpan {
                        y,
                        x0,
                        len,
                        nl,
                        np,
                        z0: a[3],
                        z1: b[3],
                    }),
                    _ => stats.zero_normal += 1,
                }
                x0 += len;
            }
        }
        if spans.len() == before {
            stats.no_pixels += 1;
        }
    }
    Raster {
        width: w,
        height: h,
        spans,
        stats,
    }
}
