//! The design points a comparison measures for each method: the quadratic with each of the
//! optimizer's default h methods (buildable ones only, see
//! [`crate::optimize::default_h_candidates`]), nlerp and the recurrence as they are modelled.

use rtl_model::config::{DatapathConfig, Method};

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
    for method in [Method::Nlerp, Method::Recurrence] {
        v.push(Candidate {
            method,
            variant: method.to_string(),
            base: DatapathConfig {
                method,
                ..base.clone()
            },
        });
    }
    v
}
