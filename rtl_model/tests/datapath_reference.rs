//! An independent integer reference of the datapath, written from the crate docs' order of
//! operations with plain i128 arithmetic (no code shared with the model), and the differential
//! proptests: model == reference, and cycle driver == batch driver, bit for bit.

use proptest::prelude::*;
use rtl_model::config::{DatapathConfig, HMethod, IterMethod, Method, RegId, NREG};
use rtl_model::datapath::{Simulator, SpanInput};
use rtl_model::fixed_point::{Format, Fx, OverflowMode, Rounding};
use rtl_model::Datapath;

// ---------------------------------------------------------------- the reference ----------

/// n · 2^-shift rounded to an integer, by Euclidean division.
fn rescale(n: i128, shift: i32, rnd: Rounding) -> i128 {
    if shift <= 0 {
        return n
            .checked_mul(1i128 << (-shift))
            .expect("reference stays in i128");
    }
    let d = 1i128 << shift;
    let (q, r) = (n.div_euclid(d), n.rem_euclid(d));
    match rnd {
        Rounding::Trunc => q,
        Rounding::Nearest => q + (2 * r >= d) as i128,
        Rounding::Even => q + (2 * r > d || (2 * r == d && q.rem_euclid(2) == 1)) as i128,
    }
}

fn fit(q: i128, f: Format, ovf: OverflowMode) -> i128 {
    let (lo, hi) = if f.is_signed() {
        (-(1i128 << (f.width() - 1)), (1i128 << (f.width() - 1)) - 1)
    } else {
        (0, (1i128 << f.width()) - 1)
    };
    if (lo..=hi).contains(&q) {
        return q;
    }
    match ovf {
        OverflowMode::Sat => q.clamp(lo, hi),
        OverflowMode::Wrap => lo + (q - lo).rem_euclid(1i128 << f.width()),
    }
}

struct Ref<'a> {
    cfg: &'a DatapathConfig,
}

/// A value n · 2^-frac.
#[derive(Clone, Copy)]
struct V(i128, i32);

fn at(v: V, f: i32) -> i128 {
    v.0 * (1i128 << (f - v.1))
}
fn plus(a: V, b: V) -> V {
    let f = a.1.max(b.1);
    V(at(a, f) + at(b, f), f)
}
fn minus(a: V, b: V) -> V {
    let f = a.1.max(b.1);
    V(at(a, f) - at(b, f), f)
}
fn times(a: V, b: V) -> V {
    V(a.0 * b.0, a.1 + b.1)
}

/// An f64 as n · 2^-frac, from its bits.
fn f64_exact(v: f64) -> V {
    let bits = v.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let man = (bits & ((1 << 52) - 1)) as i128;
    let (m, e) = if exp == 0 {
        (man, -1074)
    } else {
        (man | (1 << 52), exp - 1075)
    };
    V(if v < 0.0 { -m } else { m }, -e)
}

