//! `optimize`: the cheapest per-register word widths that meet an error target.
//!
//! 1. **Uniform scan** ([`uniform`]): every `--frac F` design of the base's methods, measured;
//!    the cheapest that meets the target is the reference the savings are counted against, and
//!    the narrowest on the error floor is where the search starts. The floor is the float
//!    algorithm of the base's method (`crate::reference::FloatMethod`, what `sweep` reports).
//!    For the quadratic without a fixed h method the scan runs for each of
//!    [`default_h_candidates`] and the one whose uniform answer is cheapest is optimized;
//!    `nlerp` and `recurrence` have no h.
//! 2. **Space** ([`space`]): the free registers' fraction bits; integer bits from the range
//!    analysis, never from the workload.
//! 3. **Descent** ([`search`]): greedy one-bit removals in parallel, one level of look-ahead.
//! 4. **Validation** ([`validate`]): the answer must meet the target on an independent
//!    workload too; bits go back where they restore the most until it does.
//! 5. **Report** ([`report`]): per register the format, the bits saved against the uniform
//!    answer, and the error that register alone costs.
//!
//! Every measurement goes through [`measure`], the one adapter to the sweep's engine.

pub mod cost;
pub mod exhaustive;
pub mod goal;
pub mod measure;
pub mod report;
pub mod search;
pub mod space;
pub mod uniform;
pub mod validate;

use crate::area::SynthArgs;
use crate::output::human_f64;
use crate::sweep::bound::{bound_err_vec, FloatEnvelope};
use crate::sweep::evaluate::Prepared;
use crate::sweep::row::Target;
use anyhow::bail;
use cost::{CostModel, Coster};
use goal::{limit, meets, metric, unit};
use rayon::prelude::*;
use report::{RegisterRow, Summary};
use rtl_model::config::{DatapathConfig, HMethod, RegId};
use search::{descend, Evaluator};
use space::{fracs_of, sized_registers, Fracs, Space};
use std::sync::Arc;

/// The h methods tried for the quadratic when the base design does not fix one: the buildable
/// ones — the paper's cheb2 and cheb3, and minimax fits of degree 2 and 3 made for the
/// workload's largest angle (`minimaxN@DEG`, DEG rounded up; their coefficient words are
/// searched per design point, see `rtl_model::fit`). Not `exact`: an ideal 1/sqrt with no
/// hardware has no h cost, so it would win every comparison with a unit that could be built;
/// it is optimized when asked for (`--h exact`). Not `rsqrt:S,I`: at the README's comparison it
/// costs 6 % or more above a fitted h for the same error (ask for it with `--h rsqrt:S,I`).
pub fn default_h_candidates(max_angle_deg: f64) -> Vec<HMethod> {
    let deg = max_angle_deg.ceil().clamp(1.0, 179.0);
    let mut v = vec![HMethod::Cheb2, HMethod::Cheb3];
    for n in [2, 3] {
        let name = format!("minimax{n}@{deg}");
        v.push(
            name.parse()
                .expect("a degree 2..=3 fit for an angle in 1..=179"),
        );
    }
    v
}

/// The float algorithm a design point's error floor comes from, for messages.
pub fn algorithm(cfg: &DatapathConfig) -> String {
    if cfg.method.is_quadratic() {
        format!("quadratic, h {}", cfg.h)
    } else {
        format!("method {}", cfg.method)
    }
}

