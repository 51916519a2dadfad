//! The setup stage in plain `i64`, planned once per design point (the batch driver's fast path).
//!
//! The design point is checked, not each span: from the register formats alone (magnitude bounds, the rules of `config::widths`),
//! every exact intermediate of every span has at most 62 bits of magnitude (or 126: then the
//! same code runs in `i128`, for wide fraction counts), so the steps run as straight-line
//! unchecked arithmetic with every alignment shift, rounding shift and range worked out when
//! the design point is built ([`NarrowSetup::plan`]). The arithmetic is
//! exact either way (only the integer type differs), and each quantization is the general one
//! for an in-range result; a result out of range (rare) goes to the general `quantize_raw`
//! with the same exact value, so wrap and saturation have one implementation. Proven equal to
//! the general steps, registers and overflow accounting bit for bit, by proptest.
//!
//! Only the quadratic's setup with the h methods listed in [`HPlan::of`] takes this path: any
//! other h method, or a schedule that is not the quadratic's, plans `None`, and the batch
//! driver runs the general steps.

use super::adder::{rounding_code, EVEN, NEAREST, TRUNC};
use super::{Datapath, SetupRegs, SetupStep, SpanInput, SpanOverflow};
use crate::config::{HMethod, RegId};
use crate::fixed_point::{quantize_raw, reciprocal_raw, Format, OverflowMode, Rounding};
use std::ops::{Add, BitAnd, Mul, Shl, Shr, Sub};

/// The integer the steps run in: `i64`, or `i128` where an intermediate needs more.
trait Lane:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Shl<u32, Output = Self>
    + Shr<u32, Output = Self>
    + BitAnd<Output = Self>
    + PartialOrd
{
    /// Most magnitude bits an intermediate may have (|v| <= 2^LIMIT), so that a rounding
    /// bias can be added without leaving the type.
    const LIMIT: u32;
    fn of(x: i64) -> Self;
    fn wide(self) -> i128;
}

impl Lane for i64 {
    const LIMIT: u32 = 62;
    #[inline(always)]
    fn of(x: i64) -> Self {
        x
    }
    #[inline(always)]
    fn wide(self) -> i128 {
        self as i128
    }
}

impl Lane for i128 {
    const LIMIT: u32 = 126;
    #[inline(always)]
    fn of(x: i64) -> Self {
        x as i128
    }
    #[inline(always)]
    fn wide(self) -> i128 {
        self
    }
}

/// Registers stay in `i64`: no format is wider than this.
const REG_LIMIT: u32 = 62;

/// The bound of an exact intermediate `m · 2^-frac` over every operand value: |m| <= 2^mag,
/// within the lane's `limit` bits.
#[derive(Clone, Copy, Debug)]
struct Bound {
    mag: u32,
    frac: i32,
    limit: u32,
}

impl Bound {
    fn fit(self) -> Option<Bound> {
        (self.mag <= self.limit).then_some(self)
    }
    fn reg(f: Format, limit: u32) -> Option<Bound> {
        if f.width() > REG_LIMIT {
            return None;
        }
        Bound {
            mag: f.magnitude_bits(),
            frac: f.frac(),
            limit,
        }
        .fit()
    }
    fn constant(mag: u32, frac: i32, limit: u32) -> Bound {
        Bound { mag, frac, limit }
    }
    fn scaled(self, frac: i32) -> Bound {
        Bound { frac, ..self }
    }
    fn mul(self, o: Bound) -> Option<Bound> {
        Bound {
            mag: self.mag + o.mag,
            frac: self.frac + o.frac,
            ..self
        }
        .fit()
    }
    /// A sum or a difference at the finer binary point, with the left shifts aligning each.
    fn add(self, o: Bound) -> Option<(Bound, Align)> {
        let f = self.frac.max(o.frac);
        let (a, b) = ((f - self.frac) as u32, (f - o.frac) as u32);
        let mag = (self.mag.checked_add(a)?).max(o.mag.checked_add(b)?) + 1;
        let sum = Bound {
            mag,
            frac: f,
            ..self
        };
        Some((sum.fit()?, Align { a, b }))
    }
}

