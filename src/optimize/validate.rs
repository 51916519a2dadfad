//! Guard against overfitting: the answer must also meet the target on a second, independent
//! workload. Where it does not, bits go back one at a time, each time into the register whose
//! bit restores the most (the lowest validation error with it back; ties: the cheaper, then
//! the earlier register), until both workloads are met.

use super::goal::metric;
use super::search::{Evaluator, Point};
use super::space::Fracs;
use crate::sweep::evaluate::Prepared;
use crate::workload::args::WorkloadArgs;
use crate::workload::WorkloadKind;
use anyhow::bail;
use rayon::prelude::*;
use rtl_model::config::RegId;

/// The validation workload's seed unless `--validate-seed` is given (the next one up if the
/// search uses it).
pub const DEFAULT_VALIDATE_SEED: u64 = 20261214;
/// The validation workload has this many times the search's spans unless `--validate-spans`.
pub const VALIDATE_SPANS_FACTOR: usize = 4;

/// The default validation workload's flags for a search workload: [`DEFAULT_VALIDATE_SEED`]
/// (never the search's own seed) and [`VALIDATE_SPANS_FACTOR`] times its spans (at most 10M).
pub fn default_validation_args(search: &WorkloadArgs) -> WorkloadArgs {
    let seed = if search.seed == DEFAULT_VALIDATE_SEED {
        DEFAULT_VALIDATE_SEED + 1
    } else {
        DEFAULT_VALIDATE_SEED
    };
    WorkloadArgs {
        seed,
        spans: (search.spans * VALIDATE_SPANS_FACTOR).min(10_000_000),
        ..search.clone()
    }
}

/// The validation workload's flags. A mesh has no seed to vary: its spans are validated
/// against random spans up to the mesh's own largest angle and the unit's length instead.
pub fn validation_workload(
    search: &WorkloadArgs,
    prepared: &Prepared,
    v: WorkloadArgs,
) -> WorkloadArgs {
    match search.workload {
        WorkloadKind::Mesh(_) => WorkloadArgs {
            workload: WorkloadKind::Random,
            max_angle: prepared.max_angle_deg.clamp(1e-6, 179.0),
            ..v
        },
        _ => v,
    }
}

/// The repaired answer: measured on the search workload, on the validation workload, and the
/// registers given a bit back (in order).
pub struct Validated {
    pub search: Point,
    pub validation: Point,
    pub added: Vec<RegId>,
}

pub fn validate(
    search: &Evaluator<'_>,
    validation: &Evaluator<'_>,
    found: Point,
    ceiling: &Fracs,
) -> anyhow::Result<Validated> {
    let t = validation.target;
    let mut fracs = found.fracs;
    let mut added = Vec::new();
    loop {
        let s = search.eval(&fracs)?.expect("a found point is buildable");
        let v = validation
            .eval(&fracs)?
            .expect("a found point is buildable");
        if search.meets(&s) && validation.meets(&v) {
            return Ok(Validated {
                search: s,
                validation: v,
                added,
            });
        }
        let regs: Vec<RegId> = search
            .space
            .free
            .iter()
            .copied()
            .filter(|r| fracs[r.index()] < ceiling[r.index()])
            .collect();
        let cands: Vec<Option<Point>> = regs
            .par_iter()
            .map(|&r| {
                let mut f = fracs;
                f[r.index()] += 1;
                validation.eval(&f)
            })
            .collect::<anyhow::Result<_>>()?;
        let best = regs
            .iter()
            .zip(cands)
            .filter_map(|(r, p)| p.map(|p| (*r, p)))
            .min_by(|(_, a), (_, b)| {
                let key = |p: &Point| (p.stats.overflow.total() > 0, metric(t, &p.stats));
                let (ka, kb) = (key(a), key(b));
                ka.0.cmp(&kb.0)
                    .then(ka.1.total_cmp(&kb.1))
                    .then(a.cost.cmp(&b.cost))
            });
        match best {
            Some((r, p)) => {
                added.push(r);
                fracs = p.fracs;
            }
            None => bail!(
                "validation: the design fails the target on the validation workload ({} {}) \
                 even with every register back at the start design; give a looser target or \
                 more search spans",
                crate::output::human_f64(metric(t, &v.stats)),
                super::goal::unit(t)
            ),
        }
    }
}
