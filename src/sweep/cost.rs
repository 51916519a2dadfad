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

use rtl_model::config::{DatapathConfig, IterMethod};

pub fn cost_bits(cfg: &DatapathConfig) -> u64 {
    let f = &cfg.formats;
    let w = |fmt: rtl_model::fixed_point::Format| fmt.width() as u64;
    let coef_words = cfg.h.coefficients().map_or(0, |c| c.len() as u64);
    let counter = cfg.counter_bits() as u64;
    let common = 6 * w(f.input)
        + w(f.r)
        + w(f.h)
        + 3 * w(f.s)
        + 3 * (w(f.g) + w(f.p) + w(f.q))
        + w(f.dt)
        + counter
        + coef_words * w(f.coef);
    match cfg.iter {
        IterMethod::Fdiff => {
            let regs = common + 3 * (w(f.w) + w(f.d)) + 3 * (w(f.w) + w(f.d) + w(f.n));
            let adders = 3 * w(f.n).max(w(f.w)) + 3 * w(f.w).max(w(f.d));
            regs + adders
        }
        IterMethod::Horner => {
            let regs = common + 3 * (w(f.g) + w(f.p) + w(f.q)) + w(f.dt) + 3 * w(f.n);
            let t_mul = counter * w(f.dt);
            let a_mac = 3 * (w(f.g) * w(f.t) + w(f.p));
            let n_mac = 3 * (w(f.a) * w(f.t) + w(f.q));
            regs + t_mul + a_mac + n_mac
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
