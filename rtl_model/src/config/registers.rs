//! THE register table: every register of the datapath declared once, with everything the rest
//! of the project needs to know about it. Formats, `--fmt` names, CSV columns, golden files,
//! trace signals and savefile groups, the `span` listing and overflow reports all iterate
//! [`REGISTERS`]; none of them lists registers by hand.
//!
//! # Adding a register
//! 1. Add one row to the `register_table!` invocation below: its [`RegId`] variant, its name,
//!    and its [`Register`] fields (the variant, [`RegId::ALL`], [`NREG`] and the row come from
//!    that one entry).
//! 2. Write its arithmetic: the setup or iteration step that computes it
//!    (`datapath/setup.rs`, `datapath/iterate.rs`), a field in `SetupRegs` or `IterRegs` if it
//!    is stored, and that field in `SetupRegs::words` / `IterRegs::words`
//!    (`datapath/regs.rs`), which is how every consumer reads its value.
//!
//! Nothing else: `Formats` gets a slot and a TOML key, `--fmt`/`--vary` accept its name, the
//! sweep gets its `fmt_` column, and golden sets, traces and `span` show it as its row says.
//! The RTL (`back/`) declares and resets it in the banks its [`Rtl`] field names (`s_<name>`
//! in the setup stage's bank, `it_<name>` in the iteration stage's), makes it a port if it is
//! one, and its testbench reads and compares the golden file of the row; the Verilog that
//! computes it is, like the model's, its arithmetic (`back/verilog.rs`, one arm per step).
//! `tests/register_table.rs` holds every consumer's list against this table, so a consumer that
//! misses a register fails there.
//!
//! # Orders
//! The table's order is [`RegId`]'s: the order of `[formats]` in TOML, of `--fmt` names in
//! messages and of overflow reports. Two outputs have kept their own order since before the
//! table (their bytes are pinned by golden sets, traces and snapshots), and each row places
//! itself in them: [`Register::listing`] (the datapath's listings: trace signals, golden files,
//! the setup registers `span` prints) and [`Register::csv`] (the sweep's `fmt_` columns).
//! Positions leave gaps of 10, so that a new register slots in without renumbering.
//!
//! # Iterating it
//! ```
//! use rtl_model::config::registers::{in_csv_order, Shape};
//! use rtl_model::config::{DatapathConfig, RegId, REGISTERS};
//! let cfg = DatapathConfig::default();
//! let vectors: Vec<&str> = REGISTERS
//!     .iter()
//!     .filter(|r| r.shape == Shape::Vector && r.uses.by(&cfg))
//!     .map(|r| r.name)
//!     .collect();
//! assert_eq!(vectors, ["in", "S", "G", "P", "Q", "W", "D", "N"]);
//! assert_eq!(cfg.formats[RegId::N].to_string(), "s24f22");
//! let columns: Vec<&str> = in_csv_order().take(3).map(|r| r.column).collect();
//! assert_eq!(columns, ["fmt_N", "fmt_W", "fmt_D"]);
//! ```

use super::iter_method::IterMethod;
use super::method::Method;
use super::DatapathConfig;

/// One word, or three (x, y, z) computed alike.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    Scalar,
    Vector,
}

impl Shape {
    pub const fn words(self) -> usize {
        match self {
            Shape::Scalar => 1,
            Shape::Vector => 3,
        }
    }
}

/// What a register is in the datapath.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// Latched from the unit's inputs.
    Input,
    /// Computed by the setup stage, once per span.
    Setup,
    /// A constant of the design point (the h polynomial's coefficient ROM).
    Rom,
    /// The span's coefficients, handed from the setup stage to the iteration stage.
    Coefficient,
    /// Updated by the iteration stage on every pixel.
    Iteration,
    /// A rounded intermediate of the iteration stage that is not stored.
    Wire,
}

/// Which design points use a register's value (elsewhere its format changes nothing).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Uses {
    /// Every design point, whatever its method.
    Always,
    /// Only the quadratic with an h method with polynomial coefficients (not `exact`).
    PolynomialH,
    /// Only the quadratic with that iteration method.
    Iter(IterMethod),
    /// Only these methods (whatever their h and iteration).
    Methods(&'static [Method]),
    /// Only a design point with the setup stage's rsqrt unit (`crate::units::rsqrt`, rows
    /// `rs_*`): the quadratic's `rsqrt:S,I` h, and the recurrence (1/sinψ).
    RsqrtUnit,
    /// Only a design point whose setup rsqrt unit takes at least one Newton step.
    RsqrtNewton,
    /// Only a design point with the per-pixel rsqrt unit (rows `ny_*`): nlerp.
    PixelRsqrt,
    /// Only a design point whose per-pixel rsqrt unit has at least one Newton stage.
    PixelRsqrtNewton,
}

