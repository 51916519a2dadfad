//! The register table against the arithmetic: what a row says about a register holds in the
//! datapath that runs it.

use rtl_model::config::registers::{Bank, Golden, Uses};
use rtl_model::config::{DatapathConfig, HMethod, IterMethod, Method, RegId, REGISTERS};
use rtl_model::datapath::{Regs, SpanInput, Vec3Raw};
use rtl_model::fixed_point::OverflowMode;
use rtl_model::Datapath;

/// Every register a row says is traced or recorded after setup is stored where the row says,
/// with as many words as its shape, and holds its reset value after reset.
#[test]
fn rows_name_registers_the_datapath_stores() {
    let reset = Regs::default();
    for r in &REGISTERS {
        let mut banks = Vec::new();
        if let Some(g) = r.trace {
            banks.push(g.bank());
        }
        if let Golden::Setup { .. } = r.golden {
            banks.push(Bank::Setup);
        }
        for bank in banks {
            let words = match bank {
                Bank::Setup => reset.setup.words(r.id),
                Bank::Iteration => reset.iter.words(r.id),
            };
            let words = words.unwrap_or_else(|| panic!("{} is not in the {bank:?} bank", r.name));
            assert_eq!(words.len(), r.shape.words(), "{}", r.name);
            assert!(
                words.iter().all(|&w| w == r.reset),
                "{} after reset",
                r.name
            );
        }
    }
}

fn spans(dp: &Datapath) -> Vec<SpanInput> {
    let mut v = Vec::new();
    for (k, len) in [(1u64, 1), (2, 2), (3, 17), (4, 64), (5, 200)] {
        let a = 0.3 * k as f64;
        let nl = [a.cos(), a.sin(), 0.2];
        let np = [0.1, (a + 1.0).cos(), (a + 1.0).sin()];
        let norm = |v: [f64; 3]| {
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            v.map(|x| x / n)
        };
        v.push(dp.span_from_f64(norm(nl), norm(np), len).unwrap());
    }
    v
}

fn outputs(cfg: &DatapathConfig) -> Vec<(Vec<Vec3Raw>, u64)> {
    let dp = Datapath::new(cfg.clone()).unwrap();
    spans(&dp)
        .iter()
        .map(|s| {
            let mut out = Vec::new();
            let ovf = dp.run_span(s, &mut out);
            (out, ovf.total())
        })
        .collect()
}

/// A register a design point does not use (its row's `uses`) changes no output there when it is
/// made tiny; one it uses changes the outputs or their overflow counts. (Horner's setup still
/// computes W0 and D, so their overflows are counted there although no pixel reads them.)
#[test]
fn a_register_matters_exactly_where_its_row_says_it_is_used() {
    let methods = [
        (HMethod::Exact, IterMethod::Fdiff, Method::Quadratic),
        (HMethod::Cheb2, IterMethod::Fdiff, Method::Quadratic),
        (HMethod::Exact, IterMethod::Horner, Method::Quadratic),
        (HMethod::Cheb3, IterMethod::Horner, Method::Quadratic),
        (HMethod::Cheb2, IterMethod::Fdiff, Method::Nlerp),
        (HMethod::Cheb3, IterMethod::Horner, Method::Recurrence),
    ];
    for (h, iter, method) in methods {
        let base = DatapathConfig {
            h: h.clone(),
            iter,
            method,
            overflow: OverflowMode::Wrap,
            ..DatapathConfig::default()
        };
        let want = outputs(&base);
        for r in &REGISTERS {
            let mut cfg = base.clone();
            cfg.formats.set(r.id, "s3f1".parse().unwrap());
            if r.id == RegId::Dt {
                // a step too coarse for the unit's longest span is refused outright (config::dt)
                assert!(Datapath::new(cfg).is_err(), "a tiny dt is refused");
                continue;
            }
            let got = outputs(&cfg);
            if r.uses.by(&cfg) {
                assert_ne!(got, want, "{} is used by {method} {h} {iter}", r.name);
            } else {
                let pixels =
                    |o: &[(Vec<Vec3Raw>, u64)]| o.iter().map(|x| x.0.clone()).collect::<Vec<_>>();
                assert_eq!(
                    pixels(&got),
                    pixels(&want),
                    "{} is not used by {method} {h} {iter}",
                    r.name
                );
            }
        }
    }
    let horner = DatapathConfig {
        h: HMethod::Exact,
        iter: IterMethod::Horner,
        ..DatapathConfig::default()
    };
    assert!(Uses::Iter(IterMethod::Horner).by(&horner));
    let nlerp_horner = DatapathConfig {
        method: Method::Nlerp,
        ..horner
    };
    assert!(!Uses::Iter(IterMethod::Horner).by(&nlerp_horner));
    assert_eq!(RegId::Coef.reg().uses, Uses::PolynomialH);
}
