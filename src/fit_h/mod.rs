//! `spanshade fit-h`'s result: the float minimax fit of h, the rounded and the lattice-searched
//! coefficient words for a design point, and the paper's polynomial of the same degree in the
//! same datapath — every "max |h error|" measured the same way (see [`rtl_model::fit`]).

mod render;

pub use render::{render_fit, CsvRow};

use anyhow::anyhow;
use rtl_model::config::{DatapathConfig, HMethod, RegId, CHEB2, CHEB3};
use rtl_model::fit::lattice::{self, Measured};
use rtl_model::fit::remez::{h_ideal, horner};
use rtl_model::fit::FitSpec;
use serde::Serialize;

/// Samples of r for a float polynomial's max error (the paper's, on the fit's interval).
const FLOAT_SAMPLES: usize = 100_001;

/// One reference point of the Remez result: r and p(r) - h(r).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct Extremum {
    pub r: f64,
    pub err: f64,
}

/// The Remez exchange's evidence.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct Remez {
    pub iterations: usize,
    pub converged: bool,
    /// max |err| - min |err| over the extrema.
    pub spread: f64,
    pub extrema: Vec<Extremum>,
}

/// The paper's polynomial of the fit's degree, in the same datapath on the same interval.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct Paper {
    pub method: String,
    pub coefficients: Vec<f64>,
    /// Its float error on the interval (the paper's claim is about this, on [0, 1]).
    pub max_err_float: f64,
}

/// Everything `fit-h` reports. Field names are stable (CSV and JSON use them).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct FitReport {
    pub degree: usize,
    pub angle_max_deg: f64,
    pub r_lo: f64,
    pub exact_at_1: bool,
    pub coef_format: String,
    pub r_format: String,
    pub h_format: String,
    pub rounding: String,
    pub overflow: String,
    pub remez: Remez,
    /// max |p - h| of the float minimax polynomial on [r_lo, 1].
    pub max_err_float: f64,
    /// max |h_datapath - h| over the r words of the interval, coefficients rounded into coef.
    pub max_err_rounded: f64,
    /// The same, for the lattice-searched coefficient words.
    pub max_err_lattice: f64,
    /// The same, for the paper's polynomial of this degree (none for degrees other than 2, 3).
    pub max_err_paper: Option<f64>,
    pub paper: Option<Paper>,
    /// The lattice-searched coefficients (ascending powers; exact values of their words).
    pub coefficients: Vec<f64>,
    /// Their raw words in coef, hex.
    pub coefficient_words: Vec<String>,
    pub float_coefficients: Vec<f64>,
    pub rounded_coefficients: Vec<f64>,
    /// Whether the datapath's h(1) is exactly 1/2 with the rounded / lattice words.
    pub rounded_exact_at_1: bool,
    pub lattice_exact_at_1: bool,
    /// The r where the lattice words' error is largest.
    pub lattice_worst_r: f64,
    pub candidates: u64,
    pub r_words: u64,
    pub r_measured: u64,
    /// The result as an h method (`--h poly:...`).
    pub h_method: String,
    /// The result as a TOML line for a design point file.
    pub toml: String,
}

fn values(raw: &[i128], cfg: &DatapathConfig) -> Vec<f64> {
    let lsb = cfg.formats[RegId::Coef].lsb();
    raw.iter().map(|&w| w as f64 * lsb).collect()
}

/// max |p - h| of a float polynomial on [lo, 1], sampled.
fn float_error(c: &[f64], lo: f64) -> f64 {
    (0..FLOAT_SAMPLES)
        .map(|i| lo + (1.0 - lo) * i as f64 / (FLOAT_SAMPLES - 1) as f64)
        .map(|r| (horner(c, r) - h_ideal(r)).abs())
        .fold(0.0, f64::max)
}

/// Fit h for `spec` at design point `cfg` (its coef, r, h formats and modes).
pub fn fit_h(spec: &FitSpec, cfg: &DatapathConfig) -> anyhow::Result<FitReport> {
    let mm = spec.minimax()?;
    let fit = lattice::search(spec, &mm.coefficients, cfg)?;
    let paper = match spec.degree {
        2 => Some(("cheb2", &CHEB2[..])),
        3 => Some(("cheb3", &CHEB3[..])),
        _ => None,
    };
    let paper = paper
        .map(|(name, c)| -> anyhow::Result<(Paper, Measured)> {
            let words =
                lattice::round_words(c, cfg).map_err(|e| anyhow!("the paper's {name}: {e}"))?;
            let m = lattice::measure(spec, &words, cfg)?;
            let p = Paper {
                method: name.to_string(),
                coefficients: c.to_vec(),
                max_err_float: float_error(c, spec.r_lo()),
            };
            Ok((p, m))
        })
        .transpose()?;
    let coefficients = values(&fit.lattice.raw, cfg);
    let h_method = HMethod::Poly(coefficients.clone()).to_string();
    let f = &cfg.formats;
    let coef_fmt = f[RegId::Coef];
    Ok(FitReport {
        degree: spec.degree,
        angle_max_deg: spec.angle_max_deg,
        r_lo: spec.r_lo(),
        exact_at_1: spec.exact_at_1,
        coef_format: coef_fmt.to_string(),
        r_format: f[RegId::R].to_string(),
        h_format: f[RegId::H].to_string(),
        rounding: cfg.rounding.to_string(),
        overflow: cfg.overflow.to_string(),
        remez: Remez {
            iterations: mm.iterations,
            converged: mm.converged,
            spread: mm.spread,
            extrema: mm
                .extrema
                .iter()
                .map(|e| Extremum { r: e.r, err: e.err })
                .collect(),
        },
        max_err_float: mm.max_err,
        max_err_rounded: fit.rounded.max_err,
        max_err_lattice: fit.lattice.max_err,
        max_err_paper: paper.as_ref().map(|(_, m)| m.max_err),
        paper: paper.map(|(p, _)| p),
        coefficient_words: fit.lattice.raw.iter().map(|&w| coef_fmt.hex(w)).collect(),
        float_coefficients: mm.coefficients.clone(),
        rounded_coefficients: values(&fit.rounded.raw, cfg),
        rounded_exact_at_1: fit.rounded.exact_at_1,
        lattice_exact_at_1: fit.lattice.exact_at_1,
        lattice_worst_r: fit.lattice.worst_r,
        candidates: fit.candidates,
        r_words: fit.r_words,
        r_measured: fit.r_measured,
        toml: format!("h = \"{h_method}\""),
        h_method,
        coefficients,
    })
}