/// What to optimize.
#[derive(Clone, Debug)]
pub struct Request {
    /// Methods, modes and max_len; the formats of pinned (and, with `keep_base`, of all
    /// non-free) registers.
    pub base: DatapathConfig,
    /// The quadratic's h methods to consider (the base's alone when it fixes one; empty:
    /// [`default_h_candidates`] for the search workload's angle, those the cost model can
    /// cost). Ignored by `nlerp` and `recurrence`, which have no h.
    pub h_candidates: Vec<HMethod>,
    pub guard_w: Option<u32>,
    pub guard_d: Option<u32>,
    /// Registers whose base format is kept (`--fmt`): never free.
    pub pinned: Vec<RegId>,
    /// Keep the base format of every register that is not free (an explicit base design);
    /// otherwise non-free registers take the floor design's format.
    pub keep_base: bool,
    /// The registers to size (`None`: every register the design pays for, but the pinned).
    pub free: Option<Vec<RegId>>,
    pub target: Target,
    pub cost: CostModel,
    /// Yosys settings for `--cost gates|lut`.
    pub synth: SynthArgs,
}

/// Where the search is, for a progress bar.
#[derive(Clone, Copy, Debug)]
pub struct StepInfo {
    /// Fraction bits the start design has in its free registers.
    pub start_bits: u64,
    /// Fraction bits removed so far.
    pub removed_bits: u64,
    pub steps: u32,
    pub evaluated: u64,
    pub cost: u64,
}

/// The answer and its report.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub config: DatapathConfig,
    pub summary: Summary,
    pub registers: Vec<RegisterRow>,
}

/// The problem a request poses on a workload, checked: the space, the start design (measured,
/// meeting the target), the uniform scan of the chosen h method.
#[derive(Clone, Debug)]
pub struct Setup {
    pub space: Space,
    /// The start design's fraction bits: no register goes above them.
    pub ceiling: Fracs,
    pub scan: uniform::UniformScan,
}

impl Setup {
    pub fn answer(&self) -> &uniform::UniformPoint {
        self.scan.answer().expect("a setup has a uniform answer")
    }
    pub fn on_floor(&self) -> &uniform::UniformPoint {
        self.scan.on_floor().expect("a setup has a floor design")
    }
}

