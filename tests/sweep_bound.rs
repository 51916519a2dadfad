//! The analytic error bound holds: for random design points and workloads, the measured max
//! err_vec never exceeds bound_err_vec.

use proptest::prelude::*;
use rtl_model::config::{DatapathConfig, HMethod, IterMethod};
use rtl_model::fixed_point::{OverflowMode, Rounding};
use rtl_model::Datapath;
use spanshade::sweep::bound::{bound_err_vec, FloatEnvelope};
use spanshade::sweep::evaluate::{evaluate, Prepared};
use spanshade::workload::{GridWorkload, RandomWorkload, Workload};

fn design_point() -> impl Strategy<Value = DatapathConfig> {
    (
        4u32..=34,
        prop::option::of(0u32..=14),
        prop::option::of(0u32..=24),
        prop::sample::select(vec![HMethod::Exact, HMethod::Cheb2, HMethod::Cheb3]),
        prop::sample::select(IterMethod::ALL.to_vec()),
        prop::sample::select(Rounding::ALL.to_vec()),
        prop::sample::select(OverflowMode::ALL.to_vec()),
        2u32..=300,
    )
        .prop_filter_map(
            "buildable",
            |(f, gw, gd, h, iter, rounding, overflow, max_len)| {
                let mut c = DatapathConfig::from_frac(f, gw, gd, max_len).ok()?;
                c.h = h;
                c.iter = iter;
                c.rounding = rounding;
                c.overflow = overflow;
                c.validate().ok()?;
                Some(c)
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn measured_max_never_exceeds_the_bound(
        cfg in design_point(),
        seed in any::<u64>(),
        max_angle in 1.0f64..150.0,
        grid in any::<bool>(),
    ) {
        let max_len = cfg.max_len;
        let w: Box<dyn Workload> = if grid {
            Box::new(GridWorkload { seed, spans: 36, max_angle_deg: max_angle, max_len })
        } else {
            Box::new(RandomWorkload { seed, spans: 40, max_angle_deg: max_angle, max_len })
        };
        let env = FloatEnvelope::new(&cfg.h, max_angle);
        let bound = bound_err_vec(&cfg, &env, max_angle, max_len);
        let dp = Datapath::new(cfg.clone()).unwrap();
        let stats = evaluate(&dp, &Prepared::new(w.as_ref()));
        prop_assert!(stats.max_err_vec <= bound, "measured {} > bound {} for {:?}", stats.max_err_vec, bound, cfg);
        if bound.is_finite() {
            // a finite bound promises no overflow
            prop_assert_eq!(stats.overflow.total(), 0, "{}", stats.overflow.summary());
        }
    }
}

/// Regression: the range check of W once stopped at the last pixel, but the loop updates W once
/// more after it (W = δ·N'(1 + δ/2)), and that update overflowed a W the bound called safe.
#[test]
fn w_range_covers_the_update_after_the_last_pixel() {
    let mut cfg = DatapathConfig::from_frac(11, None, None, 7).unwrap();
    cfg.h = HMethod::Exact;
    cfg.rounding = Rounding::Trunc;
    cfg.overflow = OverflowMode::Wrap;
    let w = GridWorkload {
        seed: 5786238031359906598,
        spans: 36,
        max_angle_deg: 116.345293040669,
        max_len: 7,
    };
    let stats = evaluate(&Datapath::new(cfg.clone()).unwrap(), &Prepared::new(&w));
    let env = FloatEnvelope::new(&cfg.h, w.max_angle_deg);
    let bound = bound_err_vec(&cfg, &env, w.max_angle_deg, 7);
    assert!(
        stats.overflow.total() == 0 || bound.is_infinite(),
        "{} overflows under a finite bound {bound}",
        stats.overflow.summary()
    );
    assert!(stats.max_err_vec <= bound);
}

#[test]
fn the_bound_is_finite_and_not_absurd_for_a_sensible_design() {
    let cfg = DatapathConfig::from_frac(16, None, None, 256).unwrap();
    let env = FloatEnvelope::new(&cfg.h, 30.0);
    let b = bound_err_vec(&cfg, &env, 30.0, 256);
    assert!(b.is_finite() && b < 0.05, "{b}");
}
