//! nlerp and the recurrence: their bits against float references, their edge cases (ψ = 0,
//! len 1 and 2, ψ > 90°), and their overflow accounting.

use rtl_model::config::{DatapathConfig, Method, RegId};
use rtl_model::datapath::SpanInput;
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