impl Uses {
    /// Whether the design point `cfg` uses the register's value.
    pub fn by(self, cfg: &DatapathConfig) -> bool {
        match self {
            Uses::Always => true,
            Uses::PolynomialH => cfg.method == Method::Quadratic && cfg.h.coefficients().is_some(),
            Uses::Iter(m) => cfg.method == Method::Quadratic && m == cfg.iter,
            Uses::Methods(ms) => ms.contains(&cfg.method),
            Uses::RsqrtUnit => cfg.setup_rsqrt().is_some(),
            Uses::RsqrtNewton => cfg.setup_rsqrt().is_some_and(|u| u.iters >= 1),
            Uses::PixelRsqrt => cfg.pixel_rsqrt().is_some(),
            Uses::PixelRsqrtNewton => cfg.pixel_rsqrt().is_some_and(|u| u.iters >= 1),
        }
    }

    /// Whether the datapath of `method` has this register at all (whatever it uses of it for
    /// the other choices of the design point). Golden sets list the registers of the design
    /// point's method.
    pub fn in_method(self, method: Method) -> bool {
        match self {
            Uses::Always => true,
            Uses::PolynomialH | Uses::Iter(_) => method == Method::Quadratic,
            Uses::RsqrtUnit | Uses::RsqrtNewton => {
                matches!(method, Method::Quadratic | Method::Recurrence)
            }
            Uses::PixelRsqrt | Uses::PixelRsqrtNewton => method == Method::Nlerp,
            Uses::Methods(ms) => ms.contains(&method),
        }
    }

    /// Whether the design point computes the register at all: where it [`Uses::by`] it, and
    /// also where only the iteration method leaves it unread (Horner's setup still computes W0
    /// and D). Traces and `span` show exactly these registers.
    pub fn computed(self, cfg: &DatapathConfig) -> bool {
        (matches!(self, Uses::Iter(_)) && cfg.method == Method::Quadratic) || self.by(cfg)
    }

    /// Whether the register belongs to a shared unit (`crate::units`) the design point does not
    /// have, or does not run (no Newton step): the RTL's overflow flag for it is constant 0.
    /// Also where the register is another method's (nlerp's, the recurrence's).
    pub fn absent_unit(self, cfg: &DatapathConfig) -> bool {
        (matches!(
            self,
            Uses::RsqrtUnit | Uses::RsqrtNewton | Uses::PixelRsqrt | Uses::PixelRsqrtNewton
        ) && !self.by(cfg))
            || !self.in_method(cfg.method)
    }
}

/// The quadratic alone.
pub const QUADRATIC: Uses = Uses::Methods(&[Method::Quadratic]);
/// nlerp alone.
pub const NLERP: Uses = Uses::Methods(&[Method::Nlerp]);
/// The recurrence alone.
pub const RECURRENCE: Uses = Uses::Methods(&[Method::Recurrence]);

/// The guard bits a register gets beyond `--frac F`'s fraction bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Guard {
    None,
    /// `--guard-w` (W's error grows with k).
    W,
    /// `--guard-d` (D's error grows with k²).
    D,
}

/// A floor on a register's fraction bits that follows the unit's maximum span length,
/// whatever `--frac` says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MinFrac {
    None,
    /// Enough to hold `1/(max_len - 1)` to within half of itself under any rounding
    /// ([`super::dt_frac_for_any_rounding`]): the step `dt` of the longest span.
    StepOfLongestSpan,
}

/// How `--frac F` sizes a register: `F + guard` fraction bits (at least `min_frac`) and
/// `int_bits` integer bits (the sign bit included), from the register's value range (SPEC §4,
/// ψ up to 90° with some margin beyond).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FracRule {
    pub signed: bool,
    pub int_bits: u32,
    pub guard: Guard,
    pub min_frac: MinFrac,
}

const fn s(int_bits: u32, guard: Guard) -> FracRule {
    FracRule {
        signed: true,
        int_bits,
        guard,
        min_frac: MinFrac::None,
    }
}

const fn u(int_bits: u32) -> FracRule {
    FracRule {
        signed: false,
        int_bits,
        guard: Guard::None,
        min_frac: MinFrac::None,
    }
}

/// Which register bank a traced value is read from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bank {
    /// The setup registers (the shadow bank).
    Setup,
    /// The iteration stage's registers.
    Iteration,
}

/// The groups of a trace: each is shown together in the GTKWave savefile, inside a VCD scope.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TraceGroup {
    Setup,
    /// The setup rsqrt unit's registers (`crate::units::rsqrt`).
    Rsqrt,
    Coefficients,
    DifferenceEngine,
    /// nlerp's per-pixel rsqrt unit (its rounding points, with the current pixel's values).
    PixelRsqrt,
    Output,
}

impl TraceGroup {
    /// In trace order.
    pub const ALL: [TraceGroup; 6] = [
        TraceGroup::Setup,
        TraceGroup::Rsqrt,
        TraceGroup::Coefficients,
        TraceGroup::DifferenceEngine,
        TraceGroup::PixelRsqrt,
        TraceGroup::Output,
    ];

