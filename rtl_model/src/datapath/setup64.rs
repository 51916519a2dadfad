//! The setup stage in `i64`, for the batch driver: the steps of `setup.rs` on 64-bit
//! mantissas, every operation checked. A span whose exact intermediates all fit gets the same
//! registers and overflow accounting bit for bit (the arithmetic is exact either way: only the
//! integer type differs); the first operation that would not fit abandons the span to the
//! general `i128` path. Quantizations take the fast path only for an in-range result of a
//! right shift or an exact left shift; rounding ties, wrap and saturation beyond that are the
//! general `quantize_raw`'s, called with the same exact value.

use super::{Datapath, SetupRegs, SetupStep, SpanOverflow};
use crate::config::RegId;
use crate::fixed_point::{quantize_raw, reciprocal_raw, Rounding};

/// An exact value `m · 2^-f` with an `i64` mantissa.
#[derive(Clone, Copy, Debug)]
struct E {
    m: i64,
    f: i32,
}

#[inline(always)]
fn shl(m: i64, s: i32) -> Option<i64> {
    if s >= 63 {
        return (m == 0).then_some(0);
    }
    let r = m << s;
    (r >> s == m).then_some(r)
}

impl E {
    #[inline(always)]
    fn new(m: i128, f: i32) -> E {
        E { m: m as i64, f }
    }
    #[inline(always)]
    fn aligned(self, o: E) -> Option<(i64, i64, i32)> {
        let f = self.f.max(o.f);
        Some((shl(self.m, f - self.f)?, shl(o.m, f - o.f)?, f))
    }
    #[inline(always)]
    fn add(self, o: E) -> Option<E> {
        let (a, b, f) = self.aligned(o)?;
        Some(E {
            m: a.checked_add(b)?,
            f,
        })
    }
    #[inline(always)]
    fn sub(self, o: E) -> Option<E> {
        let (a, b, f) = self.aligned(o)?;
        Some(E {
            m: a.checked_sub(b)?,
            f,
        })
    }
    #[inline(always)]
    fn mul(self, o: E) -> Option<E> {
        Some(E {
            m: self.m.checked_mul(o.m)?,
            f: self.f + o.f,
        })
    }
}

impl Datapath {
    /// Whether every register's raw value fits an `i64` with room for the checked arithmetic.
    pub(super) fn setup_fits_i64(&self) -> bool {
        RegId::ALL.iter().all(|&r| self.format(r).width() <= 62)
    }

    #[inline(always)]
    fn e(&self, reg: RegId, raw: i128) -> E {
        E::new(raw, self.format(reg).frac())
    }

    /// `q_reg(e)`, as `Datapath::q`.
    #[inline(always)]
    fn q64(&self, reg: RegId, e: E, s: &mut SetupRegs, cycle: u32) -> i128 {
        let dst = self.format(reg);
        let shift = e.f - dst.frac();
        let fast = if shift > 0 && shift < 63 {
            let k = shift as u32;
            let q = e.m >> k;
            Some(match self.rounding {
                Rounding::Trunc => q,
                r => {
                    let rem = (e.m as u64) & ((1u64 << k) - 1);
                    let half = 1u64 << (k - 1);
                    let up = match r {
                        Rounding::Nearest => rem >= half,
                        _ => rem > half || (rem == half && q & 1 == 1),
                    };
                    q + up as i64
                }
            })
        } else if shift <= 0 {
            shl(e.m, -shift)
        } else {
            None
        };
        match fast {
            Some(q) if (dst.min_raw() as i64..=dst.max_raw() as i64).contains(&q) => q as i128,
            _ => {
                let (raw, o) = quantize_raw(e.m as i128, e.f, dst, self.rounding, self.overflow);
                s.ovf.note(reg, cycle, o);
                raw
            }
        }
    }

    /// Every setup step in `i64`, or `None` (with `s` half written) where an intermediate
    /// does not fit: the caller then runs the general steps from the latched inputs.
    pub(super) fn setup_i64(&self, s: &mut SetupRegs) -> Option<()> {
        use RegId::*;
        for (k, step) in self.schedule().iter().enumerate() {
            let cycle = k as u32 + 1;
            match *step {
                SetupStep::Prep => {
                    let mut dot = E { m: 0, f: 0 };
                    for c in 0..3 {
                        dot = dot.add(self.e(In, s.nl[c]).mul(self.e(In, s.np[c]))?)?;
                    }
                    s.r = self.q64(R, dot, s, cycle);
                    for c in 0..3 {
                        let e = self.e(In, s.nl[c]).add(self.e(In, s.np[c]))?;
                        s.s[c] = self.q64(S, e, s, cycle);
                    }
                    s.dt = self.dt_rom(s.len, &mut s.ovf, cycle);
                }
                SetupStep::H(j) => {
                    let (coef, coef_overflows) = self.coefficients();
                    if coef.is_empty() {
                        s.h = self.exact_h(s, cycle);
                        continue;
                    }
                    let n = coef.len() - 1;
                    if j == 0 {
                        for _ in 0..coef_overflows {
                            s.ovf.record(Coef, cycle);
                        }
                    }
                    let acc = if j == 0 {
                        self.e(Coef, coef[n])
                    } else {
                        self.e(H, s.h)
                    };
                    let e = acc
                        .mul(self.e(R, s.r))?
                        .add(self.e(Coef, coef[n - 1 - j]))?;
                    s.h = self.q64(H, e, s, cycle);
                }
                SetupStep::G => {
                    let four_h = E {
                        m: s.h as i64,
                        f: self.format(H).frac() - 2,
                    };
                    let k2 = E { m: 2, f: 0 }.sub(four_h)?;
                    for c in 0..3 {
                        let e = k2.mul(self.e(S, s.s[c]))?;
                        s.g[c] = self.q64(G, e, s, cycle);
                    }
                }
                SetupStep::PQ => {
                    for c in 0..3 {
                        let nl = self.e(In, s.nl[c]);
                        let e = self.e(In, s.np[c]).sub(nl)?.sub(self.e(G, s.g[c]))?;
                        s.p[c] = self.q64(P, e, s, cycle);
                        s.q[c] = self.q64(Q, nl, s, cycle);
                    }
                }
                SetupStep::Diff => {
                    let dt = self.e(Dt, s.dt);
                    for c in 0..3 {
                        let gdt = self.e(G, s.g[c]).mul(dt)?;
                        let w0 = gdt.add(self.e(P, s.p[c]))?.mul(dt)?;
                        s.w0[c] = self.q64(W, w0, s, cycle);
                        let d = gdt.mul(dt)?;
                        let d = E { m: d.m, f: d.f - 1 };
                        s.d[c] = self.q64(D, d, s, cycle);
                    }
                }
                // the quadratic's path alone: other methods take the general steps
                _ => return None,
            }
        }
        Some(())
    }

