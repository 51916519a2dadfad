//! The span-shading datapath: a setup stage and an accumulating-adder iteration stage.
//!
//! This page is the specification an RTL implementation follows. Every register has its own
//! format (see [`crate::config::Formats`]); every operation below is computed **exactly** (in a
//! 128-bit intermediate, see [`crate::fixed_point`]) and rounded **once**, into the format of the
//! register it is written to, by the design point's rounding mode, then the overflow mode is
//! applied and any overflow is counted against that register ([`SpanOverflow`]). Vectors are
//! three independent components x, y, z computed alike. `q_X(e)` below means "the exact value
//! `e` quantized into register X's format".
//!
//! # Inputs (cycle 0)
//! On a clock edge with `in_valid && in_ready`, the setup stage latches Nl, Np (raw words of the
//! `in` format) and `len` (1 ..= `max_len`). A float normal is converted to `in` by
//! nearest-even rounding before it reaches the unit; an out-of-range component counts as an `in`
//! overflow at cycle 0.
//!
//! # Setup stage (one step per clock, `setup_latency()` clocks)
//! 1. **prep**: `r = q_r(Nl.x·Np.x + Nl.y·Np.y + Nl.z·Np.z)` (one rounding for the whole dot
//!    product); `S = q_S(Nl + Np)`; `dt = ROM(len)`, a reciprocal ROM whose entry for `len >= 2`
//!    is `1/(len - 1)` rounded from the exact rational by the rounding mode into `dt`, and for
//!    `len = 1` is 0.
//! 2. **h**, one clock per Horner step. For a polynomial `c0 + c1·r + … + cn·rⁿ` the coefficients
//!    are ROM constants, rounded to nearest-even into `coef` when the design is built (an
//!    overflow there counts against `coef` in every span, at the first h cycle; a fitted
//!    `minimaxN@DEG` h takes the words [`crate::fit::lattice`] searched for this design
//!    point instead, rounding only where the search cannot run). Step 1:
//!    `h = q_h(cn·r + c(n-1))`; step j: `h = q_h(h·r + c(n-j))`; n steps in all (cheb2: 2,
//!    cheb3: 3). For `exact` h, one step: `h = q_h(1/sqrt(2(1 + r)))` where the ideal value is
//!    evaluated in IEEE-754 double precision from r's exact value (two correctly rounded
//!    operations, so the result is the same on every platform) and then rounded into `h` by the
//!    rounding mode (a software reference with no hardware: `crate::back` refuses it); where
//!    `1 + r <= 0` the ideal value is infinite: `h` takes its format's
//!    largest value under either overflow mode, and the overflow is counted.
//!    For `rsqrt:S,I` h, the rsqrt unit ([`crate::units::rsqrt`], whose page specifies it)
//!    computes 1/sqrt(x) of `x = 2 + 2r` (exact), rounded into `rs_x`: step 1 normalises x and
//!    reads the seed ROM (S address bits), steps 2 ..= I + 1 are its Newton–Raphson steps, one
//!    clock each, and the last of these `1 + I` steps writes `h = q_h(rs_y·2^-j)`. Where
//!    `rs_x <= 0` (r <= −1) the result is infinite: an `rs_x` overflow is counted, and `h` takes
//!    its format's largest value with an `h` overflow, as for `exact`.
//! 3. **G**: `G = q_G((2 - 4h)·S)` (2 - 4h is exact: a shift and a subtraction).
//! 4. **P, Q**: `P = q_P((Np - Nl) - G)`; `Q = q_Q(Nl)`.
//! 5. **W0, D**: with the exact product `G·dt` (not rounded), `W0 = q_W((G·dt + P)·dt)` and
//!    `D = q_D(2·(G·dt)·dt)`.
//!
//! The setup registers are the **shadow bank**: after the last step they hold the span's
//! coefficients until the iteration stage loads them, and the setup stage accepts the next span
//! on the very edge they are loaded (double buffering).
//!
//! # Iteration stage (one pixel per clock)
//! On the edge after the shadow bank fills (or after the current span's last pixel), the
//! iteration stage loads G, P, Q, dt, len, W = W0, D, sets the pixel counter `i = 0` and
//! computes pixel 0. Then one pixel per edge, `i = 1 ..= len - 1`:
//! * `fdiff`: pixel 0 is `N = q_N(Q)`; then `N = q_N(N + W)` and, on the same edge, `W = q_W(W
//!   + D)` (so pixel k+1 is pixel k plus the W of pixel k). D is constant.
//! * `horner`: `t = q_t(i·dt)`, `A = q_A(G·t + P)`, `N = q_N(A·t + Q)`, for every pixel from
//!   `i = 0` (t and A are wires with their own rounding, not registers).
//!
//! `out_valid` is high in every cycle N holds a pixel. A span of length 1 emits `q_N(Nl)`.
//!
//! # Reset
//! `rst` is synchronous and active high: an edge with `rst` high clears **every** register to
//! 0 — the setup registers (Nl, Np, len, r, h, S, dt, G, P, Q, W0, D, the rsqrt unit's and
//! their overflow flags),
//! the step counter (0: setup idle), the shadow-bank-full flag, the iteration registers (the
//! active bank, W, D, N, the pixel counter, the busy flag and the overflow flags). During a
//! cycle with `rst` high, `in_ready` is low (no span is taken at a reset edge). After the
//! reset edge `out_valid` is low and `in_ready` is high: the unit is empty.
//!
//! # Timing
//! Setup takes `L = 4 + (h steps)` clocks: 5 for `exact`, 6 for `cheb2`, 7 for `cheb3`,
//! `5 + I` for `rsqrt:S,I`. Setup
//! step k of a span accepted at edge `e` runs at edge `e + k`; after edge `e + L` the shadow
//! bank is full. The bank is loaded into the iteration stage on the first edge at which the
//! iteration stage is empty or holds its span's **last** pixel, so pixel 0 of span s is in N
//! after edge
//!
//! `p0(s) = max(e(s) + L + 1, p0(s-1) + len(s-1))`
//!
//! (one edge after the previous span's last pixel, `p0(s-1) + len(s-1) - 1`), and pixel i
//! after edge `p0(s) + i`. `in_ready` is high exactly when `rst` is low, the setup stage is idle
//! (step 0) and its bank is empty or is being loaded on this edge. Spans of length `len > L`
//! therefore stream back to back at one pixel per clock; a shorter span leaves idle cycles.
//! Golden sets record `e(s)` and `p0(s)` for every span, fed with `in_valid` held high while
//! spans remain (edge 0 is the reset).
//!
//! # Outputs
//! * `out_valid`: N holds a pixel (the iteration stage is busy). `out_first`: it is pixel 0;
//!   `out_last`: it is pixel `len - 1` (both may be high for a span of length 1).
//! * `busy`: a span is anywhere in the unit — setup running (step ≠ 0), the shadow bank full,
//!   or the iteration stage busy ([`Regs::unit_busy`]). Low after the reset edge and one edge
//!   after the last pixel of the last span.
//! * `ovf`: one sticky flag per register, bit k for register `RegId::ALL[k]` (in, r, h, coef,
//!   S, G, P, Q, dt, W, D, N, t, A, rs_x, rs_y0, rs_y2, rs_xy2, rs_y). The setup stage's flags are cleared when it accepts a span
//!   and set by every quantization of its steps that overflows (`coef` at the first h step if
//!   a coefficient overflowed, `dt` when the ROM entry did); when the bank is loaded, the
//!   output flags **are replaced** by the span's setup flags ORed with pixel 0's, then collect
//!   every pixel's overflows. With `out_last` they are the span's complete flags
//!   ([`SpanOverflow`] with counts reduced to flags; `in` is never set inside the unit, whose
//!   inputs are raw words).
//!
//! # Widths
//! Every exact intermediate above is a signed word whose width and binary point follow from
//! the register formats alone (a product of a- and b-bit words takes a + b bits, a sum one bit
//! more than its wider aligned operand; an unsigned register enters with a zero sign bit):
//! [`crate::config::intermediates`] lists them, `spanshade config --widths` prints them, and the
//! RTL of [`crate::back`] sizes its wires by them.