    /// The VCD scope (module) of its signals.
    pub const fn scope(self) -> &'static str {
        match self {
            TraceGroup::Setup | TraceGroup::Rsqrt => "setup",
            TraceGroup::Coefficients => "coefficients",
            TraceGroup::DifferenceEngine | TraceGroup::PixelRsqrt | TraceGroup::Output => {
                "iteration"
            }
        }
    }

    /// Its title in the savefile.
    pub const fn title(self) -> &'static str {
        match self {
            TraceGroup::Setup => "setup",
            TraceGroup::Rsqrt => "rsqrt unit",
            TraceGroup::Coefficients => "coefficients",
            TraceGroup::DifferenceEngine => "difference engine",
            TraceGroup::PixelRsqrt => "pixel rsqrt unit",
            TraceGroup::Output => "output",
        }
    }

    /// Where its values are read: the setup registers, or the iteration stage's.
    pub const fn bank(self) -> Bank {
        match self {
            TraceGroup::Setup | TraceGroup::Rsqrt | TraceGroup::Coefficients => Bank::Setup,
            TraceGroup::DifferenceEngine | TraceGroup::PixelRsqrt | TraceGroup::Output => {
                Bank::Iteration
            }
        }
    }
}

/// Where a golden set records a register.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Golden {
    None,
    /// The span's input words, one file per end normal: `(file, name)` for Nl and for Np.
    Inputs([(&'static str, &'static str); 2]),
    /// Its value after the setup stage, per span; `name` is what the value is called there
    /// (W0 for W). `span` prints the same values.
    Setup {
        file: &'static str,
        name: &'static str,
    },
    /// Every value it holds while `out_valid`, per pixel.
    Pixels(&'static str),
}

/// Which way a register is a port of the RTL (`rtl_model::back`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Port {
    None,
    /// Input ports `<name>_<axis>` (one per [`Rtl::setup`] name), latched into `s_<name>`.
    Input,
    /// Output ports `<name>_<axis>`, driven by the iteration stage's `it_<name>`.
    Output,
}

/// A register's place in one bank of the RTL: its Verilog names there (a register holding
/// two values, like the input's Nl and Np, has two) and its position in that bank's
/// declarations (gaps of 10, like [`Register::listing`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RtlSlot {
    pub names: &'static [&'static str],
    pub at: u16,
    /// The design points whose RTL has it in this bank.
    pub when: Uses,
}

/// How the RTL (`rtl_model::back`) holds a register. The emitter declares, resets and
/// records the registers of each bank from these rows; the arithmetic that computes them is
/// the emitter's own, as it is the datapath's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rtl {
    /// In the setup stage's bank, which is also the shadow bank: `s_<name>`.
    pub setup: Option<RtlSlot>,
    /// In the iteration stage: `it_<name>`.
    pub iteration: Option<RtlSlot>,
    pub port: Port,
}

impl Rtl {
    /// Not a register of the RTL: a ROM constant or a wire.
    pub const NONE: Rtl = Rtl {
        setup: None,
        iteration: None,
        port: Port::None,
    };
}

/// An [`RtlSlot`] every design point has.
const fn at(at: u16, names: &'static [&'static str]) -> Option<RtlSlot> {
    Some(RtlSlot {
        names,
        at,
        when: Uses::Always,
    })
}

/// An [`RtlSlot`] of the design points with iteration method `m` only.
const fn at_iter(at: u16, names: &'static [&'static str], m: IterMethod) -> Option<RtlSlot> {
    Some(RtlSlot {
        names,
        at,
        when: Uses::Iter(m),
    })
}

/// An [`RtlSlot`] in the setup bank of the design points `when` says (the rsqrt unit's).
const fn at_when(at: u16, names: &'static [&'static str], when: Uses) -> Option<RtlSlot> {
    Some(RtlSlot { names, at, when })
}

/// A register that is no port, in those banks.
const fn banks(setup: Option<RtlSlot>, iteration: Option<RtlSlot>) -> Rtl {
    Rtl {
        setup,
        iteration,
        port: Port::None,
    }
}

/// One register, as the table declares it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Register {
    pub id: RegId,
    /// As in `--fmt`, TOML and reports.
    pub name: &'static str,
    /// Its sweep CSV column, `fmt_` + name.
    pub column: &'static str,
    pub role: Role,
    pub shape: Shape,
    pub uses: Uses,
    /// Its value after reset.
    pub reset: i128,
    /// How `--frac` sizes it.
    pub frac: FracRule,
    pub golden: Golden,
    /// Its group in a trace; `None`: not traced.
    pub trace: Option<TraceGroup>,
    /// Its position in the datapath listings (trace signals, golden files, `span`).
    pub listing: u16,
    /// Its position among the sweep's `fmt_` columns.
    pub csv: u16,
    /// How the RTL holds it.
    pub rtl: Rtl,
}

impl Register {
    /// Its signal names: `N_x`, `N_y`, `N_z` for a vector, the name alone for a scalar.
    pub fn component_names(&self, name: &str) -> Vec<String> {
        match self.shape {
            Shape::Scalar => vec![name.to_string()],
            Shape::Vector => AXES.iter().map(|a| format!("{name}_{a}")).collect(),
        }
    }
}

