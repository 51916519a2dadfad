//! Word-width exploration: many design points over one workload, against slerp.

pub mod answer;
pub mod axes;
pub mod bound;
pub mod cost;
pub mod evaluate;
pub mod pareto;
pub mod plot;
pub mod row;

use crate::workload::Prepared;
use bound::{bound_err_vec, FloatEnvelope};
use evaluate::{evaluate, evaluate_float, Stats};
use rayon::prelude::*;
use row::PointResult;
use rtl_model::config::{HMethod, IterMethod};
use rtl_model::Datapath;
use std::sync::Mutex;

/// Run every design point over the workload. `on_result` sees the results finished so far
/// (in design-point order) after each point completes, for progress and incremental output.
pub fn run_sweep(
    points: &[axes::Point],
    w: &Prepared,
    on_result: &(dyn Fn(&[PointResult]) + Sync),
) -> anyhow::Result<Vec<PointResult>> {
    // The float algorithm and its envelope depend only on (h, iter) and on h: computed once
    // each, looked up by position.
    let keys: Vec<(HMethod, IterMethod)> =
        distinct(points.iter().map(|p| (p.cfg.h.clone(), p.cfg.iter)));
    let hs: Vec<HMethod> = distinct(keys.iter().map(|(h, _)| h.clone()));
    let floors: Vec<Stats> = keys
        .par_iter()
        .map(|(h, i)| evaluate_float(h, *i, w))
        .collect();
    let envs: Vec<FloatEnvelope> = hs
        .par_iter()
        .map(|h| FloatEnvelope::new(h, w.max_angle_deg))
        .collect();

    let done: Mutex<Vec<Option<PointResult>>> = Mutex::new(vec![None; points.len()]);
    points
        .par_iter()
        .enumerate()
        .try_for_each(|(slot, p)| -> anyhow::Result<()> {
            let dp = Datapath::new(p.cfg.clone())?;
            let stats = evaluate(&dp, w);
            let key = (p.cfg.h.clone(), p.cfg.iter);
            let floor = &floors[keys.iter().position(|k| *k == key).expect("key listed")];
            let env = &envs[hs.iter().position(|h| *h == p.cfg.h).expect("h listed")];
            let result = PointResult {
                point: p.clone(),
                floor: floor.clone(),
                bound_err_vec: bound_err_vec(&p.cfg, env, w.max_angle_deg, w.max_len),
                cost_bits: cost::cost_bits(&p.cfg),
                stats,
            };
            let mut d = done.lock().expect("no panics while holding the lock");
            d[slot] = Some(result);
            let so_far: Vec<PointResult> = d.iter().flatten().cloned().collect();
            on_result(&so_far);
            Ok(())
        })?;
    Ok(done
        .into_inner()
        .expect("lock")
        .into_iter()
        .flatten()
        .collect())
}

/// The distinct items in first-seen order.
fn distinct<T: PartialEq>(items: impl Iterator<Item = T>) -> Vec<T> {
    let mut v = Vec::new();
    for x in items {
        if !v.contains(&x) {
            v.push(x);
        }
    }
    v
}