impl Ref<'_> {
    fn fmt(&self, r: RegId) -> Format {
        self.cfg.formats.get(r)
    }
    fn v(&self, r: RegId, raw: i128) -> V {
        V(raw, self.fmt(r).frac())
    }
    fn q(&self, r: RegId, v: V) -> i128 {
        let f = self.fmt(r);
        fit(
            rescale(v.0, v.1 - f.frac(), self.cfg.rounding),
            f,
            self.cfg.overflow,
        )
    }
    fn q_rnd(&self, r: RegId, v: V, rnd: Rounding) -> i128 {
        let f = self.fmt(r);
        fit(rescale(v.0, v.1 - f.frac(), rnd), f, self.cfg.overflow)
    }

    /// h by the rsqrt unit, from its documentation (`rtl_model::units::rsqrt`); `rs` gets the
    /// unit's registers x, y0, y2, xy2, y.
    fn rsqrt_h(&self, r: i128, rs: &mut [i128; 5]) -> i128 {
        use RegId::*;
        let u = self.cfg.h.rsqrt().unwrap();
        let fx = self.fmt(RsX).frac();
        let x = self.q(RsX, plus(V(2, 0), V(2 * r, self.fmt(R).frac())));
        rs[0] = x;
        if x <= 0 {
            return self.fmt(H).max_raw();
        }
        // 1 <= m = x·4^-j < 4: the leading one of x at p, x in [2^(p-fx), 2^(p-fx+1))
        let p = 127 - x.leading_zeros() as i32;
        let j = (p - fx).div_euclid(2);
        let m = V(x, fx + 2 * j);
        let sb = u.seed_bits as i32;
        let index = rescale(m.0, m.1 - (sb - 2), Rounding::Trunc);
        let a = index as f64 * 2f64.powi(2 - sb);
        let b = (index + 1) as f64 * 2f64.powi(2 - sb);
        let seed = 2.0 / (a.sqrt() + b.sqrt());
        let y0 = self.q_rnd(RsY0, f64_exact(seed), self.cfg.rounding);
        rs[1] = y0;
        rs[4] = self.q(RsY, self.v(RsY0, y0));
        let mut y = self.v(RsY, rs[4]);
        for _ in 0..u.iters {
            rs[2] = self.q(RsY2, times(y, y));
            rs[3] = self.q(RsXy2, times(m, self.v(RsY2, rs[2])));
            let t = minus(V(3, 0), self.v(RsXy2, rs[3]));
            let ny = times(t, y);
            rs[4] = self.q(RsY, V(ny.0, ny.1 + 1));
            y = self.v(RsY, rs[4]);
        }
        self.q(H, V(rs[4], self.fmt(RsY).frac() + j))
    }

    /// Every emitted pixel and the setup registers (r, h, G, P, Q, W0, D, then the rsqrt
    /// unit's x, y0, y2, xy2, y).
    fn run(&self, nl: [i128; 3], np: [i128; 3], len: u32) -> (Vec<[i128; 3]>, Vec<i128>) {
        use RegId::*;
        let inp = |x: i128| self.v(In, x);
        let dot = (0..3).fold(V(0, 0), |acc, c| plus(acc, times(inp(nl[c]), inp(np[c]))));
        let r = self.q(R, dot);
        let s: Vec<i128> = (0..3)
            .map(|c| self.q(S, plus(inp(nl[c]), inp(np[c]))))
            .collect();
        let fdt = self.fmt(Dt);
        let dt = if len >= 2 {
            let d = (len - 1) as i128;
            let num = 1i128 << fdt.frac();
            let (qq, rem) = (num / d, num % d);
            let up = match self.cfg.rounding {
                Rounding::Trunc => false,
                Rounding::Nearest => 2 * rem >= d,
                Rounding::Even => 2 * rem > d || (2 * rem == d && qq % 2 == 1),
            };
            fit(qq + up as i128, fdt, self.cfg.overflow)
        } else {
            0
        };
        let mut rs = [0i128; 5];
        let h = match self.cfg.h.coefficients() {
            None if self.cfg.h.rsqrt().is_some() => self.rsqrt_h(r, &mut rs),
            None => {
                let rf = r as f64 / 2f64.powi(self.fmt(R).frac());
                let ideal = 1.0 / (2.0 * (1.0 + rf)).sqrt();
                if ideal.is_finite() && ideal > 0.0 {
                    self.q_rnd(H, f64_exact(ideal), self.cfg.rounding)
                } else {
                    fit(i128::MAX / 4, self.fmt(H), OverflowMode::Sat)
                }
            }
            Some(c) => {
                let cf = self.fmt(Coef);
                let craw: Vec<i128> = c
                    .iter()
                    .map(|&x| {
                        fit(
                            rescale(f64_exact(x).0, f64_exact(x).1 - cf.frac(), Rounding::Even),
                            cf,
                            self.cfg.overflow,
                        )
                    })
                    .collect();
                let n = craw.len() - 1;
                let mut acc = self.v(Coef, craw[n]);
                let mut h = 0;
                for j in 0..n {
                    h = self.q(
                        H,
                        plus(times(acc, self.v(R, r)), self.v(Coef, craw[n - 1 - j])),
                    );
                    acc = self.v(H, h);
                }
                h
            }
        };
        let k = minus(V(2, 0), V(4 * h, self.fmt(H).frac()));
        let g: Vec<i128> = (0..3)
            .map(|c| self.q(G, times(k, self.v(S, s[c]))))
            .collect();
        let p: Vec<i128> = (0..3)
            .map(|c| self.q(P, minus(minus(inp(np[c]), inp(nl[c])), self.v(G, g[c]))))
            .collect();
        let q: Vec<i128> = (0..3).map(|c| self.q(Q, inp(nl[c]))).collect();
        let dtv = self.v(Dt, dt);
        let mut w = [0i128; 3];
        let mut d = [0i128; 3];
        for c in 0..3 {
            let gdt = times(self.v(G, g[c]), dtv);
            w[c] = self.q(W, times(plus(gdt, self.v(P, p[c])), dtv));
            let gdtdt = times(gdt, dtv);
            d[c] = self.q(D, V(2 * gdtdt.0, gdtdt.1));
        }
        let mut setup = vec![
            r, h, g[0], g[1], g[2], p[0], p[1], p[2], q[0], q[1], q[2], w[0], w[1], w[2], d[0],
            d[1], d[2],
        ];
        setup.extend(rs);
        let mut out = Vec::new();
        match self.cfg.iter {
            IterMethod::Fdiff => {
                let mut n = [0i128; 3];
                for c in 0..3 {
                    n[c] = self.q(N, self.v(Q, q[c]));
                }
                out.push(n);
                for _ in 1..len {
                    for c in 0..3 {
                        let nn = self.q(N, plus(self.v(N, n[c]), self.v(W, w[c])));
                        w[c] = self.q(W, plus(self.v(W, w[c]), self.v(D, d[c])));
                        n[c] = nn;
                    }
                    out.push(n);
                }
            }
            IterMethod::Horner => {
                for i in 0..len {
                    let t = self.q(T, times(V(i as i128, 0), dtv));
                    let tv = self.v(T, t);
                    let mut n = [0i128; 3];
                    for c in 0..3 {
                        let a = self.q(A, plus(times(self.v(G, g[c]), tv), self.v(P, p[c])));
                        n[c] = self.q(N, plus(times(self.v(A, a), tv), self.v(Q, q[c])));
                    }
                    out.push(n);
                }
            }
        }
        (out, setup)
    }
}

