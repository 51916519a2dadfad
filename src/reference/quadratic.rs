//! The paper's quadratic N(t) = G·t² + P·t + Q through Nl, Np and the midpoint h·(Nl + Np),
//! evaluated by Horner or by forward differences (SPEC §1, §2), in f64.

use super::vec3::{add, dot, scale, sub, V3};
use rtl_model::config::{HMethod, IterMethod};

/// The span's coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    pub g: V3,
    pub p: V3,
    pub q: V3,
    pub h: f64,
}

impl Coefficients {
    pub fn new(nl: V3, np: V3, h_method: &HMethod) -> Self {
        let r = dot(nl, np);
        let h = h_method.eval_f64(r);
        let s = add(nl, np);
        let g = scale(s, 2.0 * (1.0 - 2.0 * h));
        let p = sub(sub(np, nl), g);
        Coefficients { g, p, q: nl, h }
    }

    /// ((G·t) + P)·t + Q.
    pub fn horner(&self, t: f64) -> V3 {
        add(scale(add(scale(self.g, t), self.p), t), self.q)
    }

    /// The `len` pixels at t = i/(len-1) by the iteration method (replacing `out`'s contents).
    pub fn pixels(&self, iter: IterMethod, len: usize, out: &mut Vec<V3>) {
        match iter {
            IterMethod::Fdiff => self.forward_differences(len, out),
            IterMethod::Horner => {
                out.clear();
                // t exactly as the slerp reference has it: i / (len - 1)
                let t = |i: usize| {
                    if len > 1 {
                        i as f64 / (len - 1) as f64
                    } else {
                        0.0
                    }
                };
                out.extend((0..len).map(|i| self.horner(t(i))));
            }
        }
    }

    /// The `len` pixels at t = i/(len-1) by forward differences: N += W; W += D.
    pub fn forward_differences(&self, len: usize, out: &mut Vec<V3>) {
        out.clear();
        if len == 0 {
            return;
        }
        let dt = if len > 1 { 1.0 / (len - 1) as f64 } else { 0.0 };
        let mut n = self.q;
        let mut w = add(scale(self.g, dt * dt), scale(self.p, dt));
        let d = scale(self.g, 2.0 * dt * dt);
        for _ in 0..len {
            out.push(n);
            n = add(n, w);
            w = add(w, d);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::slerp::slerp;
    use super::super::vec3::{norm, normalize};
    use super::*;

    fn close(a: V3, b: V3, tol: f64) -> bool {
        norm(sub(a, b)) <= tol
    }

    fn pairs() -> Vec<(V3, V3)> {
        let mut v = vec![([1.0, 0.0, 0.0], [0.0, 1.0, 0.0])];
        v.push((normalize([0.3, -0.5, 0.8]), normalize([0.9, 0.1, 0.2])));
        v.push((normalize([-0.2, 0.7, 0.1]), normalize([-0.25, 0.69, 0.15])));
        v
    }

    #[test]
    fn quadratic_hits_the_ends_and_the_exact_midpoint() {
        for (nl, np) in pairs() {
            let c = Coefficients::new(nl, np, &HMethod::Exact);
            assert!(close(c.horner(0.0), nl, 1e-15));
            assert!(close(c.horner(1.0), np, 1e-14));
            assert!(close(c.horner(0.5), scale(add(nl, np), c.h), 1e-15));
            // the exact midpoint is slerp's
            assert!(close(c.horner(0.5), slerp(nl, np, 0.5), 1e-14));
        }
    }

    #[test]
    fn forward_differences_equal_horner() {
        for (nl, np) in pairs() {
            for h in [HMethod::Exact, HMethod::Cheb2, HMethod::Cheb3] {
                let c = Coefficients::new(nl, np, &h);
                for len in [1usize, 2, 3, 17, 256, 2048] {
                    let mut out = Vec::new();
                    c.forward_differences(len, &mut out);
                    assert_eq!(out.len(), len);
                    for (i, n) in out.iter().enumerate() {
                        let t = if len > 1 {
                            i as f64 / (len - 1) as f64
                        } else {
                            0.0
                        };
                        assert!(close(*n, c.horner(t), 1e-12), "len {len} i {i}");
                    }
                }
            }
        }
    }

    #[test]
    fn slerp_stays_unit_and_hits_the_ends() {
        for (nl, np) in pairs() {
            assert!(close(slerp(nl, np, 0.0), nl, 1e-15));
            assert!(close(slerp(nl, np, 1.0), np, 1e-15));
            for i in 0..=100 {
                let t = i as f64 / 100.0;
                assert!((norm(slerp(nl, np, t)) - 1.0).abs() < 1e-14);
            }
        }
        // nearly parallel: the fallback stays unit and exact at the ends
        let a = [1.0, 0.0, 0.0];
        assert!(close(slerp(a, a, 0.3), a, 1e-15));
    }

    #[test]
    fn nlerp_is_unit_and_symmetric() {
        let (nl, np) = pairs()[1];
        let m = super::super::slerp::nlerp(nl, np, 0.5);
        assert!((norm(m) - 1.0).abs() < 1e-15);
        assert!(close(m, slerp(nl, np, 0.5), 1e-14));
    }
}
