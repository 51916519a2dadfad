//! Synthesized area of a design point: its RTL (from `rtl_model::back`) through a Yosys flow
//! (`crate::toolchain::yosys`), counted per stage module, registers apart from logic, each run
//! cached on disk by a digest of what determines it.

pub mod cache;
pub mod compare;
pub mod report;
pub mod settings;

use crate::toolchain::yosys::{self, Flow, Synthesis};
use anyhow::anyhow;
use rtl_model::back;
use rtl_model::config::DatapathConfig;
use rtl_model::Datapath;
pub use settings::SynthArgs;

/// The cells of one stage module.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct StageCells {
    /// The module's `rtl_model::back::Module::stage`: `setup`, `iteration`, `rsqrt`, `top`
    /// (the top only wires the stages together), or `datapath` (a single-module RTL).
    pub stage: String,
    pub module: String,
    /// Flip-flop cells (one per register bit).
    pub registers: u64,
    /// Every other cell (`lut`: LUT4, carry and block-RAM cells).
    pub logic: u64,
    /// `lut`: SB_LUT4 cells alone.
    pub luts: Option<u64>,
    /// `lut`: SB_CARRY cells alone.
    pub carries: Option<u64>,
    /// `lut`: SB_RAM40_4K block RAMs alone.
    pub brams: Option<u64>,
}

/// The area of one design point under one flow.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Area {
    pub yosys: String,
    pub flow: Flow,
    pub stages: Vec<StageCells>,
    /// Whether it came from the cache.
    #[serde(skip)]
    pub cached: bool,
}

impl Area {
    pub fn registers(&self) -> u64 {
        self.stages.iter().map(|s| s.registers).sum()
    }
    pub fn logic(&self) -> u64 {
        self.stages.iter().map(|s| s.logic).sum()
    }
    /// The number `--cost` minimizes: `gates`: every cell (gates and flip-flops); `lut`: LUT4s.
    pub fn cost(&self) -> u64 {
        match self.flow {
            Flow::Gates => self.registers() + self.logic(),
            Flow::Lut => self.stages.iter().map(|s| s.luts.unwrap_or(0)).sum(),
        }
    }

    fn from_synthesis(s: Synthesis, flow: Flow, modules: &[back::Module]) -> anyhow::Result<Area> {
        let mut stages = Vec::new();
        for m in &s.modules {
            let stage = modules
                .iter()
                .find(|b| b.name == m.module)
                .map(|b| b.stage.to_string())
                .ok_or_else(|| {
                    anyhow!("yosys reported module {}, which the RTL has not", m.module)
                })?;
            let registers = m
                .cells
                .iter()
                .filter(|(t, _)| flow.is_register(t))
                .map(|(_, n)| n)
                .sum();
            let all: u64 = m.cells.values().sum();
            let count = |c: Option<&str>| c.map(|u| m.cells.get(u).copied().unwrap_or(0));
            let brams = (flow == Flow::Lut).then(|| {
                m.cells
                    .iter()
                    .filter(|(t, _)| flow.is_ram(t))
                    .map(|(_, n)| n)
                    .sum()
            });
            stages.push(StageCells {
                stage,
                module: m.module.clone(),
                registers,
                logic: all - registers,
                luts: count(flow.unit_cell()),
                carries: count(flow.carry_cell()),
                brams,
            });
        }
        // in the emitter's module order
        stages.sort_by_key(|st| modules.iter().position(|b| b.name == st.module));
        Ok(Area {
            yosys: s.yosys,
            flow,
            stages,
            cached: false,
        })
    }
}

/// A short name of a design point for messages.
pub fn label(cfg: &DatapathConfig) -> String {
    format!(
        "design point h {} iter {} ({})",
        cfg.h,
        cfg.iter,
        rtl_model::config::RegId::ALL
            .iter()
            .map(|r| format!("{}={}", r.name(), cfg.formats[*r]))
            .collect::<Vec<_>>()
            .join(" ")
    )
}

/// The area of `cfg` under `flow`: from the cache when this RTL, flow and Yosys were
/// synthesized before, else by running Yosys (and then cached).
pub fn area(cfg: &DatapathConfig, flow: Flow, s: &SynthArgs) -> anyhow::Result<Area> {
    let what = label(cfg);
    let dp = Datapath::new(cfg.clone()).map_err(|e| anyhow!("{what}: {e}"))?;
    let modules = back::modules(&dp).map_err(|e| anyhow!("{what} has no RTL: {e}"))?;
    let sources: Vec<yosys::Source> = modules
        .iter()
        .map(|m| yosys::Source {
            name: m.file,
            text: &m.text,
        })
        .collect();
    let script = yosys::script(&sources, back::TOP, flow);
    let version = crate::toolchain::version("yosys")?;
    let key = cache::digest(&[&script, &version]);
    let dir = s.cache_dir()?;
    if let Some(syn) = cache::load(&dir, &key) {
        let mut a = Area::from_synthesis(syn, flow, &modules)?;
        a.cached = true;
        return Ok(a);
    }
    let syn = yosys::run_script(&script, flow, s.timeout(), &what)?;
    cache::store(&dir, &key, &syn)?;
    Area::from_synthesis(syn, flow, &modules)
}