/// The left shifts that bring the two operands of a sum to one binary point.
#[derive(Clone, Copy, Debug)]
struct Align {
    a: u32,
    b: u32,
}

impl Align {
    #[inline(always)]
    fn add<T: Lane>(self, x: T, y: T) -> T {
        (x << self.a) + (y << self.b)
    }
    #[inline(always)]
    fn sub<T: Lane>(self, x: T, y: T) -> T {
        (x << self.a) - (y << self.b)
    }
}

/// One quantization `q_reg(e)` of an exact value with a fixed binary point.
#[derive(Clone, Copy, Debug)]
struct Site {
    reg: RegId,
    dst: Format,
    src_frac: i32,
    /// Left shift (more fraction bits in `dst`) or rounding right shift (fewer).
    left: bool,
    shift: u32,
    min: i64,
    max: i64,
}

impl Site {
    fn new(reg: RegId, src: Bound, dst: Format) -> Option<Site> {
        if dst.width() > REG_LIMIT {
            return None;
        }
        let d = src.frac - dst.frac();
        if d < 0 {
            Bound {
                mag: src.mag.checked_add(d.unsigned_abs())?,
                ..src
            }
            .fit()?;
        } else if d > src.limit as i32 {
            return None;
        }
        Some(Site {
            reg,
            dst,
            src_frac: src.frac,
            left: d <= 0,
            shift: d.unsigned_abs(),
            min: dst.min_raw() as i64,
            max: dst.max_raw() as i64,
        })
    }

    /// `q_reg(m · 2^-src_frac)` by rounding `R`, counting an overflow at `cycle`.
    #[inline(always)]
    fn q<const R: u8, T: Lane>(&self, m: T, ctx: &Ctx, ovf: &mut SpanOverflow, cycle: u32) -> i64 {
        let q = if self.left {
            m << self.shift
        } else {
            let k = self.shift;
            let one = T::of(1);
            match R {
                TRUNC => m >> k,
                NEAREST => (m + (one << (k - 1))) >> k,
                // ties to even: the bias is half, less one unless the kept part is odd
                _ => (m + (one << (k - 1)) - one + ((m >> k) & one)) >> k,
            }
        };
        if q < T::of(self.min) || q > T::of(self.max) {
            return self.overflowed(m.wide(), ctx, ovf, cycle);
        }
        q.wide() as i64
    }

    #[cold]
    #[inline(never)]
    fn overflowed(&self, m: i128, ctx: &Ctx, ovf: &mut SpanOverflow, cycle: u32) -> i64 {
        let (raw, o) = quantize_raw(m, self.src_frac, self.dst, ctx.rounding, ctx.overflow);
        ovf.note(self.reg, cycle, o);
        raw as i64
    }
}

#[derive(Clone, Copy, Debug)]
struct Ctx {
    rounding: Rounding,
    overflow: OverflowMode,
}

/// How the setup stage gets h on this path.
#[derive(Clone, Debug)]
enum HPlan {
    /// The ideal value of r, in f64 (the general path's own function).
    Exact,
    /// Horner steps: `h = q_h(c_n·r + c_(n-1))`, then `h = q_h(h·r + c_(n-1-j))`.
    Horner {
        /// Raw coefficients in `coef`, ascending powers.
        coef: Vec<i64>,
        first: (Align, Site),
        rest: (Align, Site),
    },
}

impl HPlan {
    /// The h methods this path knows. No wildcard arm, on purpose: a new h method must be
    /// placed here, as its own plan or as `None` (the general steps), and cannot take this
    /// path by accident.
    fn of(dp: &Datapath, r: Bound) -> Option<HPlan> {
        match &dp.config().h {
            HMethod::Exact => Some(HPlan::Exact),
            // the rsqrt unit (units/rsqrt.rs) runs on the general steps
            HMethod::Rsqrt { .. } => None,
            // a fitted h is a polynomial: its words are in dp.coefficients() like any other
            HMethod::Cheb2 | HMethod::Cheb3 | HMethod::Poly(_) | HMethod::Fitted(_) => {
                let (coef, _) = dp.coefficients();
                let c = Bound::reg(dp.format(RegId::Coef), r.limit)?;
                let h = Bound::reg(dp.format(RegId::H), r.limit)?;
                let hf = dp.format(RegId::H);
                let (b1, a1) = c.mul(r)?.add(c)?;
                let (b2, a2) = h.mul(r)?.add(c)?;
                Some(HPlan::Horner {
                    coef: coef.iter().map(|&x| x as i64).collect(),
                    first: (a1, Site::new(RegId::H, b1, hf)?),
                    rest: (a2, Site::new(RegId::H, b2, hf)?),
                })
            }
        }
    }
}

