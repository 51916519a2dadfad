//! Lerp then normalise with the CPU's fast reciprocal square root: what a user would pick
//! instead of the paper's method. x86_64 has one for f32 (`rsqrtss`, 12 bits, refined by one
//! Newton step to about 22); for f64 there is none before AVX-512, so there is no f64 kernel.

use super::kernels::SpanPair;

/// f32 nlerp with `rsqrtss` and one Newton-Raphson step.
#[inline(never)]
#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
pub fn span_nlerp_rsqrt(p: &SpanPair<f32>, len: usize, out: &mut [[f32; 3]]) {
    use std::arch::x86_64::{_mm_cvtss_f32, _mm_rsqrt_ss, _mm_set_ss};
    let dt = 1.0 / (len.max(2) - 1) as f32;
    let d = [0, 1, 2].map(|c| p.np[c] - p.nl[c]);
    let mut t = 0.0f32;
    for o in out[..len].iter_mut() {
        let n = [0, 1, 2].map(|c| p.nl[c] + t * d[c]);
        let x = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        // SAFETY: SSE is part of the x86_64 baseline, so these intrinsics are always available.
        let y = unsafe { _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(x))) };
        let k = y * (1.5 - 0.5 * x * y * y);
        *o = n.map(|v| v * k);
        t += dt;
    }
}

/// Elsewhere: no fast reciprocal square root is used (the plain one).
#[cfg(not(target_arch = "x86_64"))]
pub fn span_nlerp_rsqrt(p: &SpanPair<f32>, len: usize, out: &mut [[f32; 3]]) {
    super::kernels::span_nlerp(p, len, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_rsqrt_normalises_to_about_22_bits() {
        let p = SpanPair::<f32>::from_f64([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        let mut out = vec![[0.0f32; 3]; 9];
        span_nlerp_rsqrt(&p, 9, &mut out);
        for n in out {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((len - 1.0).abs() < 1e-5, "{len}");
        }
    }
}
