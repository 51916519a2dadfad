//! The accuracy rows: each paper figure beside the value measured on the sampling grid.

use super::{ClaimRow, Grid};
use crate::reference::errors::{errors_up_to, h_fit_error, SpanErrors};
use rtl_model::config::HMethod;

fn row(id: &str, claim: String, paper: Option<f64>, measured: f64) -> ClaimRow {
    ClaimRow {
        id: id.to_string(),
        claim,
        paper: paper.map(|p| p.to_string()).unwrap_or_default(),
        measured,
        holds: paper.map(|p| measured <= p),
    }
}

/// The paper's figures: quoted, never used to compute anything.
const PAPER_H_CHEB2: f64 = 0.002;
const PAPER_H_CHEB3: f64 = 0.00038;
const PAPER_VEC: f64 = 0.044;
const PAPER_LEN: f64 = 0.064;

pub fn measure_claims(grid: &Grid) -> Vec<ClaimRow> {
    let mut rows = vec![
        row(
            "h_err_cheb2",
            "max |h error| of cheb2, r in [0,1]".into(),
            Some(PAPER_H_CHEB2),
            h_fit_error(&HMethod::Cheb2, grid.r_samples),
        ),
        row(
            "h_err_cheb3",
            "max |h error| of cheb3, r in [0,1]".into(),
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
    for ((name, _), e) in methods.iter().zip(&errs) {
        rows.push(row(
            &format!("vec_err_{name}"),
            format!("max |N - slerp|, {name} h"),
            Some(PAPER_VEC),
            e.vec,
        ));
    }
    for ((name, _), e) in methods.iter().zip(&errs) {
        rows.push(row(
            &format!("len_err_{name}"),
            format!("max ||N| - 1|, {name} h"),
            Some(PAPER_LEN),
            e.len,
        ));
    }
    for ((name, _), e) in methods.iter().zip(&errs) {
        rows.push(row(
            &format!("ang_err_{name}"),
            format!("max angle to slerp (deg), {name} h"),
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
