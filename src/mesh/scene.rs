//! The embedded scenes, generated in code so that every command runs with no file: a UV sphere
//! and a torus at any tessellation level, with their exact analytic normals, and the default
//! scene that puts a coarse sphere beside a finer torus (coarse faces make wide spans, where
//! narrow datapaths show).

use super::Mesh;
use crate::reference::vec3::normalize;
use std::f64::consts::{PI, TAU};

/// Rings of the default sphere and of the default torus's tube.
pub const DEFAULT_SPHERE_LEVEL: u32 = 12;
pub const DEFAULT_TORUS_LEVEL: u32 = 16;
/// Levels outside this range are refused (a level-1 sphere has no interior; 2048 rings are
/// ~17M triangles).
pub const MIN_LEVEL: u32 = 3;
pub const MAX_LEVEL: u32 = 2048;

/// A unit sphere at the origin: `rings` bands of latitude, `2·rings` segments of longitude, fans
/// at the poles (no zero-area triangles).
pub fn sphere(rings: u32) -> Mesh {
    let segs = 2 * rings;
    let mut m = Mesh::default();
    let mut push = |p: [f64; 3]| {
        m.positions.push(p);
        m.normals.push(normalize(p));
    };
    push([0.0, 1.0, 0.0]);
    for i in 1..rings {
        let th = PI * i as f64 / rings as f64;
        for j in 0..segs {
            let ph = TAU * j as f64 / segs as f64;
            push([th.sin() * ph.cos(), th.cos(), -th.sin() * ph.sin()]);
        }
    }
    push([0.0, -1.0, 0.0]);
    let bottom = m.positions.len() as u32 - 1;
    let at = |i: u32, j: u32| 1 + (i - 1) * segs + j % segs;
    for j in 0..segs {
        m.triangles.push([0, at(1, j), at(1, j + 1)]);
        m.triangles
            .push([bottom, at(rings - 1, j + 1), at(rings - 1, j)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segs {
            let (a, b, c, d) = (at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
            m.triangles.push([a, c, d]);
            m.triangles.push([a, d, b]);
        }
    }
    m
}

/// A torus around the y axis: ring radius 1, tube radius 0.4, `rings` tube sections around the
/// tube and `2·rings` around the ring.
pub fn torus(rings: u32) -> Mesh {
    let (big_r, r) = (1.0, 0.4);
    let (nu, nv) = (2 * rings, rings);
    let mut m = Mesh::default();
    for i in 0..nu {
        let u = TAU * i as f64 / nu as f64;
        for j in 0..nv {
            let v = TAU * j as f64 / nv as f64;
            let n = [v.cos() * u.cos(), v.sin(), -v.cos() * u.sin()];
            let c = [big_r * u.cos(), 0.0, -big_r * u.sin()];
            m.positions
                .push([c[0] + r * n[0], c[1] + r * n[1], c[2] + r * n[2]]);
            m.normals.push(n);
        }
    }
    let at = |i: u32, j: u32| (i % nu) * nv + j % nv;
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
            m.triangles.push([a, b, d]);
            m.triangles.push([a, d, c]);
        }
    }
    m
}

/// Move a mesh by `d` and scale it by `k` (normals unchanged: a uniform scale keeps them).
pub fn placed(mut m: Mesh, k: f64, d: [f64; 3]) -> Mesh {
    for p in &mut m.positions {
        *p = [0, 1, 2].map(|c| p[c] * k + d[c]);
    }
    m
}

/// The default scene: a coarse sphere on the left, a torus tilted towards the viewer on the right.
pub fn default_scene() -> Mesh {
    let mut m = placed(sphere(DEFAULT_SPHERE_LEVEL), 1.0, [-1.35, 0.0, 0.0]);
    let mut t = torus(DEFAULT_TORUS_LEVEL);
    // Tilt the torus 60 degrees about x so its hole faces the camera.
    let (s, c) = (60f64.to_radians().sin(), 60f64.to_radians().cos());
    let rot = |v: [f64; 3]| [v[0], c * v[1] - s * v[2], s * v[1] + c * v[2]];
    for p in &mut t.positions {
        *p = rot(*p);
    }
    for n in &mut t.normals {
        *n = rot(*n);
    }
    m.append(&placed(t, 0.85, [1.25, 0.0, 0.0]));
    m
}
