//! The float algorithm's own error: how far the paper's quadratic (with a given h) strays from
//! slerp, and how far a polynomial h strays from the exact 1/sqrt(2(1+r)), by dense sampling.
//!
//! Nothing here is quantized: these are the floors every fixed-point design sits on. The sweep's
//! analytic bound (`crate::sweep::bound`) adds them to its quantization terms, and `spanshade
//! paper` compares them with the paper's figures.

use super::vec3::{angle_deg, norm, sub};
use super::{slerp, Coefficients, V3};
use rayon::prelude::*;
use rtl_model::config::HMethod;

/// Max |poly(r) - 1/sqrt(2(1+r))| over r ∈ [0, 1].
pub fn h_fit_error(h: &HMethod, samples: usize) -> f64 {
    (0..samples)
        .map(|i| {
            let r = i as f64 / (samples - 1) as f64;
            (h.eval_f64(r) - HMethod::Exact.eval_f64(r)).abs()
        })
        .fold(0.0, f64::max)
}

/// Worst errors of the float quadratic against slerp.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpanErrors {
    pub vec: f64,
    pub len: f64,
    pub ang_deg: f64,
}

impl SpanErrors {
    pub fn max(self, o: SpanErrors) -> SpanErrors {
        SpanErrors {
            vec: self.vec.max(o.vec),
            len: self.len.max(o.len),
            ang_deg: self.ang_deg.max(o.ang_deg),
        }
    }
}

/// The float quadratic's worst errors at one span angle, over t at `t_samples` points. The
/// errors depend only on ψ and t (rotations move both N and slerp alike), so one plane suffices.
pub fn errors_at_angle(h: &HMethod, psi_deg: f64, t_samples: usize) -> SpanErrors {
    let psi = psi_deg.to_radians();
    let nl: V3 = [1.0, 0.0, 0.0];
    let np: V3 = [psi.cos(), psi.sin(), 0.0];
    let c = Coefficients::new(nl, np, h);
    (0..t_samples)
        .map(|i| {
            let t = i as f64 / (t_samples - 1) as f64;
            let n = c.horner(t);
            let s = slerp(nl, np, t);
            SpanErrors {
                vec: norm(sub(n, s)),
                len: (norm(n) - 1.0).abs(),
                ang_deg: angle_deg(n, s),
            }
        })
        .fold(SpanErrors::default(), SpanErrors::max)
}

/// The worst errors over ψ ∈ [0, max] and t ∈ [0, 1].
pub fn errors_up_to(
    h: &HMethod,
    max_angle_deg: f64,
    psi_samples: usize,
    t_samples: usize,
) -> SpanErrors {
    (0..psi_samples)
        .into_par_iter()
        .map(|i| {
            let psi = max_angle_deg * i as f64 / (psi_samples - 1) as f64;
            errors_at_angle(h, psi, t_samples)
        })
        .reduce(SpanErrors::default, SpanErrors::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_vanish_at_zero_angle_and_grow_with_it() {
        let e0 = errors_at_angle(&HMethod::Exact, 0.0, 101);
        assert!(e0.vec < 1e-15);
        let e30 = errors_at_angle(&HMethod::Exact, 30.0, 101).vec;
        let e90 = errors_at_angle(&HMethod::Exact, 90.0, 101).vec;
        assert!(e30 < e90 && e30 > 0.0);
        // roughly cubic growth (SPEC §3): a third of the angle, far less than a third of the error
        assert!(e30 < e90 / 10.0);
    }
}