/// The components of a vector register.
pub const AXES: [&str; 3] = ["x", "y", "z"];

/// Declares the table: the `RegId` enum, `RegId::ALL`, `NREG` and `REGISTERS`, from one entry
/// per register (`Variant "name" { fields of Register but id, name and column }`).
macro_rules! register_table {
    ($( $(#[$doc:meta])* $id:ident $name:literal { $($field:tt)* } )+) => {
        /// A register (or register group) that has its own format: the key of [`REGISTERS`].
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum RegId {
            $( $(#[$doc])* $id, )+
        }

        impl RegId {
            /// Every register, in table order.
            pub const ALL: [RegId; NREG] = [$(RegId::$id),+];
        }

        /// The number of registers.
        pub const NREG: usize = [$(RegId::$id),+].len();

        /// THE table, in [`RegId`] order: `REGISTERS[r.index()]` is register `r`.
        pub const REGISTERS: [Register; NREG] = [$(
            Register {
                id: RegId::$id,
                name: $name,
                column: concat!("fmt_", $name),
                $($field)*
            },
        )+];
    };
}

register_table! {
    /// The input normals Nl and Np (both 3-vectors).
    In "in" {
        role: Role::Input, shape: Shape::Vector, uses: Uses::Always, reset: 0,
        frac: s(2, Guard::None),
        golden: Golden::Inputs([("nl.hex", "Nl"), ("np.hex", "Np")]),
        trace: None, listing: 0, csv: 60,
        rtl: Rtl { setup: at(0, &["nl", "np"]), iteration: None, port: Port::Input },
    }
    /// r = Nl·Np.
    R "r" {
        role: Role::Setup, shape: Shape::Scalar, uses: Uses::Methods(&[Method::Quadratic, Method::Recurrence]), reset: 0,
        frac: s(2, Guard::None),
        golden: Golden::Setup { file: "r.hex", name: "r" },
        trace: Some(TraceGroup::Setup), listing: 10, csv: 70,
        rtl: banks(at(10, &["r"]), None),
    }
    /// h ≈ 1/sqrt(2(1 + r)) (signed: Horner's partial sums are negative).
    H "h" {
        role: Role::Setup, shape: Shape::Scalar, uses: QUADRATIC, reset: 0,
        frac: s(2, Guard::None),
        golden: Golden::Setup { file: "h.hex", name: "h" },
        trace: Some(TraceGroup::Setup), listing: 20, csv: 80,
        rtl: banks(at(20, &["h"]), None),
    }
    /// The polynomial coefficients of h (a ROM).
    Coef "coef" {
        role: Role::Rom, shape: Shape::Scalar, uses: Uses::PolynomialH, reset: 0,
        frac: s(1, Guard::None),
        golden: Golden::None,
        trace: None, listing: 45, csv: 90,
        rtl: Rtl::NONE,
    }
    /// S = Nl + Np (3-vector).
    S "S" {
        role: Role::Setup, shape: Shape::Vector, uses: QUADRATIC, reset: 0,
        frac: s(3, Guard::None),
        golden: Golden::None,
        trace: Some(TraceGroup::Setup), listing: 40, csv: 100,
        rtl: banks(at(30, &["s"]), None),
    }
    /// The span's coefficient G (3-vector).
    G "G" {
        role: Role::Coefficient, shape: Shape::Vector, uses: QUADRATIC, reset: 0,
        frac: s(3, Guard::None),
        golden: Golden::Setup { file: "g.hex", name: "G" },
        trace: Some(TraceGroup::Coefficients), listing: 50, csv: 30,
        rtl: banks(at(50, &["g"]), at_iter(10, &["g"], IterMethod::Horner)),
    }
    /// The span's coefficient P (3-vector).
    P "P" {
        role: Role::Coefficient, shape: Shape::Vector, uses: QUADRATIC, reset: 0,
        frac: s(3, Guard::None),
        golden: Golden::Setup { file: "p.hex", name: "P" },
        trace: Some(TraceGroup::Coefficients), listing: 60, csv: 40,
        rtl: banks(at(60, &["p"]), at_iter(20, &["p"], IterMethod::Horner)),
    }
    /// The span's coefficient Q = Nl (3-vector).
    Q "Q" {
        role: Role::Coefficient, shape: Shape::Vector, uses: QUADRATIC, reset: 0,
        frac: s(2, Guard::None),
        golden: Golden::Setup { file: "q.hex", name: "Q" },
        trace: Some(TraceGroup::Coefficients), listing: 70, csv: 50,
        rtl: banks(at(70, &["q"]), at_iter(30, &["q"], IterMethod::Horner)),
    }
    /// Δt = 1/(len - 1) (from a reciprocal ROM).
    Dt "dt" {
        role: Role::Setup, shape: Shape::Scalar, uses: Uses::Always, reset: 0,
        frac: FracRule { min_frac: MinFrac::StepOfLongestSpan, ..u(1) },
        golden: Golden::Setup { file: "dt.hex", name: "dt" },
        trace: Some(TraceGroup::Setup), listing: 30, csv: 110,
        rtl: banks(at(40, &["dt"]), at_iter(40, &["dt"], IterMethod::Horner)),
    }
    /// The difference engine's first difference W (3-vector; W0 after setup).
    W "W" {
        role: Role::Iteration, shape: Shape::Vector, uses: Uses::Iter(IterMethod::Fdiff),
        reset: 0,
        frac: s(3, Guard::W),
        golden: Golden::Setup { file: "w0.hex", name: "W0" },
        trace: Some(TraceGroup::DifferenceEngine), listing: 80, csv: 10,
        rtl: banks(at(80, &["w0"]), at_iter(50, &["w"], IterMethod::Fdiff)),
    }
    /// The difference engine's second difference D (3-vector, constant over a span).
    D "D" {
        role: Role::Iteration, shape: Shape::Vector, uses: Uses::Iter(IterMethod::Fdiff),
        reset: 0,
        frac: s(3, Guard::D),
        golden: Golden::Setup { file: "d.hex", name: "D" },
        trace: Some(TraceGroup::DifferenceEngine), listing: 90, csv: 20,
        rtl: banks(at(90, &["d"]), at_iter(60, &["d"], IterMethod::Fdiff)),
    }
    /// The output N (3-vector; the accumulator of W, so it carries W's fraction bits).
    N "N" {
        role: Role::Iteration, shape: Shape::Vector, uses: Uses::Always, reset: 0,
        frac: s(2, Guard::W),
        golden: Golden::Pixels("n.hex"),
        trace: Some(TraceGroup::Output), listing: 100, csv: 0,
        rtl: Rtl { setup: None, iteration: at(70, &["n"]), port: Port::Output },
    }
    /// Horner iteration only: t = i·Δt.
    T "t" {
        role: Role::Wire, shape: Shape::Scalar, uses: Uses::Iter(IterMethod::Horner), reset: 0,
        frac: u(1),
        golden: Golden::None,
        trace: None, listing: 110, csv: 120,
        rtl: Rtl::NONE,
    }
    /// Horner iteration only: A = G·t + P (3-vector).
    A "A" {
        role: Role::Wire, shape: Shape::Vector, uses: Uses::Iter(IterMethod::Horner), reset: 0,
        frac: s(4, Guard::None),
        golden: Golden::None,
        trace: None, listing: 120, csv: 130,
        rtl: Rtl::NONE,
    }
    /// The setup rsqrt unit's input x (for h: 2(1 + r); for the recurrence: sin2);
    /// `crate::units::rsqrt` has the unit's algorithm. The unit's five registers are one set,
    /// reused by every Newton step.
    RsX "rs_x" {
        role: Role::Setup, shape: Shape::Scalar, uses: Uses::RsqrtUnit, reset: 0,
        frac: u(3),
        golden: Golden::Setup { file: "rs_x.hex", name: "rs_x" },
        trace: Some(TraceGroup::Rsqrt), listing: 21, csv: 81,
        rtl: banks(at_when(21, &["rs_x"], Uses::RsqrtUnit), None),
    }
    /// The rsqrt unit's seed, read from its ROM (1/sqrt of the normalised x, in (1/2, 1]).
    RsY0 "rs_y0" {
        role: Role::Setup, shape: Shape::Scalar, uses: Uses::RsqrtUnit, reset: 0,
        frac: u(1),
        golden: Golden::Setup { file: "rs_y0.hex", name: "rs_y0" },
        trace: Some(TraceGroup::Rsqrt), listing: 22, csv: 82,
        rtl: banks(at_when(22, &["rs_y0"], Uses::RsqrtUnit), None),
    }
    /// The rsqrt unit's y² (of the last Newton step).
    RsY2 "rs_y2" {
        role: Role::Setup, shape: Shape::Scalar, uses: Uses::RsqrtNewton, reset: 0,
        frac: u(1),
        golden: Golden::Setup { file: "rs_y2.hex", name: "rs_y2" },
        trace: Some(TraceGroup::Rsqrt), listing: 23, csv: 83,
        rtl: banks(at_when(23, &["rs_y2"], Uses::RsqrtNewton), None),
    }
    /// The rsqrt unit's m·y² (of the last Newton step; ≈ 1).
    RsXy2 "rs_xy2" {
        role: Role::Setup, shape: Shape::Scalar, uses: Uses::RsqrtNewton, reset: 0,
        frac: u(2),
        golden: Golden::Setup { file: "rs_xy2.hex", name: "rs_xy2" },
        trace: Some(TraceGroup::Rsqrt), listing: 24, csv: 84,
        rtl: banks(at_when(24, &["rs_xy2"], Uses::RsqrtNewton), None),
    }
    /// The rsqrt unit's result y ≈ 1/sqrt(m), before the output shift by j.
    RsY "rs_y" {
        role: Role::Setup, shape: Shape::Scalar, uses: Uses::RsqrtUnit, reset: 0,
        frac: u(1),
        golden: Golden::Setup { file: "rs_y.hex", name: "rs_y" },
        trace: Some(TraceGroup::Rsqrt), listing: 25, csv: 85,
        rtl: banks(at_when(25, &["rs_y"], Uses::RsqrtUnit), None),
    }
    /// Recurrence: 1 − r² = sin²ψ, the reciprocal square root's input (signed: a rounded r
    /// may exceed 1, and 1 − r² <= 0 takes the zero detect).
    Sin2 "sin2" {
        role: Role::Setup, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: s(2, Guard::None),
        golden: Golden::Setup { file: "sin2.hex", name: "sin2" },
        rtl: banks(at(300, &["sin2"]), None),
        trace: Some(TraceGroup::Setup), listing: 12, csv: 140,
    }
    /// Recurrence: V = Np − r·Nl (3-vector; sinψ times the unit vector U).
    VecV "V" {
        role: Role::Setup, shape: Shape::Vector, uses: RECURRENCE, reset: 0,
        frac: s(2, Guard::W),
        golden: Golden::Setup { file: "v.hex", name: "V" },
        rtl: banks(at(310, &["v"]), None),
        trace: Some(TraceGroup::Setup), listing: 13, csv: 150,
    }
    /// Recurrence: 1/sinψ = q(rs_y·2^-j), the setup rsqrt unit's output for 1 − r² (0 where
    /// 1 − r² <= 0: no second direction).
    Isin "isin" {
        role: Role::Setup, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: u(12),
        golden: Golden::Setup { file: "isin.hex", name: "isin" },
        rtl: banks(at(320, &["isin"]), None),
        trace: Some(TraceGroup::Setup), listing: 14, csv: 160,
    }
    /// Recurrence: sinψ = (1 − r²)·(1/sinψ), the CORDIC's y input.
    Sinp "sinp" {
        role: Role::Setup, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: FracRule { guard: Guard::W, ..u(1) },
        golden: Golden::Setup { file: "sinp.hex", name: "sinp" },
        rtl: banks(at(330, &["sinp"]), None),
        trace: Some(TraceGroup::Setup), listing: 15, csv: 170,
    }
    /// Recurrence: the CORDIC's x (vectoring: from r; rotation: to cos θ).
    Cx "cx" {
        role: Role::Setup, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: s(2, Guard::D),
        golden: Golden::None,
        rtl: banks(at(340, &["cx"]), None),
        trace: Some(TraceGroup::Setup), listing: 16, csv: 180,
    }
    /// Recurrence: the CORDIC's y (vectoring: from sinψ to 0; rotation: to sin θ).
    Cy "cy" {
        role: Role::Setup, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: s(2, Guard::D),
        golden: Golden::None,
        rtl: banks(at(350, &["cy"]), None),
        trace: Some(TraceGroup::Setup), listing: 17, csv: 190,
    }
    /// Recurrence: the CORDIC's angle z (vectoring: to ψ; rotation: from θ to 0); its format
    /// also holds the arctangent ROM and sets the number of CORDIC iterations.
    Cz "cz" {
        role: Role::Setup, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: s(3, Guard::W),
        golden: Golden::None,
        rtl: banks(at(360, &["cz"]), None),
        trace: Some(TraceGroup::Setup), listing: 18, csv: 200,
    }
    /// Recurrence: θ = ψ·dt, the angle between neighbouring pixels (signed: the CORDIC's ψ of
    /// parallel normals may end a hair below 0).
    Th "th" {
        role: Role::Setup, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: s(3, Guard::W),
        golden: Golden::Setup { file: "th.hex", name: "th" },
        rtl: banks(at(370, &["th"]), None),
        trace: Some(TraceGroup::Setup), listing: 32, csv: 210,
    }
    /// Recurrence: c = cos θ, the recurrence's one multiplier (its error grows with k²).
    Cos "cos" {
        role: Role::Coefficient, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: s(2, Guard::D),
        golden: Golden::Setup { file: "cos.hex", name: "cos" },
        rtl: banks(at(380, &["cos"]), at(300, &["cos"])),
        trace: Some(TraceGroup::Coefficients), listing: 33, csv: 220,
    }
    /// Recurrence: sin θ.
    Sin "sin" {
        role: Role::Setup, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: s(2, Guard::W),
        golden: Golden::Setup { file: "sin.hex", name: "sin" },
        rtl: banks(at(390, &["sin"]), None),
        trace: Some(TraceGroup::Setup), listing: 34, csv: 230,
    }
    /// Recurrence: k = sin θ / sin ψ (bounded where 1/sinψ is not: V is sinψ·U).
    Ratio "k" {
        role: Role::Setup, shape: Shape::Scalar, uses: RECURRENCE, reset: 0,
        frac: s(2, Guard::W),
        golden: Golden::Setup { file: "k.hex", name: "k" },
        rtl: banks(at(400, &["k"]), None),
        trace: Some(TraceGroup::Setup), listing: 35, csv: 240,
    }
    /// nlerp: Δ = (Np − Nl)·dt, L's step (3-vector).
    Dl "Dl" {
        role: Role::Coefficient, shape: Shape::Vector, uses: NLERP, reset: 0,
        frac: s(3, Guard::W),
        golden: Golden::Setup { file: "dl.hex", name: "Dl" },
        rtl: banks(at(410, &["dl"]), at(310, &["dl"])),
        trace: Some(TraceGroup::Coefficients), listing: 75, csv: 250,
    }
    /// Recurrence: pixel 1, c·Nl + k·V (3-vector).
    N1 "N1" {
        role: Role::Coefficient, shape: Shape::Vector, uses: RECURRENCE, reset: 0,
        frac: s(2, Guard::D),
        golden: Golden::Setup { file: "n1.hex", name: "N1" },
        rtl: banks(at(420, &["n1"]), None),
        trace: Some(TraceGroup::Coefficients), listing: 76, csv: 260,
    }
    /// nlerp: L = lerp(Nl, Np, t), stepped by L += Δ (3-vector).
    Lerp "L" {
        role: Role::Iteration, shape: Shape::Vector, uses: NLERP, reset: 0,
        frac: s(2, Guard::W),
        golden: Golden::None,
        rtl: banks(None, at(320, &["l"])),
        trace: Some(TraceGroup::DifferenceEngine), listing: 85, csv: 270,
    }
    /// Recurrence: the state, pixels k and k+1 (3-vectors); the trace shows pixel k+1's.
    Rn "Rn" {
        role: Role::Iteration, shape: Shape::Vector, uses: RECURRENCE, reset: 0,
        frac: s(2, Guard::D),
        golden: Golden::None,
        rtl: banks(None, at(330, &["ra", "rb"])),
        trace: Some(TraceGroup::DifferenceEngine), listing: 86, csv: 280,
    }
    /// nlerp's per-pixel rsqrt unit (`crate::units::rsqrt`, rows `ny_*`): its input
    /// x = |L|², rounded. The unit is combinational (one pixel per clock, its Newton steps
    /// unrolled): its rows are rounding points, traced with the current pixel's values.
    NyX "ny_x" {
        role: Role::Wire, shape: Shape::Scalar, uses: Uses::PixelRsqrt, reset: 0,
        frac: FracRule { guard: Guard::W, ..u(1) },
        golden: Golden::None,
        rtl: Rtl::NONE,
        trace: Some(TraceGroup::PixelRsqrt), listing: 130, csv: 290,
    }
    /// nlerp's per-pixel unit: the seed, read from its ROM (in (1/2, 1]).
    NyY0 "ny_y0" {
        role: Role::Wire, shape: Shape::Scalar, uses: Uses::PixelRsqrt, reset: 0,
        frac: FracRule { guard: Guard::W, ..u(1) },
        golden: Golden::None,
        rtl: Rtl::NONE,
        trace: Some(TraceGroup::PixelRsqrt), listing: 131, csv: 291,
    }
    /// nlerp's per-pixel unit: y² (every unrolled Newton stage rounds into this format; the
    /// trace shows the last stage's).
    NyY2 "ny_y2" {
        role: Role::Wire, shape: Shape::Scalar, uses: Uses::PixelRsqrtNewton, reset: 0,
        frac: FracRule { guard: Guard::W, ..u(1) },
        golden: Golden::None,
        rtl: Rtl::NONE,
        trace: Some(TraceGroup::PixelRsqrt), listing: 132, csv: 292,
    }
    /// nlerp's per-pixel unit: m·y² (≈ 1; of the last stage).
    NyXy2 "ny_xy2" {
        role: Role::Wire, shape: Shape::Scalar, uses: Uses::PixelRsqrtNewton, reset: 0,
        frac: FracRule { guard: Guard::W, ..u(2) },
        golden: Golden::None,
        rtl: Rtl::NONE,
        trace: Some(TraceGroup::PixelRsqrt), listing: 133, csv: 293,
    }
    /// nlerp's per-pixel unit: y ≈ 1/sqrt(m), before the output shift by j.
    NyY "ny_y" {
        role: Role::Wire, shape: Shape::Scalar, uses: Uses::PixelRsqrt, reset: 0,
        frac: FracRule { guard: Guard::W, ..u(1) },
        golden: Golden::None,
        rtl: Rtl::NONE,
        trace: Some(TraceGroup::PixelRsqrt), listing: 134, csv: 294,
    }
    /// nlerp: ny = 1/|L| = q(ny_y·2^-j), the unit's output, per pixel.
    Ny "ny" {
        role: Role::Wire, shape: Shape::Scalar, uses: NLERP, reset: 0,
        frac: FracRule { guard: Guard::W, ..u(3) },
        golden: Golden::None,
        rtl: Rtl::NONE,
        trace: Some(TraceGroup::PixelRsqrt), listing: 140, csv: 300,
    }
}

impl RegId {
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Its row of the table.
    pub const fn reg(self) -> &'static Register {
        &REGISTERS[self as usize]
    }

    /// The canonical name, as in `--fmt` and in CSV columns (`fmt_W`).
    pub const fn name(self) -> &'static str {
        self.reg().name
    }

    /// Scalars are one word; vectors are three (x, y, z).
    pub const fn is_vector(self) -> bool {
        matches!(self.reg().shape, Shape::Vector)
    }
}

/// The registers in the order of the datapath listings ([`Register::listing`]): trace
/// signals, golden files, `span`'s setup registers.
pub fn in_listing_order() -> impl Iterator<Item = &'static Register> {
    LISTING_ORDER.iter().map(|r| r.reg())
}

/// The registers in the order of the sweep's `fmt_` columns ([`Register::csv`]).
pub fn in_csv_order() -> impl Iterator<Item = &'static Register> {
    CSV_ORDER.iter().map(|r| r.reg())
}

