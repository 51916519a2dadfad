//! `spanshade compare`: which datapath method — the paper's quadratic, nlerp or the recurrence —
//! is cheapest at given error levels on one workload, and by how much (issue #15 part 4).
//!
//! For every method it measures two kinds of design:
//! 1. **uniform** designs: each of the method's [`candidates`] (the quadratic's buildable h
//!    methods; nlerp's and the recurrence's rsqrt units) at every `--frac F` of the range, the
//!    sweep's kind of design point; the cheapest that meets a level is the uniform answer;
//! 2. the **optimizer**'s answer ([`crate::optimize`]) for that level: per-register widths,
//!    validated on an independent workload. The quadratic's optimizer chooses among the same h
//!    methods itself; nlerp and the recurrence are optimized with the rsqrt unit of their
//!    cheapest uniform answer for that level (the first candidate's where none meets it).
//!
//! A method's cost at a level is the cheaper of the two (the report says which); the ratio is
//! against the cheapest method at that level. Costs are the `bits` model; every measurement
//! counts overflows, and a design that overflows does not meet any level.

pub mod candidates;
pub mod plot;

use crate::cost::{CostModel, Coster};
use crate::optimize::goal::meets;
use crate::optimize::measure::{measure, measure_floor};
use crate::optimize::{self, StepInfo};
use crate::sweep::evaluate::Prepared;
use crate::sweep::row::Target;
use candidates::Candidate;
use rayon::prelude::*;
use rtl_model::config::{Formats, Method};
use serde::Serialize;

/// What to compare.
#[derive(Clone, Debug)]
pub struct Request {
    /// 8-bit levels, each a target.
    pub levels: Vec<f64>,
    /// The uniform designs' fraction bits.
    pub fracs: Vec<u32>,
    pub candidates: Vec<Candidate>,
    /// Also run the optimizer per method and level.
    pub optimize: bool,
}

/// One uniform design point, measured.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct UniformPoint {
    pub method: String,
    /// The quadratic's h, or nlerp's / the recurrence's rsqrt unit.
    pub variant: String,
    pub frac: u32,
    pub cost_bits: u64,
    pub max_err_lsb8: f64,
    pub overflows: u64,
    /// The method's float algorithm (nothing quantized) on this workload.
    pub floor_lsb8: f64,
}

/// The optimizer's answer for one method at one level.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Optimized {
    pub method: String,
    pub level: f64,
    pub variant: String,
    pub cost_bits: u64,
    pub search_max_lsb8: f64,
    pub validation_max_lsb8: f64,
}

/// One method at one level: the uniform answer, the optimizer's, the cheaper.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct LevelRow {
    pub level: f64,
    pub method: String,
    /// The cheapest uniform design that meets the level: its variant, `--frac`, cost, error.
    pub uniform_variant: Option<String>,
    pub uniform_frac: Option<u32>,
    pub uniform_cost: Option<u64>,
    pub uniform_max_lsb8: Option<f64>,
    /// The optimizer's answer: its variant, cost, and max error on the search and validation
    /// workloads.
    pub optimized_variant: Option<String>,
    pub optimized_cost: Option<u64>,
    pub optimized_max_lsb8: Option<f64>,
    pub optimized_validation_lsb8: Option<f64>,
    /// The cheaper of the two, and which (`uniform`, `optimize`, or `not met`).
    pub cost: Option<u64>,
    pub how: String,
    /// This method's cost over the cheapest method's at this level.
    pub ratio_to_cheapest: Option<f64>,
    /// The lowest float floor over the method's variants (the level is out of reach below it).
    pub floor_lsb8: f64,
    /// Why the optimizer gave no answer (empty where it did, or was not run).
    pub note: String,
}

/// The whole comparison on one workload.
#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    pub workload: String,
    pub max_angle_deg: f64,
    pub rows: Vec<LevelRow>,
    pub uniform: Vec<UniformPoint>,
    pub optimized: Vec<Optimized>,
}

