//! What the optimizer minimizes. One function, [`cost`], so that other cost models (gates,
//! LUTs from a synthesis tool) plug in here without touching the search.

use rtl_model::config::DatapathConfig;

/// `--cost`: the cost model the search minimizes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CostModel {
    /// Register bits plus the per-pixel loop's adder bits (see `sweep::cost`).
    #[default]
    Bits,
}

impl CostModel {
    pub fn name(self) -> &'static str {
        match self {
            CostModel::Bits => "bits",
        }
    }
}

/// The cost of a design point under `model`.
pub fn cost(model: CostModel, cfg: &DatapathConfig) -> u64 {
    match model {
        CostModel::Bits => crate::sweep::cost::cost_bits(cfg),
    }
}
