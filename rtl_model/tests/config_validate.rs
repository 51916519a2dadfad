//! The library refuses what the text parsers refuse: `DatapathConfig::validate` and
//! `Datapath::new` return errors (never panic) for configs built in code, and a hand-built
//! `SpanInput` is checked by `try_run_span`.

use rtl_model::config::{ConfigError, HMethod};
use rtl_model::datapath::SpanInput;
use rtl_model::{Datapath, DatapathConfig};

#[test]
fn a_bad_polynomial_built_in_code_is_an_error_not_a_panic() {
    for c in [
        vec![],
        vec![0.7],
        vec![f64::NAN, 1.0],
        vec![0.5, f64::INFINITY],
        // degree 8 (9 coefficients) is the highest
        vec![0.1; 10],
    ] {
        let cfg = DatapathConfig {
            h: HMethod::Poly(c.clone()),
            ..DatapathConfig::default()
        };
        assert!(
            matches!(cfg.validate(), Err(ConfigError::BadPoly(_))),
            "{c:?}"
        );
        let r = std::panic::catch_unwind(|| Datapath::new(cfg.clone()).is_err());
        assert_eq!(r.ok(), Some(true), "Datapath::new({c:?})");
    }
}

#[test]
fn a_hand_built_span_of_length_zero_is_refused_and_never_panics() {
    let dp = Datapath::new(DatapathConfig::default()).unwrap();
    let zero = SpanInput::default();
    let mut out = Vec::new();
    assert!(dp.try_run_span(&zero, &mut out).is_err());
    assert!(dp.check_input(&zero).is_err());
    // the trusted path has nothing to emit either, and does not wrap to 2^32 pixels
    dp.run_span(&zero, &mut out);
    assert!(out.is_empty());
    let long = SpanInput {
        len: dp.config().max_len + 1,
        ..SpanInput::default()
    };
    assert!(dp.try_run_span(&long, &mut out).is_err());
}

#[test]
fn wide_inputs_that_would_overflow_the_dot_product_are_refused_by_the_width_check() {
    let mut cfg = DatapathConfig::default();
    cfg.apply_override("in=s33f-32").unwrap();
    match cfg.validate() {
        Err(ConfigError::TooWide { op, .. }) => assert!(op.contains("Nl·Np"), "{op}"),
        other => panic!("{other:?}"),
    }
}
