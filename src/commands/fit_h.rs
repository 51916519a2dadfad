//! `spanshade fit-h`: design h's polynomial for the unit (float minimax by the Remez exchange,
//! then the best coefficient words of `coef` under the datapath's Horner rounding).

use crate::design::DesignArgs;
use crate::fit_h::{fit_h, render_fit};
use crate::output::OutputFormat;
use anyhow::{anyhow, bail};
use rtl_model::config::RegId;
use rtl_model::fit::{FitSpec, MAX_DEGREE};
use rtl_model::fixed_point::Format;

#[derive(clap::Args, Debug)]
pub struct FitHArgs {
    /// Degree of the polynomial, 1 to 8.
    #[arg(long, value_name = "N")]
    pub degree: i64,
    /// The largest span angle: the fit is on r in [cos(DEG), 1], 0 < DEG < 180.
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 90.0,
        allow_negative_numbers = true
    )]
    pub angle_max: f64,
    /// h(1) = 1/2 exactly (parallel normals shade exactly): fits p(r) = 1/2 + (r - 1)·q(r).
    #[arg(long)]
    pub exact_at_1: bool,
    /// Format of the coefficient words [default: the design point's coef].
    #[arg(long, value_name = "FMT")]
    pub coef: Option<Format>,
    /// The design point whose r and h formats, rounding and overflow the Horner steps use
    /// (its h method is not used: fit-h makes one).
    #[command(flatten)]
    pub design: DesignArgs,
    /// Output: a report (table), one CSV row, or JSON (an array of one object); fields
    /// max_err_float, max_err_rounded, max_err_lattice, max_err_paper, coefficients.
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
}

pub fn run(a: FitHArgs) -> anyhow::Result<()> {
    if a.design.h.is_some() {
        bail!("--h: fit-h designs h itself; give --degree, --angle-max, --exact-at-1 and --coef");
    }
    if !(1..=MAX_DEGREE as i64).contains(&a.degree) {
        bail!(
            "--degree {}: fit-h fits degrees 1 to {MAX_DEGREE}",
            a.degree
        );
    }
    let spec = FitSpec::new(a.degree as usize, a.angle_max, a.exact_at_1)
        .map_err(|e| anyhow!("--angle-max {}: {e}", a.angle_max))?;
    let mut cfg = a.design.resolve()?;
    if let Some(f) = a.coef {
        cfg.formats.set(RegId::Coef, f);
        cfg.validate().map_err(|e| anyhow!("--coef {f}: {e}"))?;
    }
    let coef_flag = a.coef.map_or_else(
        || format!("coef {}", cfg.formats[RegId::Coef]),
        |f| format!("--coef {f}"),
    );
    let report = fit_h(&spec, &cfg).map_err(|e| anyhow!("{coef_flag}: {e}"))?;
    if !report.remez.converged {
        crate::output::stdout::note(&format!(
            "warning: the Remez exchange did not level the error (spread {:e})",
            report.remez.spread
        ));
    }
    super::print_bytes(&render_fit(a.format, &report)?)
}
