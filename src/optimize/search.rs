//! The descent: one fraction bit at a time, in the style of the max−1-bit word-length methods.
//!
//! From the start design, each step tries taking one fraction bit from every free register
//! (the candidates measured in parallel) and keeps the move with the largest cost saving that
//! still meets the target (ties: the smaller error, then the earlier register). When no
//! removal is left, one level of look-ahead tries every pair "one bit back into register i,
//! one bit out of register j" that costs less than the current design; the best that meets
//! the target is taken and the descent resumes. It stops when neither finds a move. Every
//! choice is a pure function of the measurements, which are identical at any thread count, so
//! the answer is deterministic.

use super::goal::{meets, metric};
use super::measure::measure;
use super::space::{Fracs, Space, MIN_FRAC};
use crate::sweep::evaluate::Prepared;
use crate::sweep::evaluate::Stats;
use crate::sweep::row::Target;
use rayon::prelude::*;
use rtl_model::config::{DatapathConfig, RegId};
use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

/// A measured design point of the space.
#[derive(Clone, Debug)]
pub struct Point {
    pub fracs: Fracs,
    pub cfg: DatapathConfig,
    pub cost: u64,
    pub stats: Stats,
}

/// Measures points of the space on one workload, each at most once.
pub struct Evaluator<'a> {
    pub space: &'a Space,
    pub target: Target,
    pub workload: &'a Prepared,
    cache: Mutex<HashMap<Fracs, Option<Point>>>,
    evaluated: AtomicU64,
}

impl<'a> Evaluator<'a> {
    pub fn new(space: &'a Space, target: Target, workload: &'a Prepared) -> Self {
        Evaluator {
            space,
            target,
            workload,
            cache: Mutex::new(HashMap::new()),
            evaluated: AtomicU64::new(0),
        }
    }

    /// The point with these fraction bits, measured; `None` if it cannot be built.
    pub fn eval(&self, fracs: &Fracs) -> anyhow::Result<Option<Point>> {
        if let Some(p) = self.cache.lock().expect("lock").get(fracs) {
            return Ok(p.clone());
        }
        let point = match self.space.design(fracs) {
            None => None,
            Some(cfg) => {
                let stats = measure(&cfg, self.workload)?;
                self.evaluated.fetch_add(1, Ordering::Relaxed);
                Some(Point {
                    fracs: *fracs,
                    cost: self.space.cost_of(&cfg)?,
                    cfg,
                    stats,
                })
            }
        };
        self.cache
            .lock()
            .expect("lock")
            .insert(*fracs, point.clone());
        Ok(point)
    }

    /// Design points measured so far.
    pub fn evaluated(&self) -> u64 {
        self.evaluated.load(Ordering::Relaxed)
    }

    pub fn meets(&self, p: &Point) -> bool {
        meets(self.target, &p.stats)
    }

    /// The best of these candidates that meets the target and costs less than `cost`.
    fn best(&self, cands: &[Fracs], cost: u64) -> anyhow::Result<Option<Point>> {
        let pts: Vec<Option<Point>> = cands
            .par_iter()
            .map(|f| self.eval(f))
            .collect::<anyhow::Result<_>>()?;
        let mut best: Option<Point> = None;
        for p in pts.into_iter().flatten() {
            if p.cost >= cost || !self.meets(&p) {
                continue;
            }
            let better = match &best {
                None => true,
                Some(b) => {
                    p.cost < b.cost
                        || (p.cost == b.cost
                            && metric(self.target, &p.stats) < metric(self.target, &b.stats))
                }
            };
            if better {
                best = Some(p);
            }
        }
        Ok(best)
    }
}

/// What the descent did.
#[derive(Clone, Debug, Default)]
pub struct SearchLog {
    /// Moves taken (one-bit removals and look-ahead exchanges).
    pub steps: u32,
    /// The look-ahead exchanges taken: (register given a bit, register that lost one).
    pub exchanges: Vec<(RegId, RegId)>,
}

fn moved(f: &Fracs, r: RegId, by: i32) -> Fracs {
    let mut g = *f;
    g[r.index()] += by;
    g
}

/// Descend from `start` (which meets the target); no register goes above its `ceiling`
/// fraction bits. `on_step` sees the current point, the steps taken and the points measured.
pub fn descend(
    ev: &Evaluator<'_>,
    start: Point,
    ceiling: &Fracs,
    on_step: &dyn Fn(&Point, u32, u64),
) -> anyhow::Result<(Point, SearchLog)> {
    let free = &ev.space.free;
    let mut cur = start;
    let mut log = SearchLog::default();
    loop {
        // Greedy one-bit removals.
        loop {
            let cands: Vec<Fracs> = free
                .iter()
                .filter(|r| cur.fracs[r.index()] > MIN_FRAC)
                .map(|&r| moved(&cur.fracs, r, -1))
                .collect();
            match ev.best(&cands, cur.cost)? {
                Some(p) => {
                    cur = p;
                    log.steps += 1;
                    on_step(&cur, log.steps, ev.evaluated());
                }
                None => break,
            }
        }
        // One level of look-ahead: a bit back into i that lets a bit out of j pay.
        let mut pairs: Vec<(RegId, RegId, Fracs)> = Vec::new();
        for &i in free {
            if cur.fracs[i.index()] >= ceiling[i.index()] {
                continue;
            }
            for &j in free {
                if j == i || cur.fracs[j.index()] <= MIN_FRAC {
                    continue;
                }
                let f = moved(&moved(&cur.fracs, i, 1), j, -1);
                let cheaper = match ev.space.design(&f) {
                    Some(c) => ev.space.cost_of(&c)? < cur.cost,
                    None => false,
                };
                if cheaper {
                    pairs.push((i, j, f));
                }
            }
        }
        let cands: Vec<Fracs> = pairs.iter().map(|p| p.2).collect();
        match ev.best(&cands, cur.cost)? {
            Some(p) => {
                let (i, j, _) = pairs
                    .iter()
                    .find(|q| q.2 == p.fracs)
                    .expect("the best is a candidate");
                log.exchanges.push((*i, *j));
                cur = p;
                log.steps += 1;
                on_step(&cur, log.steps, ev.evaluated());
            }
            None => return Ok((cur, log)),
        }
    }
}
