//! nlerp and the recurrence: their bits against float references, their edge cases (ψ = 0,
//! len 1 and 2, ψ > 90°), and their overflow accounting.

use rtl_model::config::{DatapathConfig, Method, RegId};
use rtl_model::datapath::{SpanInput, SpanOverflow};
use rtl_model::fixed_point::{quantize_raw, Exact};
use rtl_model::units::{Rsqrt, RsqrtRegs, RsqrtRows, RsqrtUnit};
use rtl_model::Datapath;

fn cfg(method: Method, frac: u32, max_len: u32) -> DatapathConfig {
    DatapathConfig {
        method,
        ..DatapathConfig::from_frac(frac, None, None, max_len).unwrap()
    }
}

fn norm(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / n)
}

/// Unit normals at angle `psi` (radians), in a plane tilted by `a`.
fn pair(psi: f64, a: f64) -> ([f64; 3], [f64; 3]) {
    let nl = norm([a.cos(), a.sin(), 0.3]);
    // a unit vector orthogonal to nl
    let t = norm([-a.sin(), a.cos(), 0.0]);
    let np = [0, 1, 2].map(|c| psi.cos() * nl[c] + psi.sin() * t[c]);
    (nl, np)
}

fn slerp(nl: [f64; 3], np: [f64; 3], t: f64) -> [f64; 3] {
    let r = (nl[0] * np[0] + nl[1] * np[1] + nl[2] * np[2]).clamp(-1.0, 1.0);
    let psi = r.acos();
    if psi < 1e-12 {
        return nl;
    }
    let (a, b) = (
        ((1.0 - t) * psi).sin() / psi.sin(),
        (t * psi).sin() / psi.sin(),
    );
    [0, 1, 2].map(|c| a * nl[c] + b * np[c])
}

fn nlerp(nl: [f64; 3], np: [f64; 3], t: f64) -> [f64; 3] {
    norm([0, 1, 2].map(|c| nl[c] + t * (np[c] - nl[c])))
}

/// Max |N − want(t)| (vector length) over a span, and the span's overflow total. t is
/// i·dt with the dt ROM's rounded step: dt's own rounding (common to every method) is not
/// what these tests look at.
fn max_err(dp: &Datapath, s: &SpanInput, want: impl Fn(f64) -> [f64; 3]) -> (f64, u64) {
    let mut out = Vec::new();
    let o = dp.run_span(s, &mut out);
    let lsb = dp.format(RegId::N).lsb();
    let dt = dp.run_setup(s, 0).dt as f64 * dp.format(RegId::Dt).lsb();
    let mut e: f64 = 0.0;
    for (i, n) in out.iter().enumerate() {
        let t = i as f64 * dt;
        let w = want(t);
        let d: f64 = (0..3).map(|c| (n[c] as f64 * lsb - w[c]).powi(2)).sum();
        e = e.max(d.sqrt());
    }
    (e, o.total())
}

#[test]
fn the_recurrence_follows_slerp_at_any_length() {
    // measured 1.39e-4 (2^-12.8): the state's roundings adding up over 255 steps
    const LIMIT: f64 = 2.5e-4;
    let dp = Datapath::new(cfg(Method::Recurrence, 14, 256)).unwrap();
    let mut worst: f64 = 0.0;
    for (k, psi_deg) in [0.5f64, 3.0, 20.0, 45.0, 89.0, 90.0, 120.0]
        .into_iter()
        .enumerate()
    {
        for len in [2u32, 3, 7, 64, 256] {
            let (nl, np) = pair(psi_deg.to_radians(), 0.4 * k as f64);
            let s = dp.span_from_f64(nl, np, len as u64).unwrap();
            let (e, o) = max_err(&dp, &s, |t| slerp(nl, np, t));
            assert_eq!(o, 0, "ψ {psi_deg}° len {len}: no overflow");
            worst = worst.max(e);
            assert!(e < LIMIT, "ψ {psi_deg}° len {len}: error {e}");
        }
    }
    // rounding leaves some error: the comparison is not vacuous
    assert!(worst > 1e-7, "{worst}");
}

