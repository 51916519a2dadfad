//! The paper's accuracy claims (SPEC §3), measured by dense sampling of the float algorithm.
//!
//! Every `measured` value is computed here; only the `paper` column is quoted from the paper.

use crate::reference::vec3::{angle_deg, norm, sub};
use crate::reference::{slerp, Coefficients, V3};
use rayon::prelude::*;
use rtl_model::config::HMethod;
use serde::Serialize;

/// The sampling grid of the measurements.
#[derive(Clone, Debug)]
pub struct Grid {
    /// Samples of r on [0, 1] for the h fits.
    pub r_samples: usize,
    /// Span angles ψ from 0 to `max_angle_deg`, inclusive.
    pub psi_samples: usize,
    pub max_angle_deg: f64,
    /// Samples of t on [0, 1], inclusive.
    pub t_samples: usize,
}

impl Default for Grid {
    fn default() -> Self {
        Grid {
            r_samples: 100_001,
            psi_samples: 901,
            max_angle_deg: 90.0,
            t_samples: 1001,
        }
    }
}

impl Grid {
    pub fn describe(&self) -> String {
        format!(
            "grid: r in [0, 1] at {} points; psi in [0, {}] deg at {} points (step {} deg); t in [0, 1] at {} points",
            self.r_samples,
            self.max_angle_deg,
            self.psi_samples,
            self.max_angle_deg / (self.psi_samples - 1) as f64,
            self.t_samples
        )
    }
}

#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct ClaimRow {
    pub id: String,
    pub claim: String,
    /// The paper's figure, empty where it gives none.
    pub paper: String,
    pub measured: f64,
    /// `yes`, `no`, or empty where the paper gives no figure.
    pub holds: String,
}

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

fn row(id: &str, claim: String, paper: Option<f64>, measured: f64) -> ClaimRow {
    ClaimRow {
        id: id.to_string(),
        claim,
        paper: paper.map(|p| p.to_string()).unwrap_or_default(),
        measured,
        holds: match paper {
            Some(p) if measured <= p => "yes".into(),
            Some(_) => "no".into(),
            None => String::new(),
        },
    }
}

/// The speed rows: a claim holds when the measured speed-up reaches the paper's.
pub fn speed_rows(r: &crate::speed::Ratios) -> Vec<ClaimRow> {
    let note = "f32, spans of 32 px; indicative built-in timing, criterion is the reference";
    let row = |id: &str, claim: &str, paper: f64, measured: f64| ClaimRow {
        id: id.into(),
        claim: format!("{claim} ({note})"),
        paper: paper.to_string(),
        measured,
        holds: if measured >= paper { "yes" } else { "no" }.into(),
    };
    vec![
        row(
            "speed_midpoint",
            "speed-up of the midpoint vector, poly h over 1/sqrt",
            PAPER_SPEED_MIDPOINT,
            r.midpoint,
        ),
        row(
            "speed_quadratic",
            "speed-up per span, Horner quadratic over lerp+normalise",
            PAPER_SPEED_QUADRATIC,
            r.quadratic,
        ),
        row(
            "speed_fdiff",
            "speed-up per span, forward differences over lerp+normalise",
            PAPER_SPEED_FDIFF,
            r.fdiff,
        ),
    ]
}

const PAPER_SPEED_MIDPOINT: f64 = 2.5;
const PAPER_SPEED_QUADRATIC: f64 = 2.8;
const PAPER_SPEED_FDIFF: f64 = 3.6;

/// The paper's figures: quoted, never used to compute anything.
const PAPER_H_CHEB2: f64 = 0.002;
const PAPER_H_CHEB3: f64 = 0.00038;
const PAPER_VEC: f64 = 0.044;
const PAPER_LEN: f64 = 0.064;

pub fn measure_claims(grid: &Grid) -> Vec<ClaimRow> {
    let mut rows = vec![
        row(
            "h_err_cheb2",
            "max |h error| of cheb2 on r in [0,1]".into(),
            Some(PAPER_H_CHEB2),
            h_fit_error(&HMethod::Cheb2, grid.r_samples),
        ),
        row(
            "h_err_cheb3",
            "max |h error| of cheb3 on r in [0,1]".into(),
            Some(PAPER_H_CHEB3),
            h_fit_error(&HMethod::Cheb3, grid.r_samples),
        ),
    ];
    let methods = [
        ("exact", HMethod::Exact),
        ("cheb2", HMethod::Cheb2),
        ("cheb3", HMethod::Cheb3),
    ];
    let errs: Vec<SpanErrors> = methods
        .iter()
        .map(|(_, h)| errors_up_to(h, grid.max_angle_deg, grid.psi_samples, grid.t_samples))
        .collect();
    let span = format!("psi <= {} deg", grid.max_angle_deg);
    for ((name, _), e) in methods.iter().zip(&errs) {
        rows.push(row(
            &format!("vec_err_{name}"),
            format!("max |N - slerp|, {name} h, {span}"),
            Some(PAPER_VEC),
            e.vec,
        ));
    }
    for ((name, _), e) in methods.iter().zip(&errs) {
        rows.push(row(
            &format!("len_err_{name}"),
            format!("max ||N| - 1|, {name} h, {span}"),
            Some(PAPER_LEN),
            e.len,
        ));
    }
    for ((name, _), e) in methods.iter().zip(&errs) {
        rows.push(row(
            &format!("ang_err_{name}"),
            format!("max angle N to slerp (deg), {name} h, {span}"),
            None,
            e.ang_deg,
        ));
    }
    rows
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

    #[test]
    fn the_claims_have_their_stable_ids() {
        let g = Grid {
            r_samples: 101,
            psi_samples: 11,
            max_angle_deg: 90.0,
            t_samples: 21,
        };
        let ids: Vec<String> = measure_claims(&g).into_iter().map(|r| r.id).collect();
        assert_eq!(
            ids,
            [
                "h_err_cheb2",
                "h_err_cheb3",
                "vec_err_exact",
                "vec_err_cheb2",
                "vec_err_cheb3",
                "len_err_exact",
                "len_err_cheb2",
                "len_err_cheb3",
                "ang_err_exact",
                "ang_err_cheb2",
                "ang_err_cheb3"
            ]
        );
    }
}
