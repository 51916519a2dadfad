//! The cost of a design point, in bits.
//!
//! `cost_bits` = register bits + adder bits of the per-pixel loop, where:
//! * **register bits** count every stored word at its width: the input latch (Nl, Np: 6 words),
//!   r, h, S (3), the shadow bank (G, P, Q: 9 words; dt; and for `fdiff` W0 and D: 6 words),
//!   the iteration stage (`fdiff`: W, D, N, 9 words; `horner`: G, P, Q, dt active copies and
//!   N, 13 words), the pixel counter, and the h coefficient ROM (one word per coefficient);
//! * **adder bits** of the per-pixel loop: `fdiff` has three adders N + W and three W + D, each
//!   counted at the wider operand's width; `horner` has the multiply-adds t = i·dt,
//!   A = G·t + P and N = A·t + Q, a w1×w2 multiplier counted as w1·w2 adder bits (an array
//!   multiplier is about that many full adders) plus the addend's width.
//!
//! The setup stage's arithmetic is shared over a whole span and is not counted.
//!
//! The other methods, in the same currency ([`method_cost_bits`]):
//! * `nlerp`: registers Nl, Np, dt, Dl (shadow and active), L, N, the counter; per pixel three
//!   adders L + Dl, three squarers L.c² (w(L)² each), the |L|² sum, the reciprocal square root
//!   (counted as one Newton step: three ny-wide multipliers, ny², m·ny², ny·(3 − m·ny²)) and
//!   three multipliers L·ny;
//! * `recurrence`: registers Nl, Np, r, dt, sin2, V (3), isin, sinp, the CORDIC's x, y, z, θ,
//!   cos, sin, k, N1 (3), the state Rn (6 words), N (3), the counter; per pixel three
//!   multipliers 2c·Rn (w(cos)·w(Rn)) and three subtractions.

use rtl_model::config::{DatapathConfig, IterMethod, Method, RegId};

pub fn cost_bits(cfg: &DatapathConfig) -> u64 {
    use RegId::*;
    if cfg.method != Method::Quadratic {
        return method_cost_bits(cfg);
    }
    let w = |r: RegId| cfg.formats[r].width() as u64;
    let coef_words = cfg.h.coefficients().map_or(0, |c| c.len() as u64);
    let counter = cfg.counter_bits() as u64;
    let common = 6 * w(In)
        + w(R)
        + w(H)
        + 3 * w(S)
        + 3 * (w(G) + w(P) + w(Q))
        + w(Dt)
        + counter
        + coef_words * w(Coef);
    match cfg.iter {
        IterMethod::Fdiff => {
            let regs = common + 3 * (w(W) + w(D)) + 3 * (w(W) + w(D) + w(N));
            let adders = 3 * w(N).max(w(W)) + 3 * w(W).max(w(D));
            regs + adders
        }
        IterMethod::Horner => {
            let regs = common + 3 * (w(G) + w(P) + w(Q)) + w(Dt) + 3 * w(N);
            let t_mul = counter * w(Dt);
            let a_mac = 3 * (w(G) * w(T) + w(P));
            let n_mac = 3 * (w(A) * w(T) + w(Q));
            regs + t_mul + a_mac + n_mac
        }
    }
}

/// nlerp's and the recurrence's bits (see the module page).
fn method_cost_bits(cfg: &DatapathConfig) -> u64 {
    use RegId::*;
    let w = |r: RegId| cfg.formats[r].width() as u64;
    let counter = cfg.counter_bits() as u64;
    let common = 6 * w(In) + w(Dt) + counter + 3 * w(N);
    match cfg.method {
        Method::Quadratic => unreachable!("the quadratic is costed by cost_bits"),
        Method::Nlerp => {
            let regs = common + 6 * w(Dl) + 3 * w(Lerp);
            let adders = 3 * w(Lerp).max(w(Dl)) + 2 * w(Mag2);
            let squares = 3 * w(Lerp) * w(Lerp);
            let rsqrt = 2 * w(Ny) * w(Ny) + w(Mag2) * w(Ny);
            let normalise = 3 * w(Lerp) * w(Ny);
            regs + adders + squares + rsqrt + normalise
        }
        Method::Recurrence => {
            let setup = w(R)
                + w(Sin2)
                + 3 * w(VecV)
                + w(Isin)
                + w(Sinp)
                + w(Cx)
                + w(Cy)
                + w(Cz)
                + w(Th)
                + 2 * w(Cos)
                + w(Sin)
                + w(Ratio)
                + 3 * w(N1);
            let regs = common + setup + 6 * w(Rn);
            let pixel = 3 * (w(Cos) * w(Rn) + w(Rn));
            regs + pixel
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_method_has_a_cost_that_grows_with_its_bits() {
        for m in Method::ALL {
            let mut a = DatapathConfig::from_frac(12, None, None, 256).unwrap();
            let mut b = DatapathConfig::from_frac(13, None, None, 256).unwrap();
            a.method = m;
            b.method = m;
            assert!(cost_bits(&b) > cost_bits(&a), "{m}");
        }
    }

    #[test]
    fn more_bits_cost_more_and_horner_costs_its_multipliers() {
        let a = DatapathConfig::from_frac(12, None, None, 256).unwrap();
        let b = DatapathConfig::from_frac(13, None, None, 256).unwrap();
        assert!(cost_bits(&b) > cost_bits(&a));
        let mut h = a.clone();
        h.iter = IterMethod::Horner;
        assert!(cost_bits(&h) > cost_bits(&a));
    }
}