#[test]
fn nlerp_follows_float_nlerp() {
    // measured 3.95e-5
    const LIMIT: f64 = 8e-5;
    let dp = Datapath::new(cfg(Method::Nlerp, 14, 256)).unwrap();
    let mut worst: f64 = 0.0;
    for (k, psi_deg) in [0.5f64, 3.0, 20.0, 45.0, 90.0, 120.0]
        .into_iter()
        .enumerate()
    {
        for len in [2u32, 3, 7, 64, 256] {
            let (nl, np) = pair(psi_deg.to_radians(), 0.4 * k as f64);
            let s = dp.span_from_f64(nl, np, len as u64).unwrap();
            let (e, o) = max_err(&dp, &s, |t| nlerp(nl, np, t));
            assert_eq!(o, 0, "ψ {psi_deg}° len {len}: no overflow");
            worst = worst.max(e);
            assert!(e < LIMIT, "ψ {psi_deg}° len {len}: error {e}");
        }
    }
    // rounding leaves some error: the comparison is not vacuous
    assert!(worst > 1e-7, "{worst}");
}

/// ψ = 0, len 1 and len 2: the recurrence's edge cases (1 − r² = 0 takes the zero detect,
/// θ = 0 for len 1, θ = ψ for len 2), and nlerp's.
#[test]
fn edge_cases_emit_the_end_normals() {
    for method in [Method::Recurrence, Method::Nlerp] {
        let dp = Datapath::new(cfg(method, 14, 256)).unwrap();
        let lsb = dp.format(RegId::N).lsb();
        let (nl, np) = pair(0.0, 0.7);
        for len in [1u64, 2, 5, 256] {
            let s = dp.span_from_f64(nl, nl, len).unwrap();
            let mut out = Vec::new();
            let o = dp.run_span(&s, &mut out);
            assert_eq!(o.total(), 0, "{method} parallel len {len}: {}", o.summary());
            for n in &out {
                for c in 0..3 {
                    assert!(
                        (n[c] as f64 * lsb - nl[c]).abs() < 1e-4,
                        "{method} ψ=0 len {len}"
                    );
                }
            }
        }
        let s = dp.span_from_f64(nl, np, 1).unwrap();
        let mut out = Vec::new();
        dp.run_span(&s, &mut out);
        assert_eq!(out.len(), 1);
        let in_lsb = dp.format(RegId::In).lsb();
        let (got, nl_in) = (
            out[0].map(|x| x as f64 * lsb),
            s.nl.map(|x| x as f64 * in_lsb),
        );
        if method == Method::Recurrence {
            assert_eq!(got, nl_in, "recurrence: len 1 is Nl");
        } else {
            // nlerp normalises every pixel, pixel 0 too
            assert!(
                (0..3).all(|c| (got[c] - nl_in[c]).abs() < 1e-4),
                "nlerp: len 1"
            );
        }
        for psi in [10.0f64, 90.0, 150.0] {
            let (nl, np) = pair(psi.to_radians(), 0.2);
            let s = dp.span_from_f64(nl, np, 2).unwrap();
            let mut out = Vec::new();
            dp.run_span(&s, &mut out);
            for c in 0..3 {
                assert!(
                    (out[1][c] as f64 * lsb - np[c]).abs() < 1e-4,
                    "{method} len 2 ψ {psi}: pixel 1 is Np"
                );
            }
        }
    }
    // the recurrence's parallel span: no second direction, k = 0
    let dp = Datapath::new(cfg(Method::Recurrence, 14, 256)).unwrap();
    let (nl, _) = pair(0.0, 0.7);
    let s = dp.span_from_f64(nl, nl, 9).unwrap();
    let r = dp.run_setup(&s, 0);
    assert!(r.rec.sin2 <= 0 || r.rec.isin > 0);
    if r.rec.sin2 <= 0 {
        assert_eq!((r.rec.isin, r.rec.k), (0, 0));
    }
}

