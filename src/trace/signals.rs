//! The trace's signal list: which register each VCD variable shows, its scope, and its format.

use rtl_model::config::RegId;
use rtl_model::datapath::Regs;
use rtl_model::fixed_point::Format;
use rtl_model::Datapath;

/// Where a traced vector's value comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    R,
    H,
    Dt,
    S(usize),
    G(usize),
    P(usize),
    Q(usize),
    W(usize),
    D(usize),
    N(usize),
}

impl Source {
    /// The raw value of this register after an edge.
    pub fn raw(self, r: &Regs) -> i128 {
        match self {
            Source::R => r.setup.r,
            Source::H => r.setup.h,
            Source::Dt => r.setup.dt,
            Source::S(c) => r.setup.s[c],
            Source::G(c) => r.setup.g[c],
            Source::P(c) => r.setup.p[c],
            Source::Q(c) => r.setup.q[c],
            Source::W(c) => r.iter.w[c],
            Source::D(c) => r.iter.d[c],
            Source::N(c) => r.iter.n[c],
        }
    }

    pub fn reg(self) -> RegId {
        match self {
            Source::R => RegId::R,
            Source::H => RegId::H,
            Source::Dt => RegId::Dt,
            Source::S(_) => RegId::S,
            Source::G(_) => RegId::G,
            Source::P(_) => RegId::P,
            Source::Q(_) => RegId::Q,
            Source::W(_) => RegId::W,
            Source::D(_) => RegId::D,
            Source::N(_) => RegId::N,
        }
    }
}

/// A fixed-point register in the trace.
#[derive(Clone, Debug)]
pub struct RegSignal {
    pub scope: &'static str,
    pub name: String,
    pub source: Source,
    pub format: Format,
}

impl RegSignal {
    /// The VCD index range `[W-F-1:-F]`: bit k weighs 2^k, so the binary point is in the file.
    pub fn range(&self) -> (i32, i32) {
        let f = self.format.frac();
        (self.format.width() as i32 - f - 1, -f)
    }
}

pub const AXES: [&str; 3] = ["x", "y", "z"];

/// Every datapath register, grouped by stage: setup (r, h, dt, S), coefficients (the shadow
/// bank's G, P, Q), iteration (W, D, N).
pub fn register_signals(dp: &Datapath) -> Vec<RegSignal> {
    let mut v = Vec::new();
    let mut add = |scope, name: String, source: Source| {
        let format = dp.format(source.reg());
        v.push(RegSignal {
            scope,
            name,
            source,
            format,
        });
    };
    add("setup", "r".into(), Source::R);
    add("setup", "h".into(), Source::H);
    add("setup", "dt".into(), Source::Dt);
    for (c, axis) in AXES.iter().enumerate() {
        add("setup", format!("S_{axis}"), Source::S(c));
    }
    for (p, f) in [
        ("G", Source::G as fn(usize) -> Source),
        ("P", Source::P),
        ("Q", Source::Q),
    ] {
        for (c, axis) in AXES.iter().enumerate() {
            add("coefficients", format!("{p}_{axis}"), f(c));
        }
    }
    for (p, f) in [
        ("W", Source::W as fn(usize) -> Source),
        ("D", Source::D),
        ("N", Source::N),
    ] {
        for (c, axis) in AXES.iter().enumerate() {
            add("iteration", format!("{p}_{axis}"), f(c));
        }
    }
    v
}

/// Bits of the `len` signal: enough for max_len.
pub fn len_bits(dp: &Datapath) -> u32 {
    32 - dp.config().max_len.leading_zeros()
}
