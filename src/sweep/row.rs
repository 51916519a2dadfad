//! One output row per design point: every column of the CSV and JSON outputs.

use super::axes::Point;
use super::evaluate::Stats;
use rtl_model::config::RegId;
use serde::Serialize;

/// The measured and derived results of one design point, before the cross-point marks.
#[derive(Clone, Debug)]
pub struct PointResult {
    pub point: Point,
    pub stats: Stats,
    pub floor: Stats,
    pub bound_err_vec: f64,
    pub cost_bits: u64,
}

#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct SweepRow {
    pub config: String,
    pub label: String,
    #[serde(rename = "fmt_N")]
    pub fmt_n: String,
    #[serde(rename = "fmt_W")]
    pub fmt_w: String,
    #[serde(rename = "fmt_D")]
    pub fmt_d: String,
    #[serde(rename = "fmt_G")]
    pub fmt_g: String,
    #[serde(rename = "fmt_P")]
    pub fmt_p: String,
    #[serde(rename = "fmt_Q")]
    pub fmt_q: String,
    pub fmt_in: String,
    pub fmt_r: String,
    pub fmt_h: String,
    pub fmt_coef: String,
    #[serde(rename = "fmt_S")]
    pub fmt_s: String,
    pub fmt_dt: String,
    pub fmt_t: String,
    #[serde(rename = "fmt_A")]
    pub fmt_a: String,
    pub h: String,
    pub iter: String,
    pub rounding: String,
    pub overflow: String,
    pub cost_bits: u64,
    pub max_err_vec: f64,
    pub mean_err_vec: f64,
    pub rms_err_vec: f64,
    pub p999_err_vec: f64,
    pub max_err_ang_deg: f64,
    pub max_err_len: f64,
    pub max_err_lsb8: f64,
    /// Total overflows over every register and pixel.
    pub overflows: u64,
    /// Per register, `REG=count` for those that overflowed (empty if none).
    pub overflow_regs: String,
    pub floor_max_err_vec: f64,
    pub floor_max_err_ang_deg: f64,
    pub floor_max_err_lsb8: f64,
    /// The analytic bound (CSV `inf`, JSON `null` where a register may overflow).
    pub bound_err_vec: f64,
    pub pixels: u64,
    /// `yes` on the Pareto front of cost against max_err_vec.
    pub pareto: String,
    /// `yes`/`no` against the target; empty without a target.
    pub meets_target: String,
}

/// What a design point must do to meet the target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Target {
    Lsb8(f64),
    AngDeg(f64),
}

impl Target {
    pub fn met_by(&self, s: &Stats) -> bool {
        match *self {
            Target::Lsb8(x) => s.max_err_lsb8() <= x,
            Target::AngDeg(x) => s.max_err_ang_deg <= x,
        }
    }
    pub fn describe(&self) -> String {
        match self {
            Target::Lsb8(x) => format!("max error <= {x} 8-bit levels"),
            Target::AngDeg(x) => format!("max angle error <= {x} deg"),
        }
    }
}

/// The rows of these results, with the Pareto front and the target marks among them.
pub fn rows(results: &[PointResult], target: Option<Target>) -> Vec<SweepRow> {
    let pts: Vec<(u64, f64)> = results
        .iter()
        .map(|r| (r.cost_bits, r.stats.max_err_vec))
        .collect();
    let front = super::pareto::pareto_front(&pts);
    results
        .iter()
        .zip(front)
        .map(|(r, on_front)| {
            let c = &r.point.cfg;
            let f = |reg: RegId| c.formats.get(reg).to_string();
            SweepRow {
                config: format!("dp{:03}", r.point.index),
                label: r.point.label.clone(),
                fmt_n: f(RegId::N),
                fmt_w: f(RegId::W),
                fmt_d: f(RegId::D),
                fmt_g: f(RegId::G),
                fmt_p: f(RegId::P),
                fmt_q: f(RegId::Q),
                fmt_in: f(RegId::In),
                fmt_r: f(RegId::R),
                fmt_h: f(RegId::H),
                fmt_coef: f(RegId::Coef),
                fmt_s: f(RegId::S),
                fmt_dt: f(RegId::Dt),
                fmt_t: f(RegId::T),
                fmt_a: f(RegId::A),
                h: c.h.to_string(),
                iter: c.iter.to_string(),
                rounding: c.rounding.to_string(),
                overflow: c.overflow.to_string(),
                cost_bits: r.cost_bits,
                max_err_vec: r.stats.max_err_vec,
                mean_err_vec: r.stats.mean_err_vec,
                rms_err_vec: r.stats.rms_err_vec,
                p999_err_vec: r.stats.p999_err_vec,
                max_err_ang_deg: r.stats.max_err_ang_deg,
                max_err_len: r.stats.max_err_len,
                max_err_lsb8: r.stats.max_err_lsb8(),
                overflows: r.stats.overflow.total(),
                overflow_regs: r.stats.overflow.summary(),
                floor_max_err_vec: r.floor.max_err_vec,
                floor_max_err_ang_deg: r.floor.max_err_ang_deg,
                floor_max_err_lsb8: r.floor.max_err_lsb8(),
                bound_err_vec: r.bound_err_vec,
                pixels: r.stats.pixels,
                pareto: if on_front { "yes" } else { "no" }.into(),
                meets_target: match target {
                    Some(t) if t.met_by(&r.stats) => "yes".into(),
                    Some(_) => "no".into(),
                    None => String::new(),
                },
            }
        })
        .collect()
}

/// The compact columns of the terminal table.
#[derive(Serialize)]
pub struct TableRow<'a> {
    pub config: &'a str,
    pub label: &'a str,
    pub cost_bits: u64,
    pub max_err_vec: f64,
    pub p999_err_vec: f64,
    pub max_lsb8: f64,
    pub max_ang_deg: f64,
    pub floor_max_err_vec: f64,
    pub bound_err_vec: String,
    pub overflows: u64,
    pub pareto: &'a str,
    pub meets: &'a str,
}

impl<'a> From<&'a SweepRow> for TableRow<'a> {
    fn from(r: &'a SweepRow) -> Self {
        TableRow {
            config: &r.config,
            label: &r.label,
            cost_bits: r.cost_bits,
            max_err_vec: r.max_err_vec,
            p999_err_vec: r.p999_err_vec,
            max_lsb8: r.max_err_lsb8,
            max_ang_deg: r.max_err_ang_deg,
            floor_max_err_vec: r.floor_max_err_vec,
            bound_err_vec: crate::output::human_f64(r.bound_err_vec),
            overflows: r.overflows,
            pareto: &r.pareto,
            meets: &r.meets_target,
        }
    }
}
