//! The design points a comparison measures for each method: the quadratic with each of the
//! optimizer's default h methods (buildable ones only, see
//! [`crate::optimize::default_h_candidates`]), nlerp and the recurrence with each of a few
//! rsqrt units ([`NLERP_RSQRT`], [`RECURRENCE_RSQRT`]).

use rtl_model::config::{DatapathConfig, Method};
use rtl_model::units::rsqrt::Rsqrt;

const fn unit(seed_bits: u32, iters: u32) -> Rsqrt {
    Rsqrt { seed_bits, iters }
}

/// nlerp's per-pixel units: one Newton step (each step is unrolled per pixel, so a second one
/// costs its multipliers again while its error, 2^-22, is far below the levels compared); a
/// 4-, 5- or 6-bit seed (a 4-bit seed's floor is 1.17 levels at 30 deg, 6 bits reach nlerp's
/// own floor).
pub const NLERP_RSQRT: [Rsqrt; 3] = [unit(4, 1), unit(5, 1), unit(6, 1)];
/// The recurrence's setup unit is iterative (one Newton datapath, I is setup clocks), so two
/// steps cost no more hardware than one: 4-, 5- and 6-bit seeds with two steps.
pub const RECURRENCE_RSQRT: [Rsqrt; 3] = [unit(4, 2), unit(5, 2), unit(6, 2)];

/// One method with one choice of its unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    pub method: Method,
    /// The quadratic's h, or the other methods' unit choice, as reports name it.
    pub variant: String,
    /// The design point but for its formats (which the comparison sets).
    pub base: DatapathConfig,
}

/// The candidates for spans up to `max_angle_deg` and `max_len` pixels.
pub fn candidates(max_angle_deg: f64, max_len: u32) -> Vec<Candidate> {
    let base = DatapathConfig {
        max_len,
        ..DatapathConfig::default()
    };
    let mut v: Vec<Candidate> = crate::optimize::default_h_candidates(max_angle_deg)
        .into_iter()
        .map(|h| Candidate {
            method: Method::Quadratic,
            variant: h.to_string(),
            base: DatapathConfig { h, ..base.clone() },
        })
        .collect();
    for (method, units) in [
        (Method::Nlerp, NLERP_RSQRT),
        (Method::Recurrence, RECURRENCE_RSQRT),
    ] {
        for u in units {
            v.push(Candidate {
                method,
                variant: format!("rsqrt {u}"),
                base: DatapathConfig {
                    method,
                    rsqrt: Some(u),
                    ..base.clone()
                },
            });
        }
    }
    v
}