//! # Drivers
//! [`Simulator`] is the cycle driver: the pure next-state function [`next_state`] from the
//! registers and inputs to the next registers, committed at each edge, with an [`Observer`] that
//! sees the registers after every edge. [`Datapath::run_span`] is the batch driver for sweeps:
//! the same setup steps and the same pixel step, called in a loop without the pipeline control.

mod adder;
mod batch;
mod cycle;
mod iterate;
mod nlerp;
mod overflow;
mod recurrence;
mod regs;
mod setup;
mod setup_narrow;
mod span;

pub use cycle::{
    next_state, CycleView, Inputs, NoObserver, Observer, Outputs, Simulator, StreamSummary,
};
pub use overflow::SpanOverflow;
pub use recurrence::{cordic_iters, Cordic, MAX_CORDIC_ITERS};
pub use regs::{IterRegs, RecSetup, Regs, SetupRegs};
pub use span::{SpanError, SpanInput, Vec3Raw};

use crate::config::{ConfigError, DatapathConfig, HMethod, Method, RegId, NREG};
use crate::fixed_point::{quantize_raw, Exact, Format, Fx, OverflowMode, Rounding};
use crate::units::{RsqrtRows, RsqrtUnit};

/// A setup clock.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetupStep {
    Prep,
    /// Horner step j (0-based) of h, or the one `exact` step.
    H(usize),
    G,
    PQ,
    Diff,
    /// nlerp: dt = ROM(len).
    NlerpDt,
    /// nlerp: Δ = q((Np − Nl)·dt).
    NlerpDelta,
    /// Recurrence: r and dt.
    RecPrep,
    /// Recurrence: 1 − r² and V = Np − r·Nl.
    RecSin2,
    /// Recurrence: 1/sinψ by the setup rsqrt unit, clock j of its 1 + I (seed, Newton steps).
    RecIsin(u32),
    /// Recurrence: sinψ, and the vectoring CORDIC's start.
    RecSinp,
    /// Recurrence: vectoring CORDIC iteration i (z → ψ).
    Vector(u32),
    /// Recurrence: θ = ψ·dt, and the rotation CORDIC's start.
    RecTheta,
    /// Recurrence: rotation CORDIC iteration i ((x, y) → (cos θ, sin θ)).
    Rotate(u32),
    /// Recurrence: cos θ and sin θ from the CORDIC.
    RecCosSin,
    /// Recurrence: k = sin θ / sin ψ.
    RecK,
    /// Recurrence: pixel 1, N1 = c·Nl + k·V.
    RecN1,
}

