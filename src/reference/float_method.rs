//! The float algorithm of a design point: what its method computes with nothing quantized,
//! from the float inputs — the floor under every fixed-point design of that method.
//!
//! "Nothing quantized" means ideal arithmetic for every operation, but the method's own
//! algorithm: where the hardware approximates by an algorithm whose error more bits do not
//! remove, the floor keeps it. So the rsqrt unit enters as its float algorithm
//! ([`Rsqrt::eval_f64`]: the ideal seed of the top S bits and I Newton steps, as for the
//! quadratic's `rsqrt:S,I` h): nlerp normalises by it, and the recurrence takes 1/sinψ from it.
//! The recurrence's CORDIC enters as exact atan2/cos/sin: its iterations follow cz's bits, so its
//! error does vanish with more bits.

use super::quadratic::Coefficients;
use super::vec3::{add, dot, normalize, scale, sub, V3};
use crate::workload::t_of;
use rtl_model::config::{DatapathConfig, HMethod, IterMethod, Method};
use rtl_model::units::Rsqrt;

#[derive(Clone, Debug, PartialEq)]
pub enum FloatMethod {
    /// The paper's quadratic with that h and iteration.
    Quadratic { h: HMethod, iter: IterMethod },
    /// Lerp, then normalise by the rsqrt unit's float algorithm, per pixel.
    Nlerp { rsqrt: Rsqrt },
    /// The Chebyshev recurrence in f64, with 1/sinψ by the rsqrt unit's float algorithm (slerp
    /// up to f64 rounding and that algorithm's error).
    Recurrence { rsqrt: Rsqrt },
}

impl FloatMethod {
    /// The float algorithm of `cfg` (h and iteration matter to the quadratic alone, the rsqrt
    /// unit's S,I to the others).
    pub fn of(cfg: &DatapathConfig) -> FloatMethod {
        let rsqrt = cfg.method_rsqrt();
        match cfg.method {
            Method::Quadratic => FloatMethod::Quadratic {
                h: cfg.h.clone(),
                iter: cfg.iter,
            },
            Method::Nlerp => FloatMethod::Nlerp {
                rsqrt: rsqrt.expect("nlerp has an rsqrt unit"),
            },
            Method::Recurrence => FloatMethod::Recurrence {
                rsqrt: rsqrt.expect("the recurrence has an rsqrt unit"),
            },
        }
    }

    /// The `len` pixels at t = i/(len − 1) (replacing `out`'s contents).
    pub fn pixels(&self, nl: V3, np: V3, len: usize, out: &mut Vec<V3>) {
        match self {
            FloatMethod::Quadratic { h, iter } => {
                Coefficients::new(nl, np, h).pixels(*iter, len, out)
            }
            FloatMethod::Nlerp { rsqrt } => {
                out.clear();
                out.extend((0..len as u32).map(|i| {
                    let t = t_of(i, len as u32);
                    let l = add(scale(nl, 1.0 - t), scale(np, t));
                    let m = dot(l, l);
                    if m > 0.0 {
                        scale(l, rsqrt.eval_f64(m))
                    } else {
                        normalize(l) // NaN: no normal, as the float nlerp
                    }
                }));
            }
            FloatMethod::Recurrence { rsqrt } => recurrence(nl, np, len, *rsqrt, out),
        }
    }
}

/// As the datapath: r = Nl·Np, isin = rsqrt(1 − r²) (0 where 1 − r² <= 0), ψ = atan2((1 − r²)·isin,
/// r), θ = ψ/(len − 1), c = cos θ, N(0) = Nl, N(1) = c·Nl + sin θ·isin·(Np − r·Nl),
/// N(k+1) = 2c·N(k) − N(k−1).
fn recurrence(nl: V3, np: V3, len: usize, rsqrt: Rsqrt, out: &mut Vec<V3>) {
    out.clear();
    if len == 0 {
        return;
    }
    out.push(nl);
    if len == 1 {
        return;
    }
    let r = dot(nl, np);
    let sin2 = 1.0 - r * r;
    let isin = if sin2 > 0.0 {
        rsqrt.eval_f64(sin2)
    } else {
        0.0
    };
    let psi = (sin2 * isin).atan2(r);
    let theta = psi / (len - 1) as f64;
    let c = theta.cos();
    let k = theta.sin() * isin;
    out.push(add(scale(nl, c), scale(sub(np, scale(nl, r)), k)));
    for k in 2..len {
        let next = sub(scale(out[k - 1], 2.0 * c), out[k - 2]);
        out.push(next);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::slerp::{nlerp, slerp};

    /// S = 12, I = 4: the unit's algorithm is exact to f64 precision.
    const FINE: Rsqrt = Rsqrt {
        seed_bits: 12,
        iters: 4,
    };

    fn worst_vs<F: Fn(f64) -> V3>(out: &[V3], len: u32, want: F) -> f64 {
        let mut worst: f64 = 0.0;
        for (i, n) in out.iter().enumerate() {
            let s = want(t_of(i as u32, len));
            worst = worst.max((0..3).map(|c| (n[c] - s[c]).abs()).fold(0.0, f64::max));
        }
        worst
    }

    #[test]
    fn the_float_recurrence_is_slerp_and_nlerp_is_not() {
        let nl = [1.0, 0.0, 0.0];
        let np = [0.0, 1.0, 0.0];
        let mut out = Vec::new();
        FloatMethod::Recurrence { rsqrt: FINE }.pixels(nl, np, 256, &mut out);
        let worst = worst_vs(&out, 256, |t| slerp(nl, np, t));
        assert!(worst < 1e-10, "{worst}"); // f64 roundings add up over 255 steps: 2e-12
        FloatMethod::Nlerp { rsqrt: FINE }.pixels(nl, np, 3, &mut out);
        assert!(worst_vs(&out, 3, |t| nlerp(nl, np, t)) < 1e-15);
        let s = slerp(nl, np, 0.25);
        let n = nlerp(nl, np, 0.25);
        assert!(
            (s[0] - n[0]).abs() > 1e-3,
            "nlerp differs from slerp off the middle"
        );
        assert_eq!(out.len(), 3);
    }

    #[test]
    fn the_floor_keeps_the_rsqrt_algorithms_error_and_it_shrinks_with_newton_steps() {
        let a = 0.7f64;
        let nl = [1.0, 0.0, 0.0];
        let np = [a.cos(), a.sin(), 0.0];
        let mut out = Vec::new();
        let err = |m: FloatMethod, out: &mut Vec<V3>| {
            m.pixels(nl, np, 64, out);
            match m {
                FloatMethod::Nlerp { .. } => worst_vs(out, 64, |t| nlerp(nl, np, t)),
                _ => worst_vs(out, 64, |t| slerp(nl, np, t)),
            }
        };
        for make in [
            (|u| FloatMethod::Nlerp { rsqrt: u }) as fn(Rsqrt) -> FloatMethod,
            |u| FloatMethod::Recurrence { rsqrt: u },
        ] {
            let e: Vec<f64> = (0..=2)
                .map(|i| {
                    err(
                        make(Rsqrt {
                            seed_bits: 4,
                            iters: i,
                        }),
                        &mut out,
                    )
                })
                .collect();
            // a 4-bit seed is off by a few percent; each Newton step squares the error
            assert!(
                e[0] > 1e-3 && e[1] < e[0] / 10.0 && e[2] < e[1] / 10.0,
                "{e:?}"
            );
        }
    }
}
