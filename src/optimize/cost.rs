//! What the optimizer minimizes: `--cost` (`crate::cost`: the bits model, or a Yosys
//! synthesis), through a [`Coster`] that synthesizes each design point at most once per run.

pub use crate::cost::{CostModel, Coster};