/// Scan the uniform designs, choose the h method, build the space and check the start design.
pub fn setup(req: &Request, search_w: &Prepared) -> anyhow::Result<Setup> {
    let t = req.target;
    let coster = Arc::new(Coster::of(req.cost, &req.synth));
    let hs: Vec<HMethod> = if !req.base.method.is_quadratic() {
        vec![req.base.h.clone()]
    } else if req.h_candidates.is_empty() {
        default_h_candidates(search_w.max_angle_deg)
            .into_iter()
            .filter(|h| {
                let mut b = req.base.clone();
                b.h = h.clone();
                coster.check(&b).is_ok()
            })
            .collect()
    } else {
        req.h_candidates.clone()
    };
    let scans: Vec<(DatapathConfig, uniform::UniformScan)> = hs
        .iter()
        .map(|h| {
            let mut b = req.base.clone();
            b.h = h.clone();
            let s = uniform::scan(&b, req.guard_w, req.guard_d, t, &coster, search_w)?;
            Ok((b, s))
        })
        .collect::<anyhow::Result<_>>()?;
    let Some((base, scan)) = scans
        .iter()
        .filter(|(_, s)| s.answer.is_some())
        .min_by_key(|(_, s)| s.answer().map(|a| a.cost))
    else {
        let (b, s) = scans
            .iter()
            .min_by(|a, b| metric(t, &a.1.floor).total_cmp(&metric(t, &b.1.floor)))
            .ok_or_else(|| anyhow::anyhow!("no h method to optimize"))?;
        let floor = metric(t, &s.floor);
        if floor > limit(t) {
            bail!(
                "the target ({}) is below the error floor: the float algorithm itself ({}, \
                 nothing quantized) errs {} {} on this workload, so no word widths can meet it",
                t.describe(),
                algorithm(b),
                human_f64(floor),
                unit(t)
            );
        }
        bail!(
            "no uniform design up to --frac {} meets the target ({}) without overflow; the \
             error floor (float algorithm, {}) is {} {}",
            uniform::MAX_UNIFORM_FRAC,
            t.describe(),
            algorithm(b),
            human_f64(floor),
            unit(t)
        );
    };
    if let Some(narrowest) = scan.points.first() {
        if meets(t, &narrowest.stats) {
            bail!(
                "the target ({}) is met even by the narrowest design (--frac {}: {} {} at {} \
                 bits): there is nothing to optimize; give a tighter target",
                t.describe(),
                narrowest.frac,
                human_f64(metric(t, &narrowest.stats)),
                unit(t),
                narrowest.cost
            );
        }
    }
    let on_floor = scan.on_floor().expect("an answer implies a floor design");

    // The space: the floor design's fractions, pinned registers from the base.
    let mut start_cfg = on_floor.cfg.clone();
    for r in RegId::ALL {
        if req.pinned.contains(&r) {
            start_cfg.formats.set(r, base.formats.get(r));
        }
    }
    let env = FloatEnvelope::new(&base.h, search_w.max_angle_deg);
    let sized = sized_registers(&start_cfg, &coster)?;
    let free: Vec<RegId> = match &req.free {
        None => sized
            .iter()
            .copied()
            .filter(|r| !req.pinned.contains(r))
            .collect(),
        Some(list) => {
            for r in list {
                if !sized.contains(r) {
                    bail!(
                        "--free {r}: this design point ({}) does not compute or pay for {r}; \
                         it sizes {}",
                        point_name(base),
                        names(&sized)
                    );
                }
                if req.pinned.contains(r) {
                    bail!("--free {r}: its format is fixed by --fmt {r}=...; drop one of them");
                }
            }
            RegId::ALL
                .into_iter()
                .filter(|r| list.contains(r))
                .collect()
        }
    };
    if req.keep_base {
        for r in RegId::ALL {
            if !free.contains(&r) {
                start_cfg.formats.set(r, base.formats.get(r));
            }
        }
    }
    let space = Space {
        base: start_cfg.clone(),
        free,
        env,
        max_angle_deg: search_w.max_angle_deg,
        coster: coster.clone(),
    };
    let ceiling = fracs_of(&start_cfg);
    let ev = Evaluator::new(&space, t, search_w);
    let Some(start) = ev.eval(&ceiling)? else {
        bail!(
            "the start design (--frac {} with integer bits from ranges, fixed registers from \
             the base) cannot be built",
            on_floor.frac
        );
    };
    if start.stats.overflow.total() > 0 {
        bail!(
            "the base design point overflows on the search workload ({}): widen those \
             registers (--fmt, --config) before optimizing",
            start.stats.overflow.summary()
        );
    }
    if !meets(t, &start.stats) {
        bail!(
            "the start design (--frac {} with the fixed registers of the base) errs {} {}, \
             above the target ({}): widen the fixed registers or free them",
            on_floor.frac,
            human_f64(metric(t, &start.stats)),
            unit(t),
            t.describe()
        );
    }
    Ok(Setup {
        space,
        ceiling,
        scan: scan.clone(),
    })
}

