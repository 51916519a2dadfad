//! The layout of a golden set: its manifest and its hex files.

use rtl_model::config::{DatapathConfig, RegId};
use rtl_model::datapath::{SetupRegs, Vec3Raw};
use rtl_model::fixed_point::Format;
use serde::{Deserialize, Serialize};

pub const MANIFEST: &str = "manifest.toml";
pub const VERSION: u32 = 2;

/// What one hex file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// Inputs, per span.
    Nl,
    Np,
    Len,
    /// Setup registers, per span.
    Setup(SetupField),
    /// Every emitted normal, per pixel.
    N,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetupField {
    R,
    H,
    Dt,
    G,
    P,
    Q,
    W0,
    D,
}

/// Every file of a set, in manifest order: (file name, signal).
pub const SIGNALS: [(&str, Signal); 12] = [
    ("nl.hex", Signal::Nl),
    ("np.hex", Signal::Np),
    ("len.hex", Signal::Len),
    ("r.hex", Signal::Setup(SetupField::R)),
    ("h.hex", Signal::Setup(SetupField::H)),
    ("dt.hex", Signal::Setup(SetupField::Dt)),
    ("g.hex", Signal::Setup(SetupField::G)),
    ("p.hex", Signal::Setup(SetupField::P)),
    ("q.hex", Signal::Setup(SetupField::Q)),
    ("w0.hex", Signal::Setup(SetupField::W0)),
    ("d.hex", Signal::Setup(SetupField::D)),
    ("n.hex", Signal::N),
];

impl SetupField {
    pub fn reg(self) -> RegId {
        match self {
            SetupField::R => RegId::R,
            SetupField::H => RegId::H,
            SetupField::Dt => RegId::Dt,
            SetupField::G => RegId::G,
            SetupField::P => RegId::P,
            SetupField::Q => RegId::Q,
            SetupField::W0 => RegId::W,
            SetupField::D => RegId::D,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            SetupField::R => "r",
            SetupField::H => "h",
            SetupField::Dt => "dt",
            SetupField::G => "G",
            SetupField::P => "P",
            SetupField::Q => "Q",
            SetupField::W0 => "W0",
            SetupField::D => "D",
        }
    }
    /// The words of this register of one span (1 for scalars, x y z for vectors).
    pub fn words(self, s: &SetupRegs) -> Vec<i128> {
        let v = |x: Vec3Raw| x.to_vec();
        match self {
            SetupField::R => vec![s.r],
            SetupField::H => vec![s.h],
            SetupField::Dt => vec![s.dt],
            SetupField::G => v(s.g),
            SetupField::P => v(s.p),
            SetupField::Q => v(s.q),
            SetupField::W0 => v(s.w0),
            SetupField::D => v(s.d),
        }
    }
}

impl Signal {
    /// The format of the words (`len` is an unsigned integer wide enough for max_len).
    pub fn format(self, cfg: &DatapathConfig) -> Format {
        match self {
            Signal::Nl | Signal::Np => cfg.formats.input,
            Signal::Len => Format::unsigned(32 - cfg.max_len.leading_zeros(), 0),
            Signal::Setup(f) => cfg.formats.get(f.reg()),
            Signal::N => cfg.formats.n,
        }
    }
    /// Words per span (or per pixel, for N).
    pub fn per(self) -> usize {
        match self {
            Signal::Len | Signal::Setup(SetupField::R | SetupField::H | SetupField::Dt) => 1,
            _ => 3,
        }
    }
    pub fn name(self) -> String {
        match self {
            Signal::Nl => "Nl".into(),
            Signal::Np => "Np".into(),
            Signal::Len => "len".into(),
            Signal::Setup(f) => f.name().into(),
            Signal::N => "N".into(),
        }
    }
}

/// One file of the set, as the manifest describes it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileEntry {
    pub name: String,
    /// The register format of the words (`u9f0` for len).
    pub format: String,
    /// Hex digits per line.
    pub digits: usize,
    /// `span` (words per span, in span order) or `pixel` (every emitted pixel, in order).
    pub per: String,
    /// Words per span or pixel: 1, or 3 for x, y, z.
    pub words_each: usize,
    pub words: usize,
    pub sha256: String,
}

/// `manifest.toml`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    pub version: u32,
    /// The command that wrote the set (informative).
    pub command: String,
    pub seed: u64,
    pub spans: usize,
    pub max_angle: f64,
    /// Longest random span (the edge cases add one of the unit's max_len).
    pub max_len: u32,
    pub pixels: usize,
    pub setup_latency: u32,
    /// SHA-256 of the design point's TOML; `digest.hex` holds it for a testbench to check.
    pub design_sha256: String,
    pub design: DatapathConfig,
    /// The coefficient ROM words and the dt ROM rule.
    pub rom: super::rom::Rom,
    pub files: Vec<FileEntry>,
}
