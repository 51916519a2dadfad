//! What a design point costs, under the model `--cost` chooses: `bits` (the model's own count,
//! `sweep::cost`, no tool) or a synthesis by Yosys, `gates` (generic two-input gates and
//! flip-flops) or `lut` (iCE40 LUT4s) — `crate::area`, each design point synthesized once per
//! run (memoized) and cached on disk across runs.

use crate::area::{self, SynthArgs};
use crate::toolchain::yosys::Flow;
use anyhow::bail;
use rtl_model::config::{DatapathConfig, HMethod};
use std::collections::HashMap;
use std::sync::Mutex;

/// `--cost`: the cost model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CostModel {
    /// Register, adder, multiplier partial-product and ROM bits (see `sweep::cost`); no tool.
    #[default]
    Bits,
    /// Cells of Yosys's generic-gates flow (two-input gates, MUX, NOT, flip-flops).
    Gates,
    /// SB_LUT4 cells of Yosys's iCE40 flow.
    Lut,
}

impl CostModel {
    pub fn name(self) -> &'static str {
        match self {
            CostModel::Bits => "bits",
            CostModel::Gates => "gates",
            CostModel::Lut => "lut",
        }
    }

    /// The synthesis flow it runs, if any.
    pub fn flow(self) -> Option<Flow> {
        match self {
            CostModel::Bits => None,
            CostModel::Gates => Some(Flow::Gates),
            CostModel::Lut => Some(Flow::Lut),
        }
    }
}

/// `--cost` and the synthesis flags, defined once for `sweep` and `optimize`.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct CostArgs {
    /// Cost model: bits (register, adder, multiplier and ROM bits; no tool), gates (cells of a
    /// Yosys generic-gates synthesis) or lut (iCE40 LUT4s from Yosys). gates and lut synthesize
    /// every design point once, in parallel, cached in --cache-dir; `exact` h has no hardware.
    #[arg(long, value_enum, default_value_t)]
    pub cost: CostModel,
    #[command(flatten)]
    pub synth: SynthArgs,
}

/// Costs design points under one model, each synthesized at most once per run.
pub struct Coster {
    pub model: CostModel,
    synth: SynthArgs,
    memo: Mutex<HashMap<String, u64>>,
}

impl std::fmt::Debug for Coster {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Coster({})", self.model.name())
    }
}

impl Coster {
    /// A coster of `model` with these synthesis settings.
    pub fn of(model: CostModel, synth: &SynthArgs) -> Coster {
        Coster::new(&CostArgs {
            cost: model,
            synth: synth.clone(),
        })
    }

    pub fn new(a: &CostArgs) -> Coster {
        Coster {
            model: a.cost,
            synth: a.synth.clone(),
            memo: Mutex::new(HashMap::new()),
        }
    }

    /// The bits model (no tool).
    pub fn bits() -> Coster {
        Coster::new(&CostArgs::default())
    }

    /// Whether `cfg` can be costed: a synthesized model needs hardware, which `exact` h has
    /// not.
    pub fn check(&self, cfg: &DatapathConfig) -> anyhow::Result<()> {
        if self.model.flow().is_some() && cfg.h == HMethod::Exact {
            bail!(
                "--cost {}: --h exact has no hardware to synthesize (an ideal f64 1/sqrt): give \
                 buildable h methods (--h cheb2,cheb3 or poly:...), or --cost bits",
                self.model.name()
            );
        }
        Ok(())
    }

    /// Whether this model runs Yosys.
    pub fn synthesizes(&self) -> bool {
        self.model.flow().is_some()
    }

    /// The number that says whether a register's width is paid for at all (does widening it
    /// change the cost?): a structural question the bits model answers for every model — it
    /// counts exactly the registers and operators the RTL holds — without synthesizing one
    /// design per register.
    pub fn structural(&self, cfg: &DatapathConfig) -> u64 {
        crate::sweep::cost::cost_bits(cfg)
    }

    /// The cost that ranks uniform designs (`--frac F` everywhere) against each other: the
    /// bits cost under every model. A uniform design one fraction bit wider holds every
    /// register and operator of the narrower one, one bit wider, so its area is larger under
    /// any of the models; the cheapest uniform design meeting a target is the narrowest that
    /// does, and a synthesized model only needs to synthesize that one (not 40 designs up to
    /// `--frac 40`, whose runs take hours). (`tests/area_cli.rs` checks the answer against
    /// its next wider neighbour by synthesis.)
    pub fn uniform_rank(&self, cfg: &DatapathConfig) -> anyhow::Result<u64> {
        if self.synthesizes() {
            self.check(cfg)?;
        }
        Ok(crate::sweep::cost::cost_bits(cfg))
    }

    /// The cost of `cfg`.
    pub fn cost(&self, cfg: &DatapathConfig) -> anyhow::Result<u64> {
        let Some(flow) = self.model.flow() else {
            return Ok(crate::sweep::cost::cost_bits(cfg));
        };
        self.check(cfg)?;
        let key = cfg.to_toml_string();
        if let Some(c) = self.memo.lock().expect("lock").get(&key) {
            return Ok(*c);
        }
        let c = area::area(cfg, flow, &self.synth)?.cost();
        self.memo.lock().expect("lock").insert(key, c);
        Ok(c)
    }
}
