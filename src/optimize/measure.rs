//! The one place the optimizer runs a design point over a workload: every measurement goes
//! through [`measure`] and [`measure_floor`], so a change of the sweep's evaluation engine is a
//! change here only.

use crate::sweep::evaluate::Prepared;
use crate::sweep::evaluate::{evaluate, evaluate_float, Stats};
use rtl_model::config::{DatapathConfig, HMethod, IterMethod};
use rtl_model::Datapath;

/// The design point's error statistics (and overflow counts) over the workload.
pub fn measure(cfg: &DatapathConfig, w: &Prepared) -> anyhow::Result<Stats> {
    let dp = Datapath::new(cfg.clone())?;
    Ok(evaluate(&dp, w))
}

/// The float algorithm's statistics (same h and iteration, nothing quantized): the error floor.
pub fn measure_floor(h: &HMethod, iter: IterMethod, w: &Prepared) -> Stats {
    evaluate_float(h, iter, w)
}
