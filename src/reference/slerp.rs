//! The exact spherical interpolation and the conventional lerp-then-normalise baseline.

use super::vec3::{add, dot, normalize, scale, V3};

/// Spherical linear interpolation between unit vectors `nl` (t = 0) and `np` (t = 1).
/// Near ψ = 0 it falls back to normalised lerp (the limit), avoiding 0/0.
pub fn slerp(nl: V3, np: V3, t: f64) -> V3 {
    let r = dot(nl, np).clamp(-1.0, 1.0);
    let psi = r.acos();
    let s = psi.sin();
    if s < 1e-9 {
        return nlerp(nl, np, t);
    }
    add(
        scale(nl, ((1.0 - t) * psi).sin() / s),
        scale(np, (t * psi).sin() / s),
    )
}

/// Lerp then normalise: one reciprocal square root per pixel (the Phong baseline).
pub fn nlerp(nl: V3, np: V3, t: f64) -> V3 {
    normalize(add(scale(nl, 1.0 - t), scale(np, t)))
}