/// A register too narrow overflows, and the overflow is counted against it.
#[test]
fn narrow_method_registers_overflow_and_are_counted() {
    let (nl, np) = pair(60f64.to_radians(), 0.1);
    for (method, reg, fmt) in [
        (Method::Nlerp, RegId::Dl, "s3f1"),
        (Method::Nlerp, RegId::Ny, "u2f2"),
        (Method::Recurrence, RegId::Isin, "u3f2"),
        (Method::Recurrence, RegId::Rn, "s4f2"),
    ] {
        let mut c = cfg(method, 14, 256);
        c.formats.set(reg, fmt.parse().unwrap());
        let dp = Datapath::new(c).unwrap();
        let (nl2, np2) = if reg == RegId::Isin {
            pair(2f64.to_radians(), 0.1)
        } else {
            (nl, np)
        };
        let s = dp.span_from_f64(nl2, np2, 40).unwrap();
        let mut out = Vec::new();
        let o = dp.run_span(&s, &mut out);
        if fmt == "s4f2" || fmt == "s3f1" {
            // a coarse register rounds, it need not overflow: it changes the bits
            let base = Datapath::new(cfg(method, 14, 256)).unwrap();
            let mut want = Vec::new();
            base.run_span(&s, &mut want);
            assert_ne!(out, want, "{method} {fmt} {}", reg.name());
        } else {
            assert!(
                o.count(reg) > 0,
                "{method}: {} {fmt} overflows: {}",
                reg.name(),
                o.summary()
            );
        }
    }
}

fn with_rsqrt(
    method: Method,
    frac: u32,
    max_len: u32,
    seed_bits: u32,
    iters: u32,
) -> DatapathConfig {
    DatapathConfig {
        rsqrt: Some(Rsqrt { seed_bits, iters }),
        ..cfg(method, frac, max_len)
    }
}

/// `e` rounded into `reg`'s format by the design's modes (raw word).
fn q(c: &DatapathConfig, reg: RegId, e: Exact) -> i128 {
    quantize_raw(e.mant(), e.frac(), c.formats[reg], c.rounding, c.overflow).0
}

/// nlerp normalises every pixel by the rsqrt unit of `units/rsqrt.rs` with rows ny_*: at every
/// pixel its rounding points (ny_x .. ny_y), ny and N are what an instance of the unit built
/// here gives for that pixel's exact |L|².
#[test]
fn nlerp_normalises_every_pixel_by_the_rsqrt_units_words() {
    for (s, i) in [(4, 0), (6, 1), (5, 3)] {
        let c = with_rsqrt(Method::Nlerp, 12, 64, s, i);
        let dp = Datapath::new(c.clone()).unwrap();
        let spec = Rsqrt {
            seed_bits: s,
            iters: i,
        };
        let unit = RsqrtUnit::with_rows(spec, RsqrtRows::PIXEL, &c.formats, c.rounding, c.overflow);
        let lf = c.formats[RegId::Lerp].frac();
        let nyf = c.formats[RegId::Ny].frac();
        for psi in [5.0f64, 60.0, 150.0] {
            let (nl, np) = pair(psi.to_radians(), 0.3);
            let span = dp.span_from_f64(nl, np, 23).unwrap();
            let mut it = dp.load(&dp.run_setup(&span, 0));
            let mut pixels = 0;
            loop {
                let m: i128 = it.l.iter().map(|l| l * l).sum();
                let mut regs = RsqrtRegs::default();
                let mut o = SpanOverflow::default();
                let y = unit
                    .eval(Exact::new(m, 2 * lf), &mut regs, &mut o, 1)
                    .unwrap();
                assert_eq!(o.total(), 0);
                assert_eq!(it.ny, regs, "S,I {s},{i} ψ {psi} pixel {}", it.i);
                assert_eq!(it.ny_out, q(&c, RegId::Ny, y));
                for k in 0..3 {
                    let n = q(&c, RegId::N, Exact::new(it.l[k] * it.ny_out, lf + nyf));
                    assert_eq!(it.n[k], n);
                }
                pixels += 1;
                if it.i + 1 >= it.len {
                    break;
                }
                dp.advance(&mut it);
            }
            assert_eq!(pixels, 23);
            // the unit's Newton rows hold a stage's values exactly where it has one
            assert_eq!(it.ny.y2 != 0, i >= 1);
        }
    }
}