// ---------------------------------------------------------------- strategies -------------

/// Random design points near the `--frac` shorthand, with registers narrowed or widened at
/// random so that overflows and both rounding directions happen; formats kept small enough for
/// the plain reference to stay in i128.
fn design_point() -> impl Strategy<Value = DatapathConfig> {
    (
        4u32..=20,
        1u32..=300,
        prop::sample::select(vec![
            HMethod::Exact,
            HMethod::Cheb2,
            HMethod::Cheb3,
            HMethod::Poly(vec![0.70, -0.29, 0.09]),
            HMethod::Rsqrt {
                seed_bits: 2,
                iters: 0,
            },
            HMethod::Rsqrt {
                seed_bits: 5,
                iters: 1,
            },
            HMethod::Rsqrt {
                seed_bits: 7,
                iters: 3,
            },
        ]),
        prop::sample::select(IterMethod::ALL.to_vec()),
        prop::sample::select(Rounding::ALL.to_vec()),
        prop::sample::select(OverflowMode::ALL.to_vec()),
        prop::collection::vec((-3i32..=2, -2i32..=2), rtl_model::config::NREG),
    )
        .prop_map(|(frac, max_len, h, iter, rounding, overflow, tweaks)| {
            let mut cfg = DatapathConfig::from_frac(frac, None, None, max_len).unwrap();
            cfg.h = h;
            cfg.iter = iter;
            cfg.rounding = rounding;
            cfg.overflow = overflow;
            for (reg, (dw, df)) in RegId::ALL.into_iter().zip(tweaks) {
                let f = cfg.formats.get(reg);
                let w = (f.width() as i32 + dw).clamp(2, 48) as u32;
                let fr = (f.frac() + df).max(1);
                cfg.formats
                    .set(reg, Format::new(f.is_signed(), w, fr).unwrap());
            }
            cfg
        })
        .prop_filter("buildable", |c| c.validate().is_ok())
}

