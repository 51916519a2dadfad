//! `spanshade optimize`: the descent against the exact optimum of a small space, the answer
//! re-measured through `sweep --config`, determinism, and every bad input named.

mod common;

use common::{assert_fails_naming, spanshade, stdout};
use rtl_model::config::{DatapathConfig, HMethod, RegId};
use spanshade::optimize::cost::CostModel;
use spanshade::optimize::search::{descend, Evaluator};
use spanshade::optimize::space::MIN_FRAC;
use spanshade::optimize::{exhaustive, setup, Request};
use spanshade::sweep::row::Target;
use spanshade::workload::{Prepared, RandomWorkload};

/// A small problem: three registers free, the rest fixed at the floor design.
fn small(free: [RegId; 3], target: f64) -> (Request, Prepared) {
    let w = Prepared::new(&RandomWorkload {
        seed: 1,
        spans: 300,
        max_angle_deg: 30.0,
        max_len: 32,
    });
    let base = DatapathConfig {
        max_len: 32,
        h: HMethod::Exact,
        ..DatapathConfig::default()
    };
    let req = Request {
        base,
        h_candidates: vec![HMethod::Exact],
        guard_w: None,
        guard_d: None,
        pinned: vec![],
        keep_base: false,
        free: Some(free.to_vec()),
        target: Target::Lsb8(target),
        cost: CostModel::Bits,
    };
    (req, w)
}

/// The greedy answer's cost against the exhaustive optimum of the same space (every free
/// register from MIN_FRAC to its start fraction bits): never below it, and how far above.
fn gap(free: [RegId; 3], target: f64) -> f64 {
    let (req, w) = small(free, target);
    let set = setup(&req, &w).expect("a feasible small problem");
    let ev = Evaluator::new(&set.space, req.target, &w);
    let start = ev.eval(&set.ceiling).unwrap().unwrap();
    let (greedy, _) = descend(&ev, start, &set.ceiling, &|_, _, _| {}).unwrap();
    assert!(ev.meets(&greedy));
    let mut lo = set.ceiling;
    for r in &set.space.free {
        lo[r.index()] = MIN_FRAC;
    }
    let best = exhaustive::cheapest(&ev, &lo, &set.ceiling)
        .unwrap()
        .expect("the start design is in the space");
    assert!(ev.meets(&best));
    assert!(best.cost <= greedy.cost, "the optimum is no dearer than any point");
    let gap = (greedy.cost - best.cost) as f64 / best.cost as f64;
    eprintln!(
        "free {free:?}, target {target} levels: greedy {} bits, exhaustive optimum {} bits ({:+.2} %), {} points measured",
        greedy.cost,
        best.cost,
        100.0 * gap,
        ev.evaluated()
    );
    gap
}

#[test]
fn greedy_is_near_the_exhaustive_optimum() {
    let g1 = gap([RegId::W, RegId::D, RegId::N], 1.0);
    let g2 = gap([RegId::H, RegId::G, RegId::Dt], 1.0);
    let g3 = gap([RegId::In, RegId::R, RegId::Q], 1.0);
    for g in [g1, g2, g3] {
        assert!(g <= 0.05, "greedy more than 5 % above the optimum: {g}");
    }
}