/// The recurrence's 1/sinψ is the setup rsqrt unit's (rows rs_*) on sin2, 1 + I clocks of
/// setup: after setup rs_* hold an instance's words and isin is its output rounded.
#[test]
fn the_recurrence_takes_isin_from_the_setup_rsqrt_unit() {
    let l0 = Datapath::new(with_rsqrt(Method::Recurrence, 14, 256, 6, 0))
        .unwrap()
        .setup_latency();
    for (s, i) in [(4, 0), (6, 2), (3, 4)] {
        let c = with_rsqrt(Method::Recurrence, 14, 256, s, i);
        let dp = Datapath::new(c.clone()).unwrap();
        assert_eq!(
            dp.setup_latency(),
            l0 + i,
            "one setup clock per Newton step"
        );
        let unit = RsqrtUnit::new(
            Rsqrt {
                seed_bits: s,
                iters: i,
            },
            &c.formats,
            c.rounding,
            c.overflow,
        );
        for psi in [3.0f64, 45.0, 120.0] {
            let (nl, np) = pair(psi.to_radians(), 0.5);
            let setup = dp.run_setup(&dp.span_from_f64(nl, np, 40).unwrap(), 0);
            let x = Exact::new(setup.rec.sin2, c.formats[RegId::Sin2].frac());
            let mut regs = RsqrtRegs::default();
            let mut o = SpanOverflow::default();
            let y = unit.eval(x, &mut regs, &mut o, 1).unwrap();
            assert_eq!(setup.rs, regs, "S,I {s},{i} ψ {psi}");
            assert_eq!(setup.rec.isin, q(&c, RegId::Isin, y));
            assert_eq!(setup.ovf.total(), 0);
        }
        // parallel normals: the zero detect gates the unit off, nothing counted
        let (nl, _) = pair(0.0, 0.5);
        let setup = dp.run_setup(&dp.span_from_f64(nl, nl, 40).unwrap(), 0);
        if setup.rec.sin2 <= 0 {
            assert_eq!((setup.rs, setup.rec.isin), (RsqrtRegs::default(), 0));
        }
        assert_eq!(setup.ovf.total(), 0);
    }
}

/// The unit's edges: nlerp's L = 0 (antiparallel normals at the middle pixel) and a
/// recurrence rs_x too coarse for a small sin2 are counted, not silent.
#[test]
fn the_units_edges_overflow_and_are_counted() {
    let c = cfg(Method::Nlerp, 14, 256);
    let dp = Datapath::new(c).unwrap();
    let (nl, _) = pair(0.0, 0.2);
    let s = dp.span_from_f64(nl, nl.map(|x| -x), 3).unwrap();
    let mut out = Vec::new();
    let o = dp.run_span(&s, &mut out);
    assert_eq!(out[1], [0, 0, 0], "L = 0 has no normal: N = 0");
    assert_eq!(
        (o.count(RegId::NyX), o.count(RegId::Ny)),
        (1, 1),
        "{}",
        o.summary()
    );
    assert_eq!(o.total(), 2);

    let mut c = cfg(Method::Recurrence, 14, 256);
    c.formats.set(RegId::RsX, "u8f4".parse().unwrap()); // LSB 1/16 > sin²(2°)
    let dp = Datapath::new(c.clone()).unwrap();
    let (nl, np) = pair(2f64.to_radians(), 0.2);
    let s = dp.span_from_f64(nl, np, 9).unwrap();
    let setup = dp.run_setup(&s, 0);
    assert!(setup.rec.sin2 > 0);
    assert_eq!(setup.ovf.count(RegId::RsX), 1, "{}", setup.ovf.summary());
    assert_eq!(setup.ovf.count(RegId::Isin), 1);
    assert_eq!(setup.rec.isin, c.formats[RegId::Isin].max_raw());
}

/// Each Newton step brings the method nearer its ideal (a 4-bit seed is off by a few
/// percent; a step squares that), at formats wide enough for the unit's error to dominate.
#[test]
fn more_newton_steps_bring_both_methods_nearer_their_ideal() {
    for method in [Method::Nlerp, Method::Recurrence] {
        let errs: Vec<f64> = (0..=2)
            .map(|i| {
                let dp = Datapath::new(with_rsqrt(method, 24, 64, 4, i)).unwrap();
                let mut worst: f64 = 0.0;
                for (k, psi) in [10.0f64, 35.0, 70.0, 100.0].into_iter().enumerate() {
                    let (nl, np) = pair(psi.to_radians(), 0.3 * k as f64);
                    let s = dp.span_from_f64(nl, np, 64).unwrap();
                    let (e, o) = if method == Method::Nlerp {
                        max_err(&dp, &s, |t| nlerp(nl, np, t))
                    } else {
                        max_err(&dp, &s, |t| slerp(nl, np, t))
                    };
                    assert_eq!(o, 0);
                    worst = worst.max(e);
                }
                worst
            })
            .collect();
        assert!(
            errs[0] > 1e-3 && errs[1] < errs[0] / 10.0 && errs[2] < errs[1] / 10.0,
            "{method}: {errs:?}"
        );
    }
}