/// Run the comparison on `search_w` (optimizer answers validated on `validation_w`).
pub fn compare(
    req: &Request,
    search_w: &Prepared,
    validation_w: &Prepared,
    on_step: &(dyn Fn(&str) + Sync),
) -> anyhow::Result<Comparison> {
    let coster = Coster::bits();
    let floors: Vec<f64> = req
        .candidates
        .par_iter()
        .map(|c| measure_floor(&c.base, search_w).max_err_lsb8())
        .collect();
    let jobs: Vec<(usize, u32)> = (0..req.candidates.len())
        .flat_map(|i| req.fracs.iter().map(move |&f| (i, f)))
        .collect();
    on_step(&format!("{} uniform design points", jobs.len()));
    let measured: Vec<Option<(UniformPoint, crate::sweep::evaluate::Stats)>> = jobs
        .par_iter()
        .map(|&(i, frac)| {
            let c = &req.candidates[i];
            let mut cfg = c.base.clone();
            let Ok(f) = Formats::from_frac(frac, None, None, cfg.max_len) else {
                return Ok(None);
            };
            cfg.formats = f;
            if cfg.validate().is_err() {
                return Ok(None);
            }
            let stats = match measure(&cfg, search_w) {
                Ok(s) => s,
                // a design point the model cannot build (an intermediate past 128 bits)
                Err(_) => return Ok(None),
            };
            Ok(Some((
                UniformPoint {
                    method: c.method.to_string(),
                    variant: c.variant.clone(),
                    frac,
                    cost_bits: coster.cost(&cfg)?,
                    max_err_lsb8: stats.max_err_lsb8(),
                    overflows: stats.overflow.total(),
                    floor_lsb8: floors[i],
                },
                stats,
            )))
        })
        .collect::<anyhow::Result<_>>()?;
    let measured: Vec<(UniformPoint, crate::sweep::evaluate::Stats)> =
        measured.into_iter().flatten().collect();

    let methods: Vec<Method> = Method::ALL
        .into_iter()
        .filter(|m| req.candidates.iter().any(|c| c.method == *m))
        .collect();
    let mut rows = Vec::new();
    let mut optimized = Vec::new();
    for &level in &req.levels {
        let t = Target::Lsb8(level);
        for &m in &methods {
            let name = m.to_string();
            let uni = measured
                .iter()
                .filter(|(p, s)| p.method == name && meets(t, s))
                .map(|(p, _)| p)
                .min_by_key(|p| (p.cost_bits, p.frac));
            let floor = req
                .candidates
                .iter()
                .zip(&floors)
                .filter(|(c, _)| c.method == m)
                .map(|(_, f)| *f)
                .fold(f64::INFINITY, f64::min);
            let mut row = LevelRow {
                level,
                method: name.clone(),
                uniform_variant: uni.map(|p| p.variant.clone()),
                uniform_frac: uni.map(|p| p.frac),
                uniform_cost: uni.map(|p| p.cost_bits),
                uniform_max_lsb8: uni.map(|p| p.max_err_lsb8),
                optimized_variant: None,
                optimized_cost: None,
                optimized_max_lsb8: None,
                optimized_validation_lsb8: None,
                cost: None,
                how: String::new(),
                ratio_to_cheapest: None,
                floor_lsb8: floor,
                note: String::new(),
            };
            if req.optimize {
                if floor > level {
                    row.note = format!("below the float floor ({floor:.3} levels)");
                } else {
                    on_step(&format!("optimize {name} for {level} levels"));
                    let base = uni
                        .and_then(|p| {
                            req.candidates
                                .iter()
                                .find(|c| c.method == m && c.variant == p.variant)
                        })
                        .or_else(|| req.candidates.iter().find(|c| c.method == m))
                        .expect("a method with candidates");
                    match optimize_one(&base.base, m, t, search_w, validation_w) {
                        Ok(o) => {
                            let variant = if m.is_quadratic() {
                                o.summary.h.clone().unwrap_or_default()
                            } else {
                                base.variant.clone()
                            };
                            row.optimized_variant = Some(variant.clone());
                            row.optimized_cost = Some(o.summary.cost);
                            row.optimized_max_lsb8 = Some(o.summary.search_max_lsb8);
                            row.optimized_validation_lsb8 = Some(o.summary.validation_max_lsb8);
                            optimized.push(Optimized {
                                method: name.clone(),
                                level,
                                variant,
                                cost_bits: o.summary.cost,
                                search_max_lsb8: o.summary.search_max_lsb8,
                                validation_max_lsb8: o.summary.validation_max_lsb8,
                            });
                        }
                        Err(e) => row.note = first_clause(&e.to_string()),
                    }
                }
            }
            (row.cost, row.how) = match (row.uniform_cost, row.optimized_cost) {
                (Some(u), Some(o)) if o < u => (Some(o), "optimize".into()),
                (Some(u), _) => (Some(u), "uniform".into()),
                (None, Some(o)) => (Some(o), "optimize".into()),
                (None, None) => (None, "not met".into()),
            };
            rows.push(row);
        }
        let cheapest = rows
            .iter()
            .filter(|r| r.level == level)
            .filter_map(|r| r.cost)
            .min();
        for r in rows.iter_mut().filter(|r| r.level == level) {
            r.ratio_to_cheapest = r.cost.zip(cheapest).map(|(c, m)| c as f64 / m as f64);
        }
    }
    Ok(Comparison {
        workload: search_w.description.clone(),
        max_angle_deg: search_w.max_angle_deg,
        rows,
        uniform: measured.into_iter().map(|(p, _)| p).collect(),
        optimized,
    })
}

/// The optimizer on one method and level (the quadratic chooses its own h).
fn optimize_one(
    base: &rtl_model::config::DatapathConfig,
    m: Method,
    t: Target,
    search_w: &Prepared,
    validation_w: &Prepared,
) -> anyhow::Result<optimize::Outcome> {
    let req = optimize::Request {
        base: base.clone(),
        h_candidates: if m.is_quadratic() {
            Vec::new()
        } else {
            vec![base.h.clone()]
        },
        guard_w: None,
        guard_d: None,
        pinned: Vec::new(),
        keep_base: false,
        free: None,
        target: t,
        cost: CostModel::Bits,
        synth: Default::default(),
    };
    optimize::optimize(&req, search_w, validation_w, &|_: StepInfo| {})
}

/// An optimizer error's first clause (the reason, without the advice after the colon).
fn first_clause(e: &str) -> String {
    e.split(": ").next().unwrap_or(e).to_string()
}