/// The setup registers of one span, in `i64`.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Setup64 {
    pub r: i64,
    pub h: i64,
    pub s: [i64; 3],
    pub dt: i64,
    pub g: [i64; 3],
    pub p: [i64; 3],
    pub q: [i64; 3],
    pub w0: [i64; 3],
    pub d: [i64; 3],
}

/// Every shift, range and constant of the setup steps, for one design point.
#[derive(Clone, Debug)]
pub(super) struct NarrowSetup {
    ctx: Ctx,
    /// The steps run in `i128` (some intermediate needs more than 62 bits).
    wide: bool,
    r: Site,
    s: Site,
    h: HPlan,
    coef_overflows: u32,
    /// 2 - 4h: the constant 2 and h, aligned.
    k2: Align,
    g: Site,
    /// (Np - Nl) - G
    pg: Align,
    p: Site,
    q: Site,
    /// G·dt + P
    gdt_p: Align,
    w0: Site,
    d: Site,
    /// Cycles of the G, PQ and W0D steps (prep is 1, h step j is 2 + j).
    cycle_g: u32,
    /// N = q_N(Q): pixel 0 (used by the batch driver's narrow span loop).
    n0: Site,
}

impl NarrowSetup {
    /// The plan, or `None` where some intermediate may not fit, a format is too wide, the h
    /// method is not one this path knows or the schedule is not the quadratic's.
    pub(super) fn plan(dp: &Datapath) -> Option<NarrowSetup> {
        Self::plan_in(dp, i64::LIMIT).or_else(|| Self::plan_in(dp, i128::LIMIT))
    }

    fn plan_in(dp: &Datapath, limit: u32) -> Option<NarrowSetup> {
        use RegId::*;
        let steps = dp.config().h.steps();
        let mut quadratic = vec![SetupStep::Prep];
        quadratic.extend((0..steps).map(SetupStep::H));
        quadratic.extend([SetupStep::G, SetupStep::PQ, SetupStep::Diff]);
        if dp.schedule() != quadratic.as_slice() {
            return None;
        }
        let f = |r: RegId| dp.format(r);
        let b = |r: RegId| Bound::reg(dp.format(r), limit);
        let inp = b(In)?;
        let prod = inp.mul(inp)?;
        let (two, _) = prod.add(prod)?;
        let (dot, _) = two.add(prod)?;
        let (sum, _) = inp.add(inp)?;
        let r = b(R)?;
        let h = HPlan::of(dp, r)?;
        let hb = b(H)?;
        let four_h = hb.scaled(hb.frac - 2);
        let (k2b, k2) = Bound::constant(1, 0, limit).add(four_h)?;
        let s = b(S)?;
        let g = b(G)?;
        let (pb, pg) = sum.add(g)?;
        let dt = b(Dt)?;
        let gdt = g.mul(dt)?;
        let (gdt_pb, gdt_p) = gdt.add(b(P)?)?;
        let d = gdt.mul(dt)?;
        Some(NarrowSetup {
            ctx: Ctx {
                rounding: dp.config().rounding,
                overflow: dp.config().overflow,
            },
            wide: limit > i64::LIMIT,
            r: Site::new(R, dot, f(R))?,
            s: Site::new(S, sum, f(S))?,
            h,
            coef_overflows: dp.coefficients().1,
            k2,
            g: Site::new(G, k2b.mul(s)?, f(G))?,
            pg,
            p: Site::new(P, pb, f(P))?,
            q: Site::new(Q, inp, f(Q))?,
            gdt_p,
            w0: Site::new(W, gdt_pb.mul(dt)?, f(W))?,
            d: Site::new(D, d.scaled(d.frac - 1), f(D))?,
            cycle_g: 2 + steps as u32,
            // pixel 0 runs in i64 on either lane
            n0: Site::new(N, Bound::reg(f(Q), i64::LIMIT)?, f(N))?,
        })
    }

