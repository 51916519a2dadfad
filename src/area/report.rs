//! `rtl --area`'s rows: the cells of every stage module under each flow, with the flow and
//! the Yosys version they came from.

use super::{area, Area, StageCells, SynthArgs};
use crate::toolchain::yosys::Flow;
use rayon::prelude::*;
use rtl_model::config::DatapathConfig;

/// One row: one stage module under one flow, or a flow's total (`stage` = `total`, module
/// empty). The field names are the CSV/JSON columns: stable.
#[derive(Clone, Debug, serde::Serialize)]
pub struct AreaRow {
    pub flow: &'static str,
    /// The module's stage (`setup`, `iteration`, `rsqrt`, `top`, `datapath`) or `total`.
    pub stage: String,
    pub module: String,
    /// Flip-flop cells.
    pub registers: u64,
    /// Every other cell (gates; or LUT4 + carry + block-RAM cells).
    pub logic: u64,
    /// `lut` flow: the SB_LUT4 cells among `logic`.
    pub luts: Option<u64>,
    /// `lut` flow: the SB_CARRY cells among `logic`.
    pub carries: Option<u64>,
    /// `lut` flow: the SB_RAM40_4K block RAMs among `logic`.
    pub brams: Option<u64>,
    /// registers + logic.
    pub cells: u64,
    pub yosys: String,
}

fn sum(v: &[StageCells], f: impl Fn(&StageCells) -> Option<u64>) -> Option<u64> {
    v.iter().map(f).sum()
}

fn rows_of(a: &Area) -> Vec<AreaRow> {
    let row = |stage: &str, module: &str, s: &StageCells| AreaRow {
        flow: a.flow.name(),
        stage: stage.to_string(),
        module: module.to_string(),
        registers: s.registers,
        logic: s.logic,
        luts: s.luts,
        carries: s.carries,
        brams: s.brams,
        cells: s.registers + s.logic,
        yosys: a.yosys.clone(),
    };
    let mut v: Vec<AreaRow> = a
        .stages
        .iter()
        .map(|s| row(&s.stage, &s.module, s))
        .collect();
    if a.stages.len() > 1 {
        let total = StageCells {
            stage: "total".into(),
            module: String::new(),
            registers: a.registers(),
            logic: a.logic(),
            luts: sum(&a.stages, |s| s.luts),
            carries: sum(&a.stages, |s| s.carries),
            brams: sum(&a.stages, |s| s.brams),
        };
        v.push(row("total", "", &total));
    }
    v
}

/// The area of `cfg` under each of `flows` (synthesized in parallel, or from the cache).
pub fn area_rows(
    cfg: &DatapathConfig,
    flows: &[Flow],
    s: &SynthArgs,
) -> anyhow::Result<Vec<AreaRow>> {
    let areas: Vec<anyhow::Result<Area>> = flows.par_iter().map(|f| area(cfg, *f, s)).collect();
    let mut rows = Vec::new();
    for a in areas {
        rows.extend(rows_of(&a?));
    }
    Ok(rows)
}

/// What each flow ran, for the record printed beside the numbers.
pub fn flow_notes(flows: &[Flow]) -> Vec<String> {
    flows
        .iter()
        .map(|f| {
            format!(
                "flow {}: {}",
                f.name(),
                f.commands(rtl_model::back::TOP)
                    .trim_end()
                    .replace('\n', "; ")
            )
        })
        .collect()
}
