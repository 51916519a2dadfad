//! Word-width exploration: many design points over one workload, against slerp.

pub mod accum;
pub mod answer;
pub mod applies;
pub mod axes;
pub mod bound;
pub mod cost;
pub mod engine;
pub mod evaluate;
pub mod merge;
pub mod pareto;
pub mod plot;
pub mod row;
pub mod shard;

use crate::workload::Workload;
pub use engine::EngineOptions;
use row::PointResult;

/// Run every design point over the workload and collect the results in design-point order
/// (for callers that want them all at once; the command streams them by [`engine::run`]).
pub fn run_sweep(
    points: &[axes::Point],
    w: &dyn Workload,
    opts: EngineOptions,
) -> anyhow::Result<Vec<PointResult>> {
    let mut all = Vec::with_capacity(points.len());
    engine::run(points, w, opts, &|_| {}, &mut |block| {
        all.extend(block);
        Ok(())
    })?;
    Ok(all)
}
