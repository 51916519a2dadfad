//! The register table against the arithmetic: what a row says about a register holds in the
//! datapath that runs it.

use rtl_model::back;
use rtl_model::config::registers::{rtl_bank, Bank, Golden, Port, Role, Uses};
use rtl_model::config::{DatapathConfig, HMethod, IterMethod, Method, RegId, REGISTERS};
use rtl_model::datapath::{Regs, SpanInput, Vec3Raw};
use rtl_model::fixed_point::OverflowMode;
use rtl_model::units::Rsqrt;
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
        (
            HMethod::Rsqrt {
                seed_bits: 6,
                iters: 1,
            },
            IterMethod::Fdiff,
            Method::Quadratic,
        ),
        (
            HMethod::Rsqrt {
                seed_bits: 4,
                iters: 0,
            },
            IterMethod::Horner,
            Method::Quadratic,
        ),
        (HMethod::Cheb2, IterMethod::Fdiff, Method::Nlerp),
        (HMethod::Cheb3, IterMethod::Horner, Method::Recurrence),
    ];
    // the methods' rsqrt units: the default (6,2), and without Newton steps
    let no_newton = Some(Rsqrt {
        seed_bits: 4,
        iters: 0,
    });
    let points = methods.into_iter().map(|(h, i, m)| (h, i, m, None)).chain([
        (HMethod::Cheb2, IterMethod::Fdiff, Method::Nlerp, no_newton),
        (
            HMethod::Cheb2,
            IterMethod::Fdiff,
            Method::Recurrence,
            no_newton,
        ),
    ]);
    for (h, iter, method, rsqrt) in points {
        let base = DatapathConfig {
            h: h.clone(),
            iter,
            method,
            rsqrt,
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
    assert_eq!(RegId::RsY2.reg().uses, Uses::RsqrtNewton);
    assert_eq!(RegId::NyY2.reg().uses, Uses::PixelRsqrtNewton);
}

/// The design points the RTL checks below emit: both iteration methods, two h polynomials.
fn rtl_points() -> Vec<Datapath> {
    let mut v: Vec<Datapath> = [("cheb2", IterMethod::Fdiff), ("cheb3", IterMethod::Horner)]
        .into_iter()
        .map(|(h, iter)| {
            Datapath::new(DatapathConfig {
                h: h.parse().unwrap(),
                iter,
                ..DatapathConfig::default()
            })
            .unwrap()
        })
        .collect();
    // nlerp's and the recurrence's banks too
    for m in ["nlerp", "recurrence"] {
        let method: rtl_model::config::Method = m.parse().unwrap();
        let cfg = DatapathConfig {
            method,
            rsqrt: method.default_rsqrt(),
            ..DatapathConfig::default()
        };
        v.push(Datapath::new(cfg).unwrap());
    }
    v
}

/// Every register the datapath stores has a place in the RTL, where its row says: a register
/// recorded after setup is in the setup bank (the testbench reads it there), the register
/// recorded per pixel is an output port, the input register is the input ports (one name per
/// golden input file), and a traced register is in the bank its trace group reads.
#[test]
fn every_stored_register_has_its_place_in_the_rtl() {
    for r in &REGISTERS {
        let stored = !matches!(r.role, Role::Wire | Role::Rom);
        let placed = r.rtl.setup.is_some() || r.rtl.iteration.is_some();
        assert_eq!(placed, stored, "{}: an RTL register iff stored", r.name);
        match r.golden {
            Golden::Setup { .. } => assert!(r.rtl.setup.is_some(), "{} in the setup bank", r.name),
            Golden::Pixels(_) => {
                assert_eq!(r.rtl.port, Port::Output, "{} is an output", r.name);
                assert_eq!(
                    r.rtl.iteration.map(|s| s.when),
                    Some(Uses::Always),
                    "{}",
                    r.name
                );
            }
            Golden::Inputs(files) => {
                assert_eq!(r.rtl.port, Port::Input, "{}", r.name);
                let names = r.rtl.setup.expect("inputs are latched").names;
                let stems: Vec<&str> = files.iter().map(|(f, _)| &f[..f.len() - 4]).collect();
                assert_eq!(names, stems, "{}: one input port group per file", r.name);
            }
            Golden::None => {}
        }
        if r.role == Role::Input {
            assert_eq!(r.rtl.port, Port::Input, "{}", r.name);
        }
        // (a traced wire, a rounding point of the per-pixel rsqrt unit, is no register)
        match r.trace.map(|g| g.bank()) {
            Some(Bank::Setup) => assert!(r.rtl.setup.is_some(), "{}", r.name),
            Some(Bank::Iteration) if stored => {
                assert!(r.rtl.iteration.is_some(), "{}", r.name)
            }
            Some(Bank::Iteration) | None => {}
        }
        // a design point that uses a stored register holds it in some bank of its RTL
        for dp in rtl_points() {
            let cfg = dp.config();
            if stored && r.uses.by(cfg) {
                let held = [Bank::Setup, Bank::Iteration]
                    .iter()
                    .any(|b| rtl_bank(*b, cfg).iter().any(|(x, _)| x.id == r.id));
                assert!(
                    held,
                    "{} is used by {} {} but not in its RTL",
                    r.name, cfg.h, cfg.iter
                );
            }
        }
    }
    for bank in [Bank::Setup, Bank::Iteration] {
        for (iter, method) in [
            (IterMethod::Fdiff, Method::Quadratic),
            (IterMethod::Horner, Method::Quadratic),
            (IterMethod::Fdiff, Method::Nlerp),
            (IterMethod::Fdiff, Method::Recurrence),
        ] {
            let cfg = DatapathConfig {
                h: HMethod::Cheb2,
                iter,
                method,
                ..DatapathConfig::default()
            };
            let at: Vec<u16> = rtl_bank(bank, &cfg).iter().map(|(_, s)| s.at).collect();
            assert!(
                at.windows(2).all(|w| w[0] < w[1]),
                "{bank:?} {method} {iter}: positions {at:?}"
            );
        }
    }
}

/// The emitted Verilog declares and resets, at its format's width, every word of every
/// register the table places in each bank, and the ports the table asks for; the testbench
/// reads and compares every file the table records. A register missing from the emitter fails
/// here.
#[test]
fn the_rtl_emitter_holds_every_register_of_the_table() {
    for dp in rtl_points() {
        let cfg = dp.config();
        let v = back::verilog(&dp).unwrap();
        let tb = back::testbench(&dp, &"0".repeat(64));
        for (bank, prefix) in [(Bank::Setup, "s"), (Bank::Iteration, "it")] {
            for (r, slot) in rtl_bank(bank, cfg) {
                let w = dp.format(r.id).width();
                for name in slot.names {
                    for c in r.component_names(&format!("{prefix}_{name}")) {
                        let decl = format!("    reg [{}:0] {c};\n", w - 1);
                        let reset = format!("            {c} <= {{{w}{{1'b0}}}};\n");
                        assert!(
                            v.contains(&decl),
                            "{} {}: no `{}`",
                            cfg.h,
                            cfg.iter,
                            decl.trim()
                        );
                        assert!(
                            v.contains(&reset),
                            "{} {}: {c} is not reset",
                            cfg.h,
                            cfg.iter
                        );
                    }
                }
            }
        }
        for r in &REGISTERS {
            let w = dp.format(r.id).width();
            let (dir, slot) = match r.rtl.port {
                Port::None => continue,
                Port::Input => ("input ", r.rtl.setup),
                Port::Output => ("output", r.rtl.iteration),
            };
            for name in slot.unwrap().names {
                for c in r.component_names(name) {
                    let port = format!("    {dir} wire [{}:0] {c},", w - 1);
                    assert!(
                        v.contains(&port),
                        "{} {}: no port `{port}`",
                        cfg.h,
                        cfg.iter
                    );
                    assert!(
                        tb.contains(&format!(".{c}({c})")),
                        "the testbench connects {c}"
                    );
                }
            }
            let file = match r.golden {
                Golden::Setup { file, .. } | Golden::Pixels(file) => file,
                Golden::Inputs(_) | Golden::None => continue,
            };
            let stem = &file[..file.len() - 4];
            assert!(
                tb.contains(&format!("$display(\"{file}: %0d compared")),
                "the testbench reports {file}"
            );
            assert!(
                tb.contains(&format!("{stem}_mem["))
                    && tb.contains(&format!("open_or_fail(\"{file}\")")),
                "the testbench reads {file}"
            );
            if let Golden::Setup { .. } = r.golden {
                let s = r.rtl.setup.unwrap().names[0];
                let word =
                    r.component_names(&format!("dut.{}.s_{s}", back::SETUP_INSTANCE))[0].clone();
                assert!(
                    tb.contains(&format!("], {word});")),
                    "the testbench compares {word}"
                );
            }
        }
    }
}
