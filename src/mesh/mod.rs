//! Meshes and the rasterizer that turns them into spans: OBJ loading, vertex normals, the
//! embedded scenes, the camera, and a scanline rasterizer whose output is exactly what the
//! span unit receives (Nl, Np, len) plus where the span lands on screen.

pub mod camera;
pub mod histogram;
pub mod normals;
pub mod obj;
pub mod raster;
pub mod scene;
pub mod spec;

use crate::reference::vec3::{cross, norm, sub};
use crate::reference::V3;

pub use camera::{Camera, View};
pub use raster::{rasterize, Raster, RasterSpan};
pub use spec::MeshSpec;

/// A triangle mesh: positions, one unit normal per vertex, counter-clockwise triangles
/// (seen from outside, the OBJ convention).
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    pub positions: Vec<V3>,
    pub normals: Vec<V3>,
    pub triangles: Vec<[u32; 3]>,
}

/// What loading or building a mesh dropped or computed, so that nothing is skipped silently.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct MeshReport {
    /// Triangles kept.
    pub triangles: usize,
    /// Zero-area (or nearly so) triangles dropped.
    pub degenerate: usize,
    /// Vertex normals computed from the faces (area-weighted) because the file had none or an
    /// unusable one.
    pub normals_computed: usize,
}

impl Mesh {
    /// Append `other` (its indices shifted).
    pub fn append(&mut self, other: &Mesh) {
        let base = self.positions.len() as u32;
        self.positions.extend_from_slice(&other.positions);
        self.normals.extend_from_slice(&other.normals);
        self.triangles
            .extend(other.triangles.iter().map(|t| t.map(|i| i + base)));
    }

    /// Centre and radius of a sphere around every vertex (the box's centre and half diagonal).
    pub fn bounds(&self) -> (V3, f64) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in &self.positions {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let c = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
        (c, 0.5 * norm(sub(hi, lo)))
    }

    /// Drop zero-area triangles (relative to the mesh size), returning how many went.
    pub fn drop_degenerate(&mut self) -> usize {
        let (_, radius) = self.bounds();
        // Twice the area below 1e-12 of the bounding radius squared: a sliver no pixel sees, and
        // whose normal would be noise.
        let eps = 1e-12 * radius * radius;
        let pos = &self.positions;
        let before = self.triangles.len();
        self.triangles.retain(|t| {
            let [a, b, c] = t.map(|i| pos[i as usize]);
            let twice_area = norm(cross(sub(b, a), sub(c, a)));
            twice_area > eps && t[0] != t[1] && t[1] != t[2] && t[0] != t[2]
        });
        before - self.triangles.len()
    }
}