/// Find the cheapest design that meets the target on `search_w` and on `validation_w`.
pub fn optimize(
    req: &Request,
    search_w: &Prepared,
    validation_w: &Prepared,
    on_step: &(dyn Fn(StepInfo) + Sync),
) -> anyhow::Result<Outcome> {
    let t = req.target;
    let set = setup(req, search_w)?;
    let (space, ceiling, scan) = (&set.space, &set.ceiling, &set.scan);
    let (answer, on_floor) = (set.answer(), set.on_floor());
    let ev = Evaluator::new(space, t, search_w);
    let start = ev.eval(ceiling)?.expect("setup built and measured it");
    let start_bits: u64 = space
        .free
        .iter()
        .map(|r| ceiling[r.index()].max(0) as u64)
        .sum();
    let start_cost = start.cost;
    let step = |p: &search::Point, steps: u32, evaluated: u64| {
        let now: u64 = space
            .free
            .iter()
            .map(|r| p.fracs[r.index()].max(0) as u64)
            .sum();
        on_step(StepInfo {
            start_bits,
            removed_bits: start_bits.saturating_sub(now),
            steps,
            evaluated,
            cost: p.cost,
        });
    };
    step(&start, 0, ev.evaluated());
    let (found, log) = descend(&ev, start, ceiling, &step)?;

    let val_ev = Evaluator::new(space, t, validation_w);
    let checked = validate::validate(&ev, &val_ev, found, ceiling)?;
    let best = &checked.search;

    // Per register: restore it alone to its uniform format.
    let sized_now = sized_registers(&best.cfg, &space.coster)?;
    let floor_m = metric(t, &scan.floor);
    let err = metric(t, &best.stats);
    let registers: Vec<RegisterRow> = sized_now
        .par_iter()
        .map(|&r| {
            let mine = best.cfg.formats.get(r);
            let uni = answer.cfg.formats.get(r);
            let restored = if mine == uni {
                None
            } else {
                let mut c = best.cfg.clone();
                c.formats.set(r, uni);
                Some(metric(t, &measure::measure(&c, search_w)?))
            };
            Ok(RegisterRow {
                register: r.name().to_string(),
                free: space.free.contains(&r),
                format: mine.to_string(),
                uniform_format: uni.to_string(),
                bits_saved: uni.width() as i64 - mine.width() as i64,
                restored_error: restored,
                error_share_pct: restored.map(|x| {
                    if err > floor_m {
                        100.0 * (err - x) / (err - floor_m)
                    } else {
                        0.0
                    }
                }),
            })
        })
        .collect::<anyhow::Result<_>>()?;

    let bound = bound_err_vec(&best.cfg, &space.env, space.max_angle_deg, best.cfg.max_len);
    let pairs = |v: &[(RegId, RegId)]| {
        v.iter()
            .map(|(i, j)| format!("+{i}/-{j}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let quadratic = best.cfg.method.is_quadratic();
    let summary = Summary {
        target: t.describe(),
        method: best.cfg.method.to_string(),
        h: quadratic.then(|| best.cfg.h.to_string()),
        iter: quadratic.then(|| best.cfg.iter.to_string()),
        rsqrt: best.cfg.method_rsqrt().map(|u| u.to_string()),
        rounding: best.cfg.rounding.to_string(),
        overflow: best.cfg.overflow.to_string(),
        cost_model: req.cost.name().to_string(),
        cost: best.cost,
        uniform_frac: answer.frac,
        uniform_cost: answer.cost,
        saving_pct: 100.0 * (answer.cost as f64 - best.cost as f64) / answer.cost as f64,
        floor_frac: on_floor.frac,
        start_cost,
        floor_error: floor_m,
        search_max_lsb8: best.stats.max_err_lsb8(),
        search_max_ang_deg: best.stats.max_err_ang_deg,
        validation_max_lsb8: checked.validation.stats.max_err_lsb8(),
        validation_max_ang_deg: checked.validation.stats.max_err_ang_deg,
        bound_lsb8: bound.is_finite().then_some(255.0 * bound),
        steps: log.steps,
        exchanges: pairs(&log.exchanges),
        repairs: names(&checked.added),
        evaluated: ev.evaluated() + val_ev.evaluated(),
        search_workload: search_w.description.clone(),
        validation_workload: validation_w.description.clone(),
    };
    Ok(Outcome {
        config: best.cfg.clone(),
        summary,
        registers,
    })
}

/// The design point's choices that decide its registers, for messages.
fn point_name(cfg: &DatapathConfig) -> String {
    if cfg.method.is_quadratic() {
        format!("quadratic, {} h, {}", cfg.h, cfg.iter)
    } else {
        format!("method {}", cfg.method)
    }
}

fn names(regs: &[RegId]) -> String {
    regs.iter().map(|r| r.name()).collect::<Vec<_>>().join(" ")
}