impl SetupStep {
    pub fn name(self) -> &'static str {
        match self {
            SetupStep::Prep => "prep",
            SetupStep::H(_) => "h",
            SetupStep::G => "G",
            SetupStep::PQ => "PQ",
            SetupStep::Diff => "W0D",
            SetupStep::NlerpDt => "dt",
            SetupStep::NlerpDelta => "Dl",
            SetupStep::RecPrep => "prep",
            SetupStep::RecSin2 => "sin2",
            SetupStep::RecIsin(_) => "isin",
            SetupStep::RecSinp => "sinp",
            SetupStep::Vector(_) => "vector",
            SetupStep::RecTheta => "th",
            SetupStep::Rotate(_) => "rotate",
            SetupStep::RecCosSin => "cossin",
            SetupStep::RecK => "k",
            SetupStep::RecN1 => "N1",
        }
    }
}

/// A validated design point, ready to run.
#[derive(Clone, Debug)]
pub struct Datapath {
    cfg: DatapathConfig,
    fmt: [Format; NREG],
    rounding: Rounding,
    overflow: OverflowMode,
    /// Polynomial coefficients of h, raw in `coef`, ascending powers (empty for exact h).
    coef: Vec<i128>,
    coef_overflows: u32,
    /// The setup stage's rsqrt unit (rows `rs_*`; its seed ROM built for this design point):
    /// `rsqrt:S,I` h, or the recurrence's 1/sinψ.
    rsqrt: Option<RsqrtUnit>,
    /// nlerp's per-pixel rsqrt unit (rows `ny_*`).
    pixel_rsqrt: Option<RsqrtUnit>,
    schedule: Vec<SetupStep>,
    /// The fdiff loop's adders: N + W into N, W + D into W.
    add_nw: adder::Adder,
    add_wd: adder::Adder,
    /// The recurrence's CORDIC constants (arctangent ROM, 1/gain), raw in their formats.
    cordic: recurrence::Cordic,
    /// The batch driver's setup in unchecked `i64` (or `i128`), where the formats bound every
    /// intermediate (`setup_narrow.rs`); elsewhere the batch driver runs the general steps.
    narrow: Option<setup_narrow::NarrowSetup>,
    /// The fdiff loop this design point runs.
    fdiff: iterate::FdiffLoop,
}

const CHECKED: &str = "exact intermediate exceeds 128 bits despite the design-point width check";

