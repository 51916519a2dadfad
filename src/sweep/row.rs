//! One output row per design point: every column of the CSV and JSON outputs.

use super::axes::Point;
use super::evaluate::Stats;
use crate::cost::CostModel;
use crate::output::flags::{yes_no, yes_no_blank};
use rtl_model::config::registers::in_csv_order;
use rtl_model::config::{Formats, NREG};
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

/// The measured and derived results of one design point, before the cross-point marks.
#[derive(Clone, Debug)]
pub struct PointResult {
    pub point: Point,
    pub stats: Stats,
    pub floor: Stats,
    pub bound_err_vec: f64,
    pub cost_bits: u64,
    /// With `--cost gates|lut`: that model and the synthesized cost.
    pub synth: Option<(CostModel, u64)>,
}

/// One design point's row. Its `fmt_` columns come from the register table, in its CSV order
/// ([`in_csv_order`]); the booleans stay typed until the row is serialized.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow {
    pub config: String,
    pub label: String,
    /// Every register's format: the `fmt_<register>` columns.
    pub formats: Formats,
    /// The datapath method (quadratic, nlerp, recurrence); h and iter are the quadratic's.
    pub method: String,
    /// The rsqrt unit of nlerp and the recurrence, `S,I` (blank for the quadratic, whose unit
    /// is its h).
    pub rsqrt: String,
    pub h: String,
    pub iter: String,
    pub rounding: String,
    pub overflow: String,
    pub cost_bits: u64,
    /// With `--cost gates|lut`: that model and the synthesized cost (column `cost_gates` or
    /// `cost_lut`, after `cost_bits`; absent under `--cost bits`).
    pub synth: Option<(CostModel, u64)>,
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
    /// Pixels whose N is the zero vector (no direction to shade with).
    pub zero_n_pixels: u64,
    pub floor_max_err_vec: f64,
    pub floor_max_err_ang_deg: f64,
    pub floor_max_err_lsb8: f64,
    /// The analytic bound (CSV `inf`, JSON `null` where a register may overflow).
    pub bound_err_vec: f64,
    pub pixels: u64,
    /// On the Pareto front of cost against max_err_vec (`yes`/`no`).
    pub pareto: bool,
    /// Against the target (`yes`/`no`); `None` (blank) without a target.
    pub meets_target: Option<bool>,
}

/// The columns in order. Written out (not derived) so that the `fmt_` columns are the table's.
impl Serialize for SweepRow {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("SweepRow", 26 + NREG)?;
        st.serialize_field("config", &self.config)?;
        st.serialize_field("label", &self.label)?;
        for reg in in_csv_order() {
            st.serialize_field(reg.column, &self.formats[reg.id].to_string())?;
        }
        st.serialize_field("method", &self.method)?;
        st.serialize_field("rsqrt", &self.rsqrt)?;
        st.serialize_field("h", &self.h)?;
        st.serialize_field("iter", &self.iter)?;
        st.serialize_field("rounding", &self.rounding)?;
        st.serialize_field("overflow", &self.overflow)?;
        st.serialize_field("cost_bits", &self.cost_bits)?;
        match self.synth {
            Some((CostModel::Gates, c)) => st.serialize_field("cost_gates", &c)?,
            Some((CostModel::Lut, c)) => st.serialize_field("cost_lut", &c)?,
            _ => {}
        }
        st.serialize_field("max_err_vec", &self.max_err_vec)?;
        st.serialize_field("mean_err_vec", &self.mean_err_vec)?;
        st.serialize_field("rms_err_vec", &self.rms_err_vec)?;
        st.serialize_field("p999_err_vec", &self.p999_err_vec)?;
        st.serialize_field("max_err_ang_deg", &self.max_err_ang_deg)?;
        st.serialize_field("max_err_len", &self.max_err_len)?;
        st.serialize_field("max_err_lsb8", &self.max_err_lsb8)?;
        st.serialize_field("overflows", &self.overflows)?;
        st.serialize_field("overflow_regs", &self.overflow_regs)?;
        st.serialize_field("zero_n_pixels", &self.zero_n_pixels)?;
        st.serialize_field("floor_max_err_vec", &self.floor_max_err_vec)?;
        st.serialize_field("floor_max_err_ang_deg", &self.floor_max_err_ang_deg)?;
        st.serialize_field("floor_max_err_lsb8", &self.floor_max_err_lsb8)?;
        st.serialize_field("bound_err_vec", &self.bound_err_vec)?;
        st.serialize_field("pixels", &self.pixels)?;
        st.serialize_field("pareto", yes_no(self.pareto))?;
        st.serialize_field("meets_target", yes_no_blank(self.meets_target))?;
        st.end()
    }
}

impl SweepRow {
    /// The cost the sweep ranks by: the synthesized one under `--cost gates|lut`, else bits.
    pub fn cost(&self) -> u64 {
        self.synth.map_or(self.cost_bits, |s| s.1)
    }
    /// The unit of [`SweepRow::cost`].
    pub fn cost_unit(&self) -> &'static str {
        self.synth.map_or("bits", |s| s.0.name())
    }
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
    let mut rows: Vec<SweepRow> = results.iter().map(|r| row(r, target)).collect();
    mark_pareto(&mut rows);
    rows
}

/// One result's row, its `pareto` mark not yet set (it depends on every other row:
/// [`mark_pareto`]). A sweep keeps this, not the result, once a block is done.
pub fn row(r: &PointResult, target: Option<Target>) -> SweepRow {
    let c = &r.point.cfg;
    SweepRow {
        config: format!("dp{:03}", r.point.index),
        label: r.point.label.clone(),
        formats: c.formats,
        method: c.method.to_string(),
        rsqrt: c.method_rsqrt().map(|u| u.to_string()).unwrap_or_default(),
        h: c.h.to_string(),
        iter: c.iter.to_string(),
        rounding: c.rounding.to_string(),
        overflow: c.overflow.to_string(),
        cost_bits: r.cost_bits,
        synth: r.synth,
        max_err_vec: r.stats.max_err_vec,
        mean_err_vec: r.stats.mean_err_vec,
        rms_err_vec: r.stats.rms_err_vec,
        p999_err_vec: r.stats.p999_err_vec,
        max_err_ang_deg: r.stats.max_err_ang_deg,
        max_err_len: r.stats.max_err_len,
        max_err_lsb8: r.stats.max_err_lsb8(),
        overflows: r.stats.overflow.total(),
        overflow_regs: r.stats.overflow.summary(),
        zero_n_pixels: r.stats.zero_n_pixels,
        floor_max_err_vec: r.floor.max_err_vec,
        floor_max_err_ang_deg: r.floor.max_err_ang_deg,
        floor_max_err_lsb8: r.floor.max_err_lsb8(),
        bound_err_vec: r.bound_err_vec,
        pixels: r.stats.pixels,
        pareto: false,
        meets_target: target.map(|t| t.met_by(&r.stats)),
    }
}

/// Mark the Pareto front of cost against max error among `rows` (in place: every row's mark
/// is rewritten).
pub fn mark_pareto(rows: &mut [SweepRow]) {
    let pts: Vec<(u64, f64)> = rows
        .iter()
        .map(|r| (r.synth.map_or(r.cost_bits, |s| s.1), r.max_err_vec))
        .collect();
    for (r, on_front) in rows.iter_mut().zip(super::pareto::pareto_front(&pts)) {
        r.pareto = on_front;
    }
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
            pareto: yes_no(r.pareto),
            meets: yes_no_blank(r.meets_target),
        }
    }
}