    /// The setup registers of `input`, its overflows added to `ovf` (the `in` overflows of
    /// the latch included).
    #[inline]
    pub(super) fn run(&self, dp: &Datapath, input: &SpanInput, ovf: &mut SpanOverflow) -> Setup64 {
        for _ in 0..input.in_overflows {
            ovf.record(RegId::In, 0);
        }
        match (rounding_code(self.ctx.rounding), self.wide) {
            (TRUNC, false) => self.steps::<TRUNC, i64>(dp, input, ovf),
            (NEAREST, false) => self.steps::<NEAREST, i64>(dp, input, ovf),
            (_, false) => self.steps::<EVEN, i64>(dp, input, ovf),
            (TRUNC, true) => self.steps::<TRUNC, i128>(dp, input, ovf),
            (NEAREST, true) => self.steps::<NEAREST, i128>(dp, input, ovf),
            (_, true) => self.steps::<EVEN, i128>(dp, input, ovf),
        }
    }

    /// [`run`](Self::run) as the general path's registers.
    pub(super) fn run_regs(&self, dp: &Datapath, input: &SpanInput, span: u64) -> SetupRegs {
        let mut ovf = SpanOverflow::default();
        let x = self.run(dp, input, &mut ovf);
        let w = |v: [i64; 3]| v.map(|c| c as i128);
        SetupRegs {
            span,
            nl: input.nl,
            np: input.np,
            len: input.len,
            r: x.r as i128,
            h: x.h as i128,
            s: w(x.s),
            dt: x.dt as i128,
            g: w(x.g),
            p: w(x.p),
            q: w(x.q),
            w0: w(x.w0),
            d: w(x.d),
            // no rsqrt unit on this path (HPlan::of), no other method's registers
            ovf,
            ..SetupRegs::default()
        }
    }

    #[inline(always)]
    fn steps<const R: u8, T: Lane>(
        &self,
        dp: &Datapath,
        input: &SpanInput,
        ovf: &mut SpanOverflow,
    ) -> Setup64 {
        let c = &self.ctx;
        let t = |x: i64| T::of(x);
        let nl = input.nl.map(|x| t(x as i64));
        let np = input.np.map(|x| t(x as i64));
        let mut x = Setup64::default();
        // prep (cycle 1): r, S, dt
        let dot = nl[0] * np[0] + nl[1] * np[1] + nl[2] * np[2];
        x.r = self.r.q::<R, T>(dot, c, ovf, 1);
        for k in 0..3 {
            x.s[k] = self.s.q::<R, T>(nl[k] + np[k], c, ovf, 1);
        }
        x.dt = dp.dt_rom(input.len, ovf, 1) as i64;
        // h (cycles 2 ..)
        match &self.h {
            HPlan::Exact => x.h = dp.exact_h_of(x.r as i128, ovf, 2) as i64,
            HPlan::Horner { coef, first, rest } => {
                for _ in 0..self.coef_overflows {
                    ovf.record(RegId::Coef, 2);
                }
                let n = coef.len() - 1;
                let (a, site) = first;
                let e = a.add(t(coef[n]) * t(x.r), t(coef[n - 1]));
                x.h = site.q::<R, T>(e, c, ovf, 2);
                let (a, site) = rest;
                for j in 1..n {
                    let e = a.add(t(x.h) * t(x.r), t(coef[n - 1 - j]));
                    x.h = site.q::<R, T>(e, c, ovf, 2 + j as u32);
                }
            }
        }
        // G, PQ, W0D
        let cg = self.cycle_g;
        let k2 = self.k2.sub(t(2), t(x.h));
        for k in 0..3 {
            x.g[k] = self.g.q::<R, T>(k2 * t(x.s[k]), c, ovf, cg);
        }
        for k in 0..3 {
            let e = self.pg.sub(np[k] - nl[k], t(x.g[k]));
            x.p[k] = self.p.q::<R, T>(e, c, ovf, cg + 1);
            x.q[k] = self.q.q::<R, T>(nl[k], c, ovf, cg + 1);
        }
        let dt = t(x.dt);
        for k in 0..3 {
            let gdt = t(x.g[k]) * dt;
            let e = self.gdt_p.add(gdt, t(x.p[k])) * dt;
            x.w0[k] = self.w0.q::<R, T>(e, c, ovf, cg + 2);
            x.d[k] = self.d.q::<R, T>(gdt * dt, c, ovf, cg + 2);
        }
        x
    }

