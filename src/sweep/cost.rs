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

use rtl_model::config::{DatapathConfig, IterMethod, RegId};

pub fn cost_bits(cfg: &DatapathConfig) -> u64 {
    use RegId::*;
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
