//! The float algorithm of a design point: what its method computes with nothing quantized,
//! from the float inputs — the floor under every fixed-point design of that method.

use super::quadratic::Coefficients;
use super::slerp::{nlerp, slerp};
use super::vec3::{dot, scale, sub, V3};
use crate::workload::t_of;
use rtl_model::config::{DatapathConfig, HMethod, IterMethod, Method};

#[derive(Clone, Debug, PartialEq)]
pub enum FloatMethod {
    /// The paper's quadratic with that h and iteration.
    Quadratic { h: HMethod, iter: IterMethod },
    /// Lerp then normalise, per pixel.
    Nlerp,
    /// The Chebyshev recurrence in f64 (slerp up to f64 rounding).
    Recurrence,
}

impl FloatMethod {
    /// The float algorithm of `cfg` (h and iteration matter to the quadratic alone).
    pub fn of(cfg: &DatapathConfig) -> FloatMethod {
        match cfg.method {
            Method::Quadratic => FloatMethod::Quadratic {
                h: cfg.h.clone(),
                iter: cfg.iter,
            },
            Method::Nlerp => FloatMethod::Nlerp,
            Method::Recurrence => FloatMethod::Recurrence,
        }
    }

    /// The `len` pixels at t = i/(len − 1) (replacing `out`'s contents).
    pub fn pixels(&self, nl: V3, np: V3, len: usize, out: &mut Vec<V3>) {
        match self {
            FloatMethod::Quadratic { h, iter } => {
                Coefficients::new(nl, np, h).pixels(*iter, len, out)
            }
            FloatMethod::Nlerp => {
                out.clear();
                out.extend((0..len as u32).map(|i| nlerp(nl, np, t_of(i, len as u32))));
            }
            FloatMethod::Recurrence => recurrence(nl, np, len, out),
        }
    }
}

/// N(0) = Nl, N(1) = slerp at t = 1/(len − 1), N(k+1) = 2c·N(k) − N(k−1), c = cos(ψ/(len − 1)).
fn recurrence(nl: V3, np: V3, len: usize, out: &mut Vec<V3>) {
    out.clear();
    if len == 0 {
        return;
    }
    out.push(nl);
    if len == 1 {
        return;
    }
    let psi = dot(nl, np).clamp(-1.0, 1.0).acos();
    let c = (psi / (len - 1) as f64).cos();
    out.push(slerp(nl, np, t_of(1, len as u32)));
    for k in 2..len {
        let next = sub(scale(out[k - 1], 2.0 * c), out[k - 2]);
        out.push(next);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_float_recurrence_is_slerp_and_nlerp_is_not() {
        let nl = [1.0, 0.0, 0.0];
        let np = [0.0, 1.0, 0.0];
        let mut out = Vec::new();
        FloatMethod::Recurrence.pixels(nl, np, 256, &mut out);
        let mut worst: f64 = 0.0;
        for (i, n) in out.iter().enumerate() {
            let s = slerp(nl, np, t_of(i as u32, 256));
            worst = worst.max((0..3).map(|c| (n[c] - s[c]).abs()).fold(0.0, f64::max));
        }
        assert!(worst < 1e-10, "{worst}"); // f64 roundings add up over 255 steps: 2e-12
        FloatMethod::Nlerp.pixels(nl, np, 3, &mut out);
        let s = slerp(nl, np, 0.25);
        let n = nlerp(nl, np, 0.25);
        assert!(
            (s[0] - n[0]).abs() > 1e-3,
            "nlerp differs from slerp off the middle"
        );
        assert_eq!(out.len(), 3);
    }
}
