//! Word-width exploration: many design points over one workload, against slerp.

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
use std::collections::HashMap;
use std::sync::Mutex;

/// Run every design point over the workload. `on_result` sees the results finished so far
/// (in design-point order) after each point completes, for progress and incremental output.
pub fn run_sweep(
    points: &[axes::Point],
    w: &Prepared,
    on_result: &(dyn Fn(&[PointResult]) + Sync),
) -> anyhow::Result<Vec<PointResult>> {
    // The float algorithm and its envelope depend only on (h, iter) and h: computed once each.
    let mut keys: Vec<(HMethod, IterMethod)> = Vec::new();
    for p in points {
        let k = (p.cfg.h.clone(), p.cfg.iter);
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    let floors: Vec<Stats> = keys
        .par_iter()
        .map(|(h, i)| evaluate_float(h, *i, w))
        .collect();
    let mut hs: Vec<HMethod> = Vec::new();
    for (h, _) in &keys {
        if !hs.contains(h) {
            hs.push(h.clone());
        }
    }
    let envs: Vec<FloatEnvelope> = hs
        .par_iter()
        .map(|h| FloatEnvelope::new(h, w.max_angle_deg))
        .collect();
    let floor_of: HashMap<String, &Stats> = keys
        .iter()
        .zip(&floors)
        .map(|((h, i), s)| (format!("{h}/{i}"), s))
        .collect();

    let done: Mutex<Vec<Option<PointResult>>> = Mutex::new(vec![None; points.len()]);
    points.par_iter().try_for_each(|p| -> anyhow::Result<()> {
        let dp = Datapath::new(p.cfg.clone())?;
        let stats = evaluate(&dp, w);
        let env = &envs[hs.iter().position(|h| *h == p.cfg.h).expect("h listed")];
        let result = PointResult {
            point: p.clone(),
            floor: (*floor_of[&format!("{}/{}", p.cfg.h, p.cfg.iter)]).clone(),
            bound_err_vec: bound_err_vec(&p.cfg, env, w.max_angle_deg, w.max_len),
            cost_bits: cost::cost_bits(&p.cfg),
            stats,
        };
        let mut d = done.lock().expect("no panics while holding the lock");
        d[points
            .iter()
            .position(|q| q.index == p.index)
            .expect("own point")] = Some(result);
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