fn unit() -> impl Strategy<Value = [f64; 3]> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_filter("not zero", |(x, y, z)| x * x + y * y + z * z > 1e-6)
        .prop_map(|(x, y, z)| {
            let n = (x * x + y * y + z * z).sqrt();
            [x / n, y / n, z / n]
        })
}

fn spans(dp: &Datapath, raw: &[RawSpan]) -> Vec<SpanInput> {
    let max = dp.config().max_len;
    raw.iter()
        .map(|&(nl, np, len)| dp.span_from_f64(nl, np, (len % max + 1) as u64).unwrap())
        .collect()
}

/// End normals and a raw length (reduced modulo the design's maximum).
type RawSpan = ([f64; 3], [f64; 3], u32);

fn case() -> impl Strategy<Value = (DatapathConfig, Vec<RawSpan>)> {
    (
        design_point(),
        prop::collection::vec((unit(), unit(), 0u32..400), 1..5),
    )
}

/// nlerp and recurrence design points: `design_point`'s, the method's own registers
/// narrowed or widened at random too, with a random rsqrt unit (S 2..=8, I 0..=3).
fn method_case() -> impl Strategy<Value = (DatapathConfig, Vec<RawSpan>)> {
    (
        case(),
        prop::sample::select(vec![Method::Nlerp, Method::Recurrence]),
        prop::collection::vec((-3i32..=2, -2i32..=2), NREG - 14),
        (2u32..=8, 0u32..=3),
    )
        .prop_map(|((mut cfg, raw), method, tweaks, (seed_bits, iters))| {
            cfg.method = method;
            cfg.rsqrt = Some(rtl_model::units::Rsqrt { seed_bits, iters });
            for (reg, (dw, df)) in RegId::ALL[14..].iter().zip(tweaks) {
                let f = cfg.formats.get(*reg);
                let w = (f.width() as i32 + dw).clamp(2, 48) as u32;
                let fr = (f.frac() + df).max(1);
                cfg.formats
                    .set(*reg, Format::new(f.is_signed(), w, fr).unwrap());
            }
            (cfg, raw)
        })
        .prop_filter("buildable", |(c, _)| c.validate().is_ok())
}

