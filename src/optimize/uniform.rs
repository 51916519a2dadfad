//! Uniform designs (`--frac F` in every register, guard bits in W, D, N): the cheapest that
//! meets the target — the sweep's answer, the reference the savings are counted against — and
//! the design on the error floor, where the search starts.

use super::cost::Coster;
use super::goal::{limit, meets, metric};
use super::measure::{measure, measure_floor};
use crate::sweep::evaluate::Prepared;
use crate::sweep::evaluate::Stats;
use crate::sweep::row::Target;
use rayon::prelude::*;
use rtl_model::config::{DatapathConfig, Formats};

/// The widest uniform `--frac` scanned.
pub const MAX_UNIFORM_FRAC: u32 = 40;

/// A uniform design is on the error floor when its error exceeds the float algorithm's by at
/// most this share of the target: past it, more bits buy nothing the target can see.
pub const FLOOR_SHARE: f64 = 0.01;

#[derive(Clone, Debug)]
pub struct UniformPoint {
    pub frac: u32,
    pub cfg: DatapathConfig,
    pub stats: Stats,
    pub cost: u64,
}

#[derive(Clone, Debug)]
pub struct UniformScan {
    /// The float algorithm's statistics: no design does better (but for luck).
    pub floor: Stats,
    /// Every buildable uniform design, narrowest first.
    pub points: Vec<UniformPoint>,
    /// The cheapest that meets the target.
    pub answer: Option<usize>,
    /// The narrowest on the error floor (that meets the target).
    pub on_floor: Option<usize>,
}

impl UniformScan {
    pub fn answer(&self) -> Option<&UniformPoint> {
        self.answer.map(|i| &self.points[i])
    }
    pub fn on_floor(&self) -> Option<&UniformPoint> {
        self.on_floor.map(|i| &self.points[i])
    }
}

/// Every uniform design of `base`'s methods and modes, measured on `w`.
pub fn scan(
    base: &DatapathConfig,
    guard_w: Option<u32>,
    guard_d: Option<u32>,
    target: Target,
    coster: &Coster,
    w: &Prepared,
) -> anyhow::Result<UniformScan> {
    let floor = measure_floor(base, w);
    let cfgs: Vec<(u32, DatapathConfig)> = (1..=MAX_UNIFORM_FRAC)
        .filter_map(|f| {
            let mut c = base.clone();
            c.formats = Formats::from_frac(f, guard_w, guard_d, base.max_len).ok()?;
            c.validate().ok()?;
            Some((f, c))
        })
        .collect();
    let points: Vec<UniformPoint> = cfgs
        .into_par_iter()
        .map(|(frac, cfg)| {
            let stats = measure(&cfg, w)?;
            Ok(UniformPoint {
                frac,
                cost: coster.uniform_rank(&cfg)?,
                cfg,
                stats,
            })
        })
        .collect::<anyhow::Result<_>>()?;
    let ok = |p: &UniformPoint| meets(target, &p.stats);
    let mut points = points;
    let answer = (0..points.len())
        .filter(|&i| ok(&points[i]))
        .min_by_key(|&i| (points[i].cost, points[i].frac));
    // Under a synthesized cost only the answer is synthesized (see Coster::uniform_rank).
    if let Some(i) = answer {
        points[i].cost = coster.cost(&points[i].cfg)?;
    }
    let floor_m = metric(target, &floor);
    let on_floor = (0..points.len())
        .find(|&i| {
            ok(&points[i])
                && metric(target, &points[i].stats) - floor_m <= FLOOR_SHARE * limit(target)
        })
        .or_else(|| {
            (0..points.len())
                .filter(|&i| ok(&points[i]))
                .min_by(|&a, &b| {
                    metric(target, &points[a].stats).total_cmp(&metric(target, &points[b].stats))
                })
        });
    Ok(UniformScan {
        floor,
        points,
        answer,
        on_floor,
    })
}
