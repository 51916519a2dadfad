//! `fit-h`'s three output forms: a report for a reader (table), one flat CSV row, or JSON
//! (the whole [`FitReport`], as the one object of an array).

use super::FitReport;
use crate::output::{human_f64, render, OutputFormat};
use serde::Serialize;

/// The CSV row: the report's scalar fields; `coefficients` is the `c0,c1,...` list.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct CsvRow {
    pub degree: usize,
    pub angle_max_deg: f64,
    pub exact_at_1: bool,
    pub coef_format: String,
    pub r_format: String,
    pub h_format: String,
    pub rounding: String,
    pub remez_iterations: usize,
    pub remez_converged: bool,
    pub remez_spread: f64,
    pub max_err_float: f64,
    pub max_err_rounded: f64,
    pub max_err_lattice: f64,
    pub max_err_paper: Option<f64>,
    pub paper_method: Option<String>,
    pub lattice_exact_at_1: bool,
    pub r_words: u64,
    pub coefficients: String,
}

impl CsvRow {
    pub fn new(r: &FitReport) -> CsvRow {
        CsvRow {
            degree: r.degree,
            angle_max_deg: r.angle_max_deg,
            exact_at_1: r.exact_at_1,
            coef_format: r.coef_format.clone(),
            r_format: r.r_format.clone(),
            h_format: r.h_format.clone(),
            rounding: r.rounding.clone(),
            remez_iterations: r.remez.iterations,
            remez_converged: r.remez.converged,
            remez_spread: r.remez.spread,
            max_err_float: r.max_err_float,
            max_err_rounded: r.max_err_rounded,
            max_err_lattice: r.max_err_lattice,
            max_err_paper: r.max_err_paper,
            paper_method: r.paper.as_ref().map(|p| p.method.clone()),
            lattice_exact_at_1: r.lattice_exact_at_1,
            r_words: r.r_words,
            coefficients: r
                .coefficients
                .iter()
                .map(|c| c.to_string())
                .collect::<Vec<_>>()
                .join(","),
        }
    }
}

#[derive(Serialize)]
struct ExtremumRow {
    r: f64,
    #[serde(rename = "p(r) - h(r)")]
    err: String,
}

#[derive(Serialize)]
struct ErrorRow {
    polynomial: String,
    #[serde(rename = "max |h error|")]
    max_err: f64,
    measured: String,
}

/// r's low end: as given where short (0, 0.5), else 6 digits.
fn short(v: f64) -> String {
    let s = v.to_string();
    if s.len() <= 8 {
        s
    } else {
        human_f64(v)
    }
}

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

fn table(r: &FitReport) -> anyhow::Result<Vec<u8>> {
    let mut out = String::new();
    out += &format!(
        "h(r) = 1/sqrt(2(1 + r)), degree {}, r in [{}, 1] (psi_max {} deg){}\n",
        r.degree,
        short(r.r_lo),
        r.angle_max_deg,
        if r.exact_at_1 { ", h(1) = 1/2" } else { "" }
    );
    out += &format!(
        "datapath: coef {}, r {}, h {}, rounding {}, overflow {}\n\n",
        r.coef_format, r.r_format, r.h_format, r.rounding, r.overflow
    );
    out += &format!(
        "Remez exchange: {} after {} iterations;\n\
         equioscillation at {} points (|err| spread {}):\n",
        if r.remez.converged {
            "converged"
        } else {
            "NOT converged"
        },
        r.remez.iterations,
        r.remez.extrema.len(),
        human_f64(r.remez.spread)
    );
    let ext: Vec<ExtremumRow> = r
        .remez
        .extrema
        .iter()
        .map(|e| ExtremumRow {
            r: e.r,
            err: format!("{:+.6e}", e.err),
        })
        .collect();
    out += &String::from_utf8(render(OutputFormat::Table, &ext)?)?;
    let on = "datapath";
    let mut rows = vec![
        ErrorRow {
            polynomial: "float minimax".into(),
            max_err: r.max_err_float,
            measured: format!("float, on [{}, 1]", short(r.r_lo)),
        },
        ErrorRow {
            polynomial: format!("rounded into {}", r.coef_format),
            max_err: r.max_err_rounded,
            measured: on.into(),
        },
        ErrorRow {
            polynomial: "lattice-searched".into(),
            max_err: r.max_err_lattice,
            measured: on.into(),
        },
    ];
    if let (Some(p), Some(e)) = (&r.paper, r.max_err_paper) {
        rows.push(ErrorRow {
            polynomial: format!("paper {}", p.method),
            max_err: e,
            measured: format!("{on} (float {})", human_f64(p.max_err_float)),
        });
    }
    out.push('\n');
    out += &String::from_utf8(render(OutputFormat::Table, &rows)?)?;
    out += &format!(
        "datapath: the setup stage's Horner steps at {} r words of the interval,\n\
         against the ideal h of each word; the lattice search scored {} candidates\n",
        r.r_measured, r.candidates
    );
    if r.r_measured < r.r_words {
        out += &format!(
            "(r has {} words in the interval: every {}th was measured)\n",
            r.r_words,
            r.r_words.div_ceil(r.r_measured)
        );
    }
    if r.exact_at_1 {
        out += &format!(
            "datapath h(1) = 1/2 exactly: rounded {}, lattice {}\n",
            yes(r.rounded_exact_at_1),
            yes(r.lattice_exact_at_1)
        );
    }
    out += &format!(
        "\n--h {}\n\n# TOML, for a design point file (coef {}):\n{}\n",
        r.h_method, r.coef_format, r.toml
    );
    Ok(out.into_bytes())
}

/// The report in `format`.
pub fn render_fit(format: OutputFormat, r: &FitReport) -> anyhow::Result<Vec<u8>> {
    match format {
        OutputFormat::Table => table(r),
        OutputFormat::Csv => render(format, &[CsvRow::new(r)]),
        // an array of one object, as every command's JSON
        OutputFormat::Json => render(format, std::slice::from_ref(r)),
    }
}
