//! The speed rows: the paper's speed-ups beside the built-in timing's (indicative; criterion,
//! `cargo bench --bench paper`, is the reference).

use super::ClaimRow;
use crate::speed::Ratios;

/// How the speed rows were measured, said once under a table ([`speed_rows`] mark each claim
/// "indicative").
pub const SPEED_NOTE: &str =
    "speed rows: f32, spans of 32 px, a short built-in timing (indicative);
the reference is criterion: cargo bench --bench paper";

/// The speed rows: a claim holds when the measured speed-up reaches the paper's.
pub fn speed_rows(r: &Ratios) -> Vec<ClaimRow> {
    let row = |id: &str, claim: &str, paper: f64, measured: f64| ClaimRow {
        id: id.into(),
        claim: format!("{claim} (indicative)"),
        paper: paper.to_string(),
        measured,
        holds: Some(measured >= paper),
    };
    vec![
        row(
            "speed_midpoint",
            "speed-up of the midpoint, poly h over 1/sqrt",
            PAPER_SPEED_MIDPOINT,
            r.midpoint,
        ),
        row(
            "speed_quadratic",
            "speed-up per span, Horner over lerp+normalise",
            PAPER_SPEED_QUADRATIC,
            r.quadratic,
        ),
        row(
            "speed_fdiff",
            "speed-up per span, fdiff over lerp+normalise",
            PAPER_SPEED_FDIFF,
            r.fdiff,
        ),
    ]
}

const PAPER_SPEED_MIDPOINT: f64 = 2.5;
const PAPER_SPEED_QUADRATIC: f64 = 2.8;
const PAPER_SPEED_FDIFF: f64 = 3.6;