fn cycle_equals_batch(cfg: DatapathConfig, raw: &[RawSpan]) -> Result<(), TestCaseError> {
    let dp = Datapath::new(cfg).unwrap();
    let spans = spans(&dp, raw);
    let mut batch = Vec::new();
    let mut batch_ovf = Vec::new();
    for s in &spans {
        batch_ovf.push(dp.run_span(s, &mut batch));
    }
    let mut cycle_px = Vec::new();
    let mut cycle_ovf = Vec::new();
    let mut sim = Simulator::new(&dp);
    let mut obs = |v: &rtl_model::datapath::CycleView<'_>| {
        if v.regs.out_valid {
            cycle_px.push(v.regs.iter.n);
        }
        if let Some((_, o)) = v.outputs.done {
            cycle_ovf.push(o);
        }
    };
    let sum = sim.run_stream(spans.iter().copied(), 1_000_000, &mut obs);
    prop_assert!(!sum.truncated);
    prop_assert_eq!(cycle_px, batch);
    prop_assert_eq!(cycle_ovf, batch_ovf);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// The methods' two drivers agree bit for bit, overflow accounting included.
    #[test]
    fn cycle_driver_matches_batch_driver_for_nlerp_and_recurrence((cfg, raw) in method_case()) {
        cycle_equals_batch(cfg, &raw)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn model_matches_the_integer_reference((cfg, raw) in case()) {
        let dp = Datapath::new(cfg.clone()).unwrap();
        let reference = Ref { cfg: &cfg };
        for s in spans(&dp, &raw) {
            let mut out = Vec::new();
            dp.run_span(&s, &mut out);
            let (want, want_setup) = reference.run(s.nl, s.np, s.len);
            prop_assert_eq!(&out, &want);
            let r = dp.run_setup(&s, 0);
            let got_setup = vec![r.r, r.h, r.g[0], r.g[1], r.g[2], r.p[0], r.p[1], r.p[2], r.q[0], r.q[1], r.q[2],
                r.w0[0], r.w0[1], r.w0[2], r.d[0], r.d[1], r.d[2],
                r.rs.x, r.rs.y0, r.rs.y2, r.rs.xy2, r.rs.y];
            prop_assert_eq!(got_setup, want_setup);
        }
    }

    #[test]
    fn cycle_driver_matches_batch_driver((cfg, raw) in case()) {
        cycle_equals_batch(cfg, &raw)?;
    }
}

// ---------------------------------------------------------------- fixed cases ------------

#[test]
fn a_span_of_length_one_emits_nl() {
    let dp = Datapath::new(DatapathConfig::default()).unwrap();
    let s = dp
        .span_from_f64([0.6, 0.8, 0.0], [0.0, 0.0, 1.0], 1)
        .unwrap();
    let mut out = Vec::new();
    dp.run_span(&s, &mut out);
    let n = dp.format(RegId::N);
    let want: Vec<i128> = [0.6, 0.8, 0.0]
        .iter()
        .map(|&v| {
            Fx::from_f64(v, dp.format(RegId::In), OverflowMode::Sat)
                .unwrap()
                .0
                .raw()
                << (n.frac() - 14)
        })
        .collect();
    assert_eq!(out, vec![[want[0], want[1], want[2]]]);
}

#[test]
fn length_zero_and_over_the_maximum_are_rejected() {
    let dp = Datapath::new(DatapathConfig::default()).unwrap();
    assert!(dp
        .span_from_f64([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 0)
        .is_err());
    assert!(dp
        .span_from_f64([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 257)
        .is_err());
    assert!(dp
        .span_from_f64([f64::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], 4)
        .is_err());
}

#[test]
fn narrow_formats_overflow_and_are_counted() {
    let mut cfg = DatapathConfig::default();
    cfg.apply_override("N=s8f7").unwrap(); // [-1, 1): Nl = (1, 0, 0) does not fit
    let dp = Datapath::new(cfg).unwrap();
    let s = dp
        .span_from_f64([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 64)
        .unwrap();
    let mut out = Vec::new();
    let ovf = dp.run_span(&s, &mut out);
    assert!(ovf.count(RegId::N) > 0, "{}", ovf.summary());
    assert_eq!(ovf.first_cycle(RegId::N), Some(dp.pixel_cycle(0)));
}

/// Regression: h was once unsigned in the `--frac` shorthand, and cheb2's first Horner partial
/// sum (c2·r + c1 = -0.306 at r = 0) overflowed it on every 90° span.
#[test]
fn h_register_holds_negative_horner_partial_sums() {
    for h in [HMethod::Cheb2, HMethod::Cheb3] {
        let cfg = DatapathConfig {
            h,
            ..DatapathConfig::default()
        };
        let dp = Datapath::new(cfg).unwrap();
        let s = dp
            .span_from_f64([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 16)
            .unwrap();
        let ovf = dp.run_span(&s, &mut Vec::new());
        assert_eq!(ovf.count(RegId::H), 0, "{}", ovf.summary());
        assert_eq!(ovf.total(), 0, "{}", ovf.summary());
    }
}