const LISTING_ORDER: [RegId; NREG] = sorted(false);
const CSV_ORDER: [RegId; NREG] = sorted(true);

/// The ids sorted by their `csv` (or `listing`) position, at compile time.
const fn sorted(csv: bool) -> [RegId; NREG] {
    const fn key(r: &Register, csv: bool) -> u16 {
        if csv {
            r.csv
        } else {
            r.listing
        }
    }
    let mut ids = RegId::ALL;
    let mut i = 0;
    while i < NREG {
        let mut m = i;
        let mut j = i + 1;
        while j < NREG {
            if key(ids[j].reg(), csv) < key(ids[m].reg(), csv) {
                m = j;
            }
            j += 1;
        }
        let t = ids[i];
        ids[i] = ids[m];
        ids[m] = t;
        i += 1;
    }
    ids
}

/// The registers the RTL of design point `cfg` holds in `bank`, in the order it declares
/// them ([`RtlSlot::at`]), each with its slot there: those of its method's datapath (the bits
/// cost model counts nlerp's and the recurrence's registers by their slots, although only the
/// quadratic is emitted).
pub fn rtl_bank(bank: Bank, cfg: &DatapathConfig) -> Vec<(&'static Register, RtlSlot)> {
    let mut v: Vec<(&'static Register, RtlSlot)> = REGISTERS
        .iter()
        .filter(|r| r.uses.in_method(cfg.method))
        .filter_map(|r| {
            let slot = match bank {
                Bank::Setup => r.rtl.setup,
                Bank::Iteration => r.rtl.iteration,
            }?;
            slot.when.by(cfg).then_some((r, slot))
        })
        .collect();
    v.sort_by_key(|(_, s)| s.at);
    v
}

/// Every name, in table order, for messages and for serde.
pub const NAMES: [&str; NREG] = {
    let mut n = [""; NREG];
    let mut i = 0;
    while i < NREG {
        n[i] = REGISTERS[i].name;
        i += 1;
    }
    n
};

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn rows_are_in_regid_order_with_unique_names_and_positions() {
        for (i, r) in REGISTERS.iter().enumerate() {
            assert_eq!(r.id.index(), i);
            assert_eq!(RegId::ALL[i], r.id);
            assert_eq!(r.column, format!("fmt_{}", r.name));
        }
        let names: HashSet<String> = REGISTERS.iter().map(|r| r.name.to_lowercase()).collect();
        assert_eq!(
            names.len(),
            NREG,
            "names are unique ignoring case (--fmt ignores it)"
        );
        let listing: HashSet<u16> = REGISTERS.iter().map(|r| r.listing).collect();
        let csv: HashSet<u16> = REGISTERS.iter().map(|r| r.csv).collect();
        assert_eq!((listing.len(), csv.len()), (NREG, NREG));
        let l: Vec<u16> = in_listing_order().map(|r| r.listing).collect();
        let c: Vec<u16> = in_csv_order().map(|r| r.csv).collect();
        assert!(
            l.len() == NREG && l.windows(2).all(|w| w[0] < w[1]),
            "{l:?}"
        );
        assert!(
            c.len() == NREG && c.windows(2).all(|w| w[0] < w[1]),
            "{c:?}"
        );
    }

    #[test]
    fn rows_agree_with_themselves() {
        for r in &REGISTERS {
            // a recorded register is stored, so it is not a wire or a ROM constant; a traced
            // value is stored, or a rounding point of the per-pixel unit (read with its pixel)
            if r.golden != Golden::None {
                assert!(!matches!(r.role, Role::Wire | Role::Rom), "{}", r.name);
            }
            if r.trace.is_some() {
                assert_ne!(r.role, Role::Rom, "{}", r.name);
                if r.role == Role::Wire {
                    assert_eq!(r.trace, Some(TraceGroup::PixelRsqrt), "{}", r.name);
                }
            }
            if let Golden::Inputs(_) = r.golden {
                assert_eq!(r.role, Role::Input);
            }
        }
        assert_eq!(
            REGISTERS.iter().filter(|r| r.role == Role::Input).count(),
            1,
            "one input register holds both end normals"
        );
    }
}
