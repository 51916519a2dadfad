//! Workloads: the spans a sweep runs, seeded and deterministic.
//!
//! A workload is an interface ([`Workload`]): the synthetic ones here draw span angles and
//! lengths; spans from rasterized meshes can implement the same trait.

pub mod args;
mod grid;
pub mod mesh;
mod one_span;
mod random;

pub use grid::GridWorkload;
pub use one_span::{one_span, OneSpan};
pub use random::RandomWorkload;

use crate::reference::vec3::{add, cross, dot, normalize, scale};
use crate::reference::V3;
use rand::Rng;

/// One span in floats: unit end normals and a length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpanF64 {
    pub nl: V3,
    pub np: V3,
    pub len: u32,
}

/// A source of spans. A sweep streams them (see [`Workload::stream`]) in chunks, so a workload
/// of any size runs in the same memory; a source that holds its spans anyway (a rasterized mesh)
/// may implement [`Workload::spans`] alone.
pub trait Workload: Sync {
    /// One line saying what the spans are.
    fn describe(&self) -> String;
    /// The largest span angle, degrees (the analytic bound needs it).
    fn max_angle_deg(&self) -> f64;
    /// The longest span.
    fn max_len(&self) -> u32;
    /// Every span, materialised (small workloads, tests, the trace command).
    fn spans(&self) -> Vec<SpanF64>;
    /// The spans in order, one at a time: the same spans as [`Workload::spans`], without
    /// holding them. The default materialises them; generated workloads override it.
    fn stream(&self) -> Box<dyn Iterator<Item = SpanF64> + Send + '_> {
        Box::new(self.spans().into_iter())
    }
    /// How many spans [`Workload::stream`] yields, if known ahead (for progress).
    fn span_count(&self) -> Option<u64> {
        None
    }
}

/// Which workload (`--workload`): `random`, `grid`, or `mesh:SPEC` (spans from rasterizing a
/// mesh: `mesh:scene`, `mesh:sphere:RINGS`, `mesh:torus:RINGS`, `mesh:FILE.obj`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum WorkloadKind {
    Random,
    Grid,
    Mesh(String),
}

impl std::str::FromStr for WorkloadKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "random" => Ok(WorkloadKind::Random),
            "grid" => Ok(WorkloadKind::Grid),
            _ => match s.strip_prefix("mesh:") {
                Some(spec) if !spec.is_empty() => Ok(WorkloadKind::Mesh(spec.to_string())),
                _ => Err(format!(
                    "`{s}`: expected random, grid or mesh:SPEC (mesh:scene, mesh:sphere[:RINGS], mesh:torus[:RINGS], mesh:FILE.obj)"
                )),
            },
        }
    }
}

/// A uniformly random unit vector (z uniform in [-1, 1], azimuth uniform).
pub fn random_unit(rng: &mut impl Rng) -> V3 {
    let z: f64 = rng.gen_range(-1.0..=1.0);
    let phi: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
    let rxy = (1.0 - z * z).max(0.0).sqrt();
    [rxy * phi.cos(), rxy * phi.sin(), z]
}

/// A random pair of unit vectors `psi_deg` apart: Nl uniform, Np rotated from it toward a
/// random perpendicular direction.
pub fn random_pair(rng: &mut impl Rng, psi_deg: f64) -> (V3, V3) {
    let a = random_unit(rng);
    let b = loop {
        let u = random_unit(rng);
        let perp = cross(a, u);
        if dot(perp, perp) > 1e-6 {
            break normalize(perp);
        }
    };
    let psi = psi_deg.to_radians();
    let np = normalize(add(scale(a, psi.cos()), scale(b, psi.sin())));
    (a, np)
}

/// t of pixel i of a span of `len` pixels (0 for a single pixel).
pub fn t_of(i: u32, len: u32) -> f64 {
    if len > 1 {
        i as f64 / (len - 1) as f64
    } else {
        0.0
    }
}
