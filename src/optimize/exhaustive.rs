//! The exact optimum of a small space, to measure how far the descent lands from it.
//!
//! Every point with the free registers' fraction bits in `lo ..= hi` is costed (cheap: no
//! measurement), and the points are measured cheapest first, one cost level at a time (each
//! level in parallel), until a level holds a point that meets the target: that cost is the
//! optimum of the space.

use super::goal::metric;
use super::search::{Evaluator, Point};
use super::space::Fracs;
use rayon::prelude::*;
use std::collections::BTreeMap;

pub fn cheapest(ev: &Evaluator<'_>, lo: &Fracs, hi: &Fracs) -> anyhow::Result<Option<Point>> {
    let free = &ev.space.free;
    let mut by_cost: BTreeMap<u64, Vec<Fracs>> = BTreeMap::new();
    let mut f = *lo;
    'all: loop {
        if let Some(cfg) = ev.space.design(&f) {
            by_cost.entry(ev.space.cost_of(&cfg)?).or_default().push(f);
        }
        // The next point, odometer style over the free registers.
        for &r in free {
            let i = r.index();
            if f[i] < hi[i] {
                f[i] += 1;
                continue 'all;
            }
            f[i] = lo[i];
        }
        break;
    }
    for level in by_cost.values() {
        let pts: Vec<Option<Point>> = level
            .par_iter()
            .map(|f| ev.eval(f))
            .collect::<anyhow::Result<_>>()?;
        let best = pts
            .into_iter()
            .flatten()
            .filter(|p| ev.meets(p))
            .min_by(|a, b| metric(ev.target, &a.stats).total_cmp(&metric(ev.target, &b.stats)));
        if best.is_some() {
            return Ok(best);
        }
    }
    Ok(None)
}
