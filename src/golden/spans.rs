//! The spans of a golden set: the edge cases first, then seeded random spans.

use crate::reference::vec3::normalize;
use crate::workload::{random_pair, Prng, SpanF64};

/// `n` spans (at least the edge cases): len 1 and 2, the unit's maximum length, ψ = 0, 90° and
/// just under 180° (outside the fit), axis-aligned normals and negative components; then
/// random spans with ψ up to `max_angle` and lengths 1 ..= `max_len`.
pub fn golden_spans(
    seed: u64,
    n: usize,
    max_angle: f64,
    max_len: u32,
    unit_max_len: u32,
) -> Vec<SpanF64> {
    let x = [1.0, 0.0, 0.0];
    let y = [0.0, 1.0, 0.0];
    let z = [0.0, 0.0, 1.0];
    let neg = |v: [f64; 3]| v.map(|c: f64| -c);
    let near180 = 179.9f64.to_radians();
    let mut spans = vec![
        SpanF64 {
            nl: x,
            np: y,
            len: 1,
        },
        SpanF64 {
            nl: x,
            np: y,
            len: 2,
        },
        SpanF64 {
            nl: x,
            np: y,
            len: unit_max_len,
        },
        SpanF64 {
            nl: x,
            np: y,
            len: 17,
        },
        SpanF64 {
            nl: z,
            np: y,
            len: 33,
        },
        SpanF64 {
            nl: normalize([0.3, -0.4, 0.5]),
            np: normalize([0.3, -0.4, 0.5]),
            len: 20,
        },
        SpanF64 {
            nl: x,
            np: [near180.cos(), near180.sin(), 0.0],
            len: 16,
        },
        SpanF64 {
            nl: neg(x),
            np: neg(z),
            len: 9,
        },
        SpanF64 {
            nl: neg(y),
            np: z,
            len: 12,
        },
        SpanF64 {
            nl: normalize([-0.6, -0.8, 0.0]),
            np: normalize([0.0, -0.6, -0.8]),
            len: 25,
        },
        SpanF64 {
            nl: neg(x),
            np: neg(x),
            len: 3,
        },
    ];
    spans.retain(|s| s.len <= unit_max_len);
    let mut rng = Prng::seed_from_u64(seed);
    while spans.len() < n {
        let psi = rng.f64_inclusive(0.0, max_angle);
        let len = rng.u32_inclusive(1, max_len.min(unit_max_len));
        let (nl, np) = random_pair(&mut rng, psi);
        spans.push(SpanF64 { nl, np, len });
    }
    spans
}
