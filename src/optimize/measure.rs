//! The one place the optimizer runs a design point over a workload: every measurement goes
//! through [`measure`] and [`measure_floor`], so a change of the sweep's evaluation engine is a
//! change here only.

use crate::reference::FloatMethod;
use crate::sweep::evaluate::Prepared;
use crate::sweep::evaluate::{evaluate, evaluate_float, Stats};
use rtl_model::config::DatapathConfig;
use rtl_model::Datapath;

/// The design point's error statistics (and overflow counts) over the workload.
pub fn measure(cfg: &DatapathConfig, w: &Prepared) -> anyhow::Result<Stats> {
    let dp = Datapath::new(cfg.clone())?;
    Ok(evaluate(&dp, w))
}

/// The float algorithm of the design point's method (the quadratic's with its h and
/// iteration; nlerp's; the recurrence's), nothing quantized: the error floor, the same one
/// `sweep` reports for that design point.
pub fn measure_floor(cfg: &DatapathConfig, w: &Prepared) -> Stats {
    evaluate_float(&FloatMethod::of(cfg), w)
}