    /// `q_N(Q)`: pixel 0 of the fdiff loop.
    #[inline(always)]
    pub(super) fn pixel0(&self, q: i64, ovf: &mut SpanOverflow, cycle: u32) -> i64 {
        match rounding_code(self.ctx.rounding) {
            TRUNC => self.n0.q::<TRUNC, i64>(q, &self.ctx, ovf, cycle),
            NEAREST => self.n0.q::<NEAREST, i64>(q, &self.ctx, ovf, cycle),
            _ => self.n0.q::<EVEN, i64>(q, &self.ctx, ovf, cycle),
        }
    }
}

impl Datapath {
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
mod tests {
    use crate::config::{DatapathConfig, HMethod, RegId};
    use crate::datapath::{SetupRegs, SpanInput};
    use crate::fixed_point::{Format, OverflowMode, Rounding};
    use crate::Datapath;
    use proptest::prelude::*;

    /// The `--frac` design point with these modes and every register's width moved by `dw`
    /// (kept in 2..=max_width) and its fraction by `df`; a move that makes no format is skipped.
    fn moved(
        frac: u32,
        max_len: u32,
        h: HMethod,
        rounding: Rounding,
        overflow: OverflowMode,
        tweaks: &[(i32, i32)],
        max_width: i32,
    ) -> DatapathConfig {
        let mut cfg = DatapathConfig::from_frac(frac, None, None, max_len).unwrap();
        cfg.h = h;
        cfg.rounding = rounding;
        cfg.overflow = overflow;
        for (reg, &(dw, df)) in RegId::ALL.into_iter().zip(tweaks) {
            let f = cfg.formats.get(reg);
            let w = (f.width() as i32 + dw).clamp(2, max_width) as u32;
            if let Ok(nf) = Format::new(f.is_signed(), w, f.frac() + df) {
                cfg.formats.set(reg, nf);
            }
        }
        cfg
    }

    /// Design points near the `--frac` shorthand that this path plans: every register moved by
    /// a few bits (narrow ones overflow and wrap or saturate), every h method and mode.
    fn narrow_point() -> impl Strategy<Value = DatapathConfig> {
        (
            2u32..=26,
            1u32..=3000,
            prop::sample::select(vec![
                HMethod::Exact,
                HMethod::Cheb2,
                HMethod::Cheb3,
                HMethod::Poly(vec![0.70, -0.29, 0.09, 0.01]),
                HMethod::Poly(vec![3.5, -1.25]),
            ]),
            prop::sample::select(Rounding::ALL.to_vec()),
            prop::sample::select(OverflowMode::ALL.to_vec()),
            prop::collection::vec((-6i32..=6, -4i32..=4), RegId::ALL.len()),
        )
            .prop_map(|(frac, max_len, h, rounding, overflow, tweaks)| {
                moved(frac, max_len, h, rounding, overflow, &tweaks, 62)
            })
            .prop_filter("planned narrow", |c| {
                Datapath::new(c.clone()).is_ok_and(|dp| dp.narrow.is_some())
            })
    }

