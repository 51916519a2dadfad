//! The registers: the only state of the datapath.

use super::overflow::SpanOverflow;
use super::span::{SpanInput, Vec3Raw};
use crate::config::RegId;
use crate::units::RsqrtRegs;
use std::slice::from_ref;

/// The setup stage's registers. They are also the shadow coefficient bank: when setup is done
/// they hold the next span's G, P, Q, Δt, W0 and D until the iteration stage loads them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct SetupRegs {
    /// Sequence number of the span in these registers (for accounting, not hardware).
    pub span: u64,
    pub nl: Vec3Raw,
    pub np: Vec3Raw,
    pub len: u32,
    pub r: i128,
    pub h: i128,
    pub s: Vec3Raw,
    pub dt: i128,
    pub g: Vec3Raw,
    pub p: Vec3Raw,
    pub q: Vec3Raw,
    /// W0, in W's format.
    pub w0: Vec3Raw,
    pub d: Vec3Raw,
    /// nlerp's step Δ.
    pub dl: Vec3Raw,
    /// The recurrence's setup registers (see `datapath/recurrence.rs`).
    pub rec: RecSetup,
    /// The rsqrt unit's registers (all 0 where the design point has no unit).
    pub rs: RsqrtRegs,
    pub ovf: SpanOverflow,
}

/// The recurrence's setup registers: 1 − r², V, 1/sinψ, sinψ, the CORDIC's x, y, z, θ, cos θ,
/// sin θ, k and pixel 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct RecSetup {
    pub sin2: i128,
    pub v: Vec3Raw,
    pub isin: i128,
    pub sinp: i128,
    pub cx: i128,
    pub cy: i128,
    pub cz: i128,
    pub th: i128,
    pub cos: i128,
    pub sin: i128,
    pub k: i128,
    pub n1: Vec3Raw,
}

impl SetupRegs {
    /// The input latch (cycle 0 of a span), into registers that were reset.
    pub fn accept(input: &SpanInput, span: u64) -> SetupRegs {
        let mut s = SetupRegs::default();
        s.latch(input, span);
        s
    }

    /// The input latch: Nl, Np and len are written; every other register keeps its value until
    /// its setup step writes it (each is written before it is read, so nothing stale is used).
    pub fn latch(&mut self, input: &SpanInput, span: u64) {
        self.span = span;
        self.nl = input.nl;
        self.np = input.np;
        self.len = input.len;
        self.ovf = SpanOverflow::default();
        for _ in 0..input.in_overflows {
            self.ovf.record(RegId::In, 0);
        }
    }

    /// The words of `reg` in these registers (1, or x y z), or `None` where the setup stage
    /// holds no such register. W's is W0. This is how golden sets, traces and `span` read them.
    pub fn words(&self, reg: RegId) -> Option<&[i128]> {
        Some(match reg {
            RegId::R => from_ref(&self.r),
            RegId::H => from_ref(&self.h),
            RegId::S => &self.s,
            RegId::Dt => from_ref(&self.dt),
            RegId::G => &self.g,
            RegId::P => &self.p,
            RegId::Q => &self.q,
            RegId::W => &self.w0,
            RegId::D => &self.d,
            RegId::Dl => &self.dl,
            RegId::Sin2 => from_ref(&self.rec.sin2),
            RegId::VecV => &self.rec.v,
            RegId::Isin => from_ref(&self.rec.isin),
            RegId::Sinp => from_ref(&self.rec.sinp),
            RegId::Cx => from_ref(&self.rec.cx),
            RegId::Cy => from_ref(&self.rec.cy),
            RegId::Cz => from_ref(&self.rec.cz),
            RegId::Th => from_ref(&self.rec.th),
            RegId::Cos => from_ref(&self.rec.cos),
            RegId::Sin => from_ref(&self.rec.sin),
            RegId::Ratio => from_ref(&self.rec.k),
            RegId::N1 => &self.rec.n1,
            RegId::RsX => from_ref(&self.rs.x),
            RegId::RsY0 => from_ref(&self.rs.y0),
            RegId::RsY2 => from_ref(&self.rs.y2),
            RegId::RsXy2 => from_ref(&self.rs.xy2),
            RegId::RsY => from_ref(&self.rs.y),
            RegId::In
            | RegId::Coef
            | RegId::N
            | RegId::T
            | RegId::A
            | RegId::Lerp
            | RegId::Rn
            | RegId::NyX
            | RegId::NyY0
            | RegId::NyY2
            | RegId::NyXy2
            | RegId::NyY
            | RegId::Ny => return None,
        })
    }
}

/// The iteration stage's registers: the active coefficient bank and the difference engine.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct IterRegs {
    pub span: u64,
    pub len: u32,
    /// The pixel counter: index of the pixel now in N.
    pub i: u32,
    pub g: Vec3Raw,
    pub p: Vec3Raw,
    pub q: Vec3Raw,
    pub dt: i128,
    pub w: Vec3Raw,
    pub d: Vec3Raw,
    pub n: Vec3Raw,
    /// nlerp: the step Δ and the interpolated L.
    pub dl: Vec3Raw,
    pub l: Vec3Raw,
    /// nlerp: the per-pixel rsqrt unit's rounding points (`ny_*`) and its output `ny`, for the
    /// pixel now in N (combinational values, held here so that traces can show them).
    pub ny: RsqrtRegs,
    pub ny_out: i128,
    /// Recurrence: c = cos θ, and the state: pixel k (`ra`) and pixel k+1 (`rb`), in Rn.
    pub cos: i128,
    pub ra: Vec3Raw,
    pub rb: Vec3Raw,
    pub ovf: SpanOverflow,
}

impl IterRegs {
    /// The words of `reg` in the iteration stage (1, or x y z), or `None` where it holds no
    /// such register.
    pub fn words(&self, reg: RegId) -> Option<&[i128]> {
        Some(match reg {
            RegId::G => &self.g,
            RegId::P => &self.p,
            RegId::Q => &self.q,
            RegId::Dt => from_ref(&self.dt),
            RegId::W => &self.w,
            RegId::D => &self.d,
            RegId::N => &self.n,
            RegId::Dl => &self.dl,
            RegId::Lerp => &self.l,
            RegId::NyX => from_ref(&self.ny.x),
            RegId::NyY0 => from_ref(&self.ny.y0),
            RegId::NyY2 => from_ref(&self.ny.y2),
            RegId::NyXy2 => from_ref(&self.ny.xy2),
            RegId::NyY => from_ref(&self.ny.y),
            RegId::Ny => from_ref(&self.ny_out),
            RegId::Cos => from_ref(&self.cos),
            // the newest state word: pixel k+1 (pixel k is N before its rounding)
            RegId::Rn => &self.rb,
            _ => return None,
        })
    }
}

/// The whole machine state after a clock edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Regs {
    pub setup: SetupRegs,
    /// 0: setup idle; k: setup step k runs at the next edge.
    pub step: u8,
    /// The shadow bank (the setup registers) holds a finished span.
    pub shadow_full: bool,
    pub iter: IterRegs,
    /// The iteration stage holds a span.
    pub busy: bool,
    /// N holds a valid pixel (pixel `iter.i` of span `iter.span`).
    pub out_valid: bool,
    /// Sequence number the next accepted span gets.
    pub next_span: u64,
}

impl Regs {
    /// The `busy` output: a span is in the setup stage, the shadow bank or the iteration stage.
    pub fn unit_busy(&self) -> bool {
        self.step != 0 || self.shadow_full || self.busy
    }
}
