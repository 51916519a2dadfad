//! One span from the command line (`--nl`, `--np`, `--len`), as `span` and `trace` take it.

use super::SpanF64;
use crate::design::parse_vec3;
use crate::reference::vec3::{dot, norm, scale};
use anyhow::bail;
use rtl_model::config::HMethod;

/// The span, and notes for the user (a normal that was not unit length, a span wider than
/// the Chebyshev fit).
pub struct OneSpan {
    pub span: SpanF64,
    pub notes: Vec<String>,
}

/// Normalise the end normals and check the span makes sense for `h`.
pub fn one_span(nl: &str, np: &str, len: u32, h: &HMethod) -> anyhow::Result<OneSpan> {
    let mut notes = Vec::new();
    let mut ends = [[0.0; 3]; 2];
    for (k, (flag, text)) in [("--nl", nl), ("--np", np)].into_iter().enumerate() {
        let v = parse_vec3(flag, text)?;
        // Scaled by its largest component first, so that squaring neither overflows (1e300)
        // nor underflows (1e-300): any finite, nonzero vector has a direction.
        let big = v.iter().fold(0.0f64, |m, c| m.max(c.abs()));
        if big == 0.0 {
            bail!("{flag} `{text}`: a zero vector has no direction");
        }
        let u = v.map(|c| c / big);
        let n = norm(u);
        let len = big * n; // may be inf for the note; the direction is exact either way
        if (len - 1.0).abs() > 1e-12 {
            notes.push(format!(
                "note: {flag} was not unit length (|v| = {len:e}); normalised"
            ));
        }
        ends[k] = scale(u, 1.0 / n);
    }
    let r = dot(ends[0], ends[1]);
    if r <= -1.0 + 1e-12 && *h == HMethod::Exact {
        bail!("--nl and --np are antiparallel: the exact midpoint h = 1/sqrt(2(1 + r)) is infinite at r = -1");
    }
    if r < 0.0 {
        notes.push(format!(
            "warning: the span is {:.2} degrees wide, outside the Chebyshev fit (r in [0, 1], up to 90 degrees)",
            r.clamp(-1.0, 1.0).acos().to_degrees()
        ));
    }
    Ok(OneSpan {
        span: SpanF64 {
            nl: ends[0],
            np: ends[1],
            len,
        },
        notes,
    })
}