    /// The reciprocal ROM's entry for the span's length, by `u64` division where the format
    /// allows (the same rounding of the exact rational as `reciprocal_raw`).
    #[inline(always)]
    pub(super) fn dt_rom(&self, len: u32, ovf: &mut SpanOverflow, cycle: u32) -> i128 {
        if len < 2 {
            return 0;
        }
        let fmt = self.format(RegId::Dt);
        let d = (len - 1) as u64;
        let f = fmt.frac();
        if (0..63).contains(&f) {
            let num = 1u64 << f;
            let (q, rem) = (num / d, num % d);
            let up = match self.rounding {
                Rounding::Trunc => false,
                Rounding::Nearest => rem >= d - rem,
                Rounding::Even => rem > d - rem || (rem == d - rem && q & 1 == 1),
            };
            let q = q + up as u64;
            if q <= fmt.max_raw() as u64 {
                return q as i128;
            }
        }
        let (raw, o) = reciprocal_raw(d, fmt, self.rounding, self.overflow);
        ovf.note(RegId::Dt, cycle, o);
        raw
    }
}

#[cfg(test)]
pub(super) mod tests {
    use crate::config::{DatapathConfig, HMethod, RegId};
    use crate::datapath::SpanInput;
    use crate::fixed_point::{Format, OverflowMode, Rounding};
    use crate::Datapath;
    use proptest::prelude::*;

    /// Design points around the `--frac` shorthand with every register's width and fraction
    /// moved at random: narrow ones overflow, wide ones (up to 62 bits, and past it, where the
    /// i64 path is off) make the checked arithmetic fall back.
    pub(in crate::datapath) fn design_point() -> impl Strategy<Value = DatapathConfig> {
        (
            2u32..=30,
            1u32..=2000,
            prop::sample::select(vec![
                HMethod::Exact,
                HMethod::Cheb2,
                HMethod::Cheb3,
                HMethod::Poly(vec![0.70, -0.29, 0.09, 0.01]),
            ]),
            prop::sample::select(Rounding::ALL.to_vec()),
            prop::sample::select(OverflowMode::ALL.to_vec()),
            prop::collection::vec((-8i32..=30, -6i32..=28), RegId::ALL.len()),
        )
            .prop_map(|(frac, max_len, h, rounding, overflow, tweaks)| {
                let mut cfg = DatapathConfig::from_frac(frac, None, None, max_len).unwrap();
                cfg.h = h;
                cfg.rounding = rounding;
                cfg.overflow = overflow;
                for (reg, (dw, df)) in RegId::ALL.into_iter().zip(tweaks) {
                    let f = cfg.formats.get(reg);
                    let w = (f.width() as i32 + dw).clamp(2, 64) as u32;
                    let fr = f.frac() + df;
                    if let Ok(nf) = Format::new(f.is_signed(), w, fr) {
                        cfg.formats.set(reg, nf);
                    }
                }
                cfg
            })
            .prop_filter("buildable", |c| Datapath::new(c.clone()).is_ok())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]

        #[test]
        fn i64_setup_equals_the_general_setup(
            cfg in design_point(),
            raw in prop::collection::vec(any::<i64>(), 6),
            len in any::<u32>(),
            in_overflows in 0u8..3,
        ) {
            let dp = Datapath::new(cfg).unwrap();
            let f = dp.format(RegId::In);
            // any raw inputs of the `in` format, not only unit vectors
            let span = (f.max_raw() - f.min_raw() + 1) as u128;
            let w = |k: usize| f.min_raw() + ((raw[k] as u128) % span) as i128;
            let input = SpanInput {
                nl: [w(0), w(1), w(2)],
                np: [w(3), w(4), w(5)],
                len: len % dp.config().max_len + 1,
                in_overflows,
            };
            let general = dp.run_setup_general(&input, 7);
            if dp.setup64 {
                let mut s = crate::datapath::SetupRegs::accept(&input, 7);
                if dp.setup_i64(&mut s).is_some() {
                    prop_assert_eq!(s, general);
                }
            }
            prop_assert_eq!(dp.run_setup(&input, 7), general);
        }
    }

    #[test]
    fn the_default_design_point_takes_the_i64_path() {
        let dp = Datapath::new(DatapathConfig::default()).unwrap();
        assert!(dp.setup64);
        let input = dp
            .span_from_f64([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 100)
            .unwrap();
        let mut s = crate::datapath::SetupRegs::accept(&input, 0);
        assert!(dp.setup_i64(&mut s).is_some());
        assert_eq!(s, dp.run_setup_general(&input, 0));
    }
}