    /// Design points around the `--frac` shorthand with every register's width and fraction
    /// moved at random: narrow ones overflow, wide ones (up to 62 bits, and past it, where the
    /// i64 path is off) make the checked arithmetic fall back.
    fn design_point() -> impl Strategy<Value = DatapathConfig> {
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
                moved(frac, max_len, h, rounding, overflow, &tweaks, 64)
            })
            .prop_filter("buildable", |c| Datapath::new(c.clone()).is_ok())
    }

    /// Any raw inputs of the `in` format (not only unit vectors) and any length.
    fn input(dp: &Datapath, raw: &[i64], len: u32, in_overflows: u8) -> SpanInput {
        let f = dp.format(RegId::In);
        let span = (f.max_raw() - f.min_raw() + 1) as u128;
        let w = |k: usize| f.min_raw() + ((raw[k] as u128) % span) as i128;
        SpanInput {
            nl: [w(0), w(1), w(2)],
            np: [w(3), w(4), w(5)],
            len: len % dp.config().max_len + 1,
            in_overflows,
        }
    }

    /// The general span as the cycle driver runs it: the setup steps, then one pixel per edge.
    fn general_span(
        dp: &Datapath,
        s: &SpanInput,
    ) -> (Vec<[i128; 3]>, crate::datapath::SpanOverflow) {
        let mut it = dp.load(&dp.run_setup_general(s, 0));
        let mut out = vec![it.n];
        for _ in 1..s.len {
            dp.advance(&mut it);
            out.push(it.n);
        }
        (out, it.ovf)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]

        /// Registers and overflow accounting (counts and first cycles), bit for bit.
        #[test]
        fn narrow_setup_equals_the_general_setup(
            cfg in narrow_point(),
            raw in prop::collection::vec(any::<i64>(), 6),
            len in any::<u32>(),
            in_overflows in 0u8..3,
        ) {
            let dp = Datapath::new(cfg).unwrap();
            let s = input(&dp, &raw, len, in_overflows);
            let plan = dp.narrow.as_ref().expect("filtered");
            prop_assert_eq!(plan.run_regs(&dp, &s, 7), dp.run_setup_general(&s, 7));
        }

        /// The batch driver's whole span on this path: every pixel and the span's overflows.
        #[test]
        fn narrow_span_equals_the_general_span(
            cfg in narrow_point(),
            raw in prop::collection::vec(any::<i64>(), 6),
            len in 0u32..40,
        ) {
            let dp = Datapath::new(cfg).unwrap();
            let s = input(&dp, &raw, len, 0);
            let mut out = Vec::new();
            let ovf = dp.run_span(&s, &mut out);
            prop_assert_eq!((out, ovf), general_span(&dp, &s));
        }

        /// Where the wider design points plan this path, it agrees too; where they do not, the
        /// batch driver's setup is still the general one.
        #[test]
        fn wide_design_points_agree_or_fall_back(
            cfg in design_point(),
            raw in prop::collection::vec(any::<i64>(), 6),
            len in any::<u32>(),
        ) {
            let dp = Datapath::new(cfg).unwrap();
            let s = input(&dp, &raw, len, 1);
            prop_assert_eq!(dp.run_setup(&s, 3), dp.run_setup_general(&s, 3));
        }
    }

    /// The `--frac` design points a sweep explores take this path, for every h method and
    /// mode, up to --frac 26.
    #[test]
    fn frac_design_points_are_planned_narrow() {
        for frac in 2..=26 {
            for max_len in [1, 16, 256, 4096] {
                for h in [HMethod::Exact, HMethod::Cheb2, HMethod::Cheb3] {
                    for rounding in Rounding::ALL {
                        let mut cfg = DatapathConfig::from_frac(frac, None, None, max_len).unwrap();
                        cfg.h = h.clone();
                        cfg.rounding = rounding;
                        let dp = Datapath::new(cfg).unwrap();
                        assert!(
                            dp.narrow.is_some(),
                            "--frac {frac} max_len {max_len} {h:?} {rounding:?}"
                        );
                    }
                }
            }
        }
    }

    /// A format too wide for `i64` plans no narrow setup (the general steps run instead).
    #[test]
    fn a_wide_format_falls_back() {
        let mut cfg = DatapathConfig::default();
        cfg.formats.set(RegId::G, Format::signed(63, 40));
        let dp = Datapath::new(cfg).unwrap();
        assert!(dp.narrow.is_none());
        let s = dp
            .span_from_f64([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 9)
            .unwrap();
        assert_eq!(dp.run_setup(&s, 0), dp.run_setup_general(&s, 0));
        let _ = SetupRegs::accept(&s, 0);
    }
}