impl Datapath {
    pub fn new(cfg: DatapathConfig) -> Result<Datapath, ConfigError> {
        cfg.validate()?;
        let fmt = *cfg.formats.all();
        let mut coef = Vec::new();
        let mut coef_overflows = 0;
        // A fitted h gets the lattice search's words for this point's formats; where the
        // search cannot run, its float coefficients are rounded like any polynomial's.
        let fitted = match &cfg.h {
            HMethod::Fitted(f) => crate::fit::lattice::coefficient_words(f, &cfg).ok(),
            _ => None,
        };
        if let Some(words) = fitted {
            coef = words.to_vec();
        } else {
            for &c in cfg.h.coefficients().unwrap_or(&[]) {
                let (x, o) = Fx::from_f64(c, cfg.formats[RegId::Coef], cfg.overflow)
                    .expect("coefficients are finite (checked when parsed)");
                coef.push(x.raw());
                coef_overflows += o as u32;
            }
        }
        let rsqrt = cfg
            .setup_rsqrt()
            .map(|u| RsqrtUnit::new(u, &cfg.formats, cfg.rounding, cfg.overflow));
        let pixel_rsqrt = cfg.pixel_rsqrt().map(|u| {
            RsqrtUnit::with_rows(
                u,
                RsqrtRows::PIXEL,
                &cfg.formats,
                cfg.rounding,
                cfg.overflow,
            )
        });
        let schedule = match cfg.method {
            Method::Quadratic => {
                let mut v = vec![SetupStep::Prep];
                v.extend((0..cfg.h.steps()).map(SetupStep::H));
                v.extend([SetupStep::G, SetupStep::PQ, SetupStep::Diff]);
                v
            }
            Method::Nlerp => nlerp::schedule(),
            Method::Recurrence => recurrence::schedule(&cfg),
        };
        let cordic = recurrence::Cordic::new(&cfg);
        let f = &cfg.formats;
        let (n, w, d) = (f[RegId::N], f[RegId::W], f[RegId::D]);
        let add_nw = adder::Adder::new(n, w, n, cfg.rounding, cfg.overflow);
        let add_wd = adder::Adder::new(w, d, w, cfg.rounding, cfg.overflow);
        let mut dp = Datapath {
            add_nw,
            add_wd,
            rounding: cfg.rounding,
            overflow: cfg.overflow,
            cfg,
            fmt,
            coef,
            coef_overflows,
            rsqrt,
            pixel_rsqrt,
            schedule,
            cordic,
            narrow: None,
            fdiff: iterate::FdiffLoop::Wide,
        };
        dp.fdiff = iterate::FdiffLoop::plan(&dp.cfg.formats, &dp.add_nw, &dp.add_wd, dp.rounding);
        // the narrow setups are the quadratic's alone; the other methods take the general steps
        let quadratic = dp.cfg.method == Method::Quadratic;
        dp.narrow = if quadratic {
            setup_narrow::NarrowSetup::plan(&dp)
        } else {
            None
        };
        Ok(dp)
    }

    pub fn config(&self) -> &DatapathConfig {
        &self.cfg
    }

    /// The recurrence's CORDIC constants (all empty for the other methods).
    pub fn cordic(&self) -> &Cordic {
        &self.cordic
    }

    pub fn format(&self, r: RegId) -> Format {
        self.fmt[r.index()]
    }

    /// Clocks the setup stage takes (L in the crate docs).
    pub fn setup_latency(&self) -> u32 {
        self.schedule.len() as u32
    }

    /// Clocks from the accepting edge to pixel 0 in N (L + 1).
    pub fn latency(&self) -> u32 {
        self.setup_latency() + 1
    }

    /// The setup steps in clock order.
    pub fn schedule(&self) -> &[SetupStep] {
        &self.schedule
    }

    /// The raw coefficients of h in `coef` (ascending powers), and how many overflowed.
    pub fn coefficients(&self) -> (&[i128], u32) {
        (&self.coef, self.coef_overflows)
    }

    /// The setup stage's rsqrt unit (with its seed ROM): of an `rsqrt:S,I` h, or of the
    /// recurrence (1/sinψ).
    pub fn rsqrt_unit(&self) -> Option<&RsqrtUnit> {
        self.rsqrt.as_ref()
    }

    /// nlerp's per-pixel rsqrt unit (with its seed ROM).
    pub fn pixel_rsqrt_unit(&self) -> Option<&RsqrtUnit> {
        self.pixel_rsqrt.as_ref()
    }

    /// The span-relative cycle of pixel `i`.
    #[inline]
    pub fn pixel_cycle(&self, i: u32) -> u32 {
        self.latency() + i
    }

    /// A raw word of `reg`'s format as an exact value.
    #[inline]
    fn ex(&self, reg: RegId, raw: i128) -> Exact {
        Exact::new(raw, self.fmt[reg.index()].frac())
    }

    /// Quantize `e` into `reg`, counting an overflow at `cycle`.
    #[inline]
    fn q(&self, reg: RegId, e: Exact, ovf: &mut SpanOverflow, cycle: u32) -> i128 {
        let (raw, o) = quantize_raw(
            e.mant(),
            e.frac(),
            self.fmt[reg.index()],
            self.rounding,
            self.overflow,
        );
        ovf.note(reg, cycle, o);
        raw
    }
}

#[inline]
fn add(a: Exact, b: Exact) -> Exact {
    a.checked_add(b).expect(CHECKED)
}
#[inline]
fn sub(a: Exact, b: Exact) -> Exact {
    a.checked_sub(b).expect(CHECKED)
}
#[inline]
fn mul(a: Exact, b: Exact) -> Exact {
    a.checked_mul(b).expect(CHECKED)
}
