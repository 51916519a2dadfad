//! `rtl --area`'s rows: the cells of every stage module under each flow, with the flow and
//! the Yosys version they came from.

use super::{area, Area, SynthArgs};
use crate::toolchain::yosys::Flow;
use rayon::prelude::*;
use rtl_model::config::DatapathConfig;

/// One row: one stage module under one flow, or a flow's total (`stage` = `total`).
#[derive(Clone, Debug, serde::Serialize)]
pub struct AreaRow {
    pub flow: &'static str,
    pub stage: String,
    pub module: String,
    /// Flip-flop cells.
    pub registers: u64,
    /// Every other cell (gates; or LUT4 + carry cells).
    pub logic: u64,
    /// `lut` flow: the LUT4 cells among `logic`.
    pub luts: Option<u64>,
    pub cells: u64,
    pub yosys: String,
}

fn rows_of(a: &Area) -> Vec<AreaRow> {
    let row = |stage: &str, module: &str, registers: u64, logic: u64, luts: Option<u64>| AreaRow {
        flow: a.flow.name(),
        stage: stage.to_string(),
        module: module.to_string(),
        registers,
        logic,
        luts,
        cells: registers + logic,
        yosys: a.yosys.clone(),
    };
    let mut v: Vec<AreaRow> = a
        .stages
        .iter()
        .map(|s| row(&s.stage, &s.module, s.registers, s.logic, s.luts))
        .collect();
    if a.stages.len() > 1 {
        let luts = (a.flow == Flow::Lut).then(|| a.cost());
        v.push(row("total", "", a.registers(), a.logic(), luts));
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
