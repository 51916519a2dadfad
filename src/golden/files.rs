//! The layout of a golden set: its manifest and its hex files.

use rtl_model::config::registers::{in_listing_order, Golden};
use rtl_model::config::{DatapathConfig, Method, RegId};
use rtl_model::datapath::{SetupRegs, SpanInput, Vec3Raw};
use rtl_model::fixed_point::Format;
use serde::{Deserialize, Serialize};

pub const MANIFEST: &str = "manifest.toml";
pub const VERSION: u32 = 2;

/// What one hex file holds. The files come from the register table ([`Golden`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// One end normal of the span's input (0: Nl, 1: Np), per span, in `reg`'s format.
    Input { reg: RegId, end: usize },
    /// The span's length, per span.
    Len,
    /// A register's value after setup, per span.
    Setup(RegId),
    /// Every emitted value of a register, per pixel.
    Pixels(RegId),
}

/// Every file of a set of a design point of `method`, in manifest order: the inputs, len,
/// the setup registers (in the table's listing order), then the per-pixel outputs. A register
/// of another method's datapath has no file.
pub fn signals(method: Method) -> Vec<(&'static str, Signal)> {
    let mut v = Vec::new();
    let ours = || in_listing_order().filter(move |r| r.uses.in_method(method));
    for r in ours() {
        if let Golden::Inputs(ends) = r.golden {
            for (end, (file, _)) in ends.into_iter().enumerate() {
                v.push((file, Signal::Input { reg: r.id, end }));
            }
        }
    }
    v.push(("len.hex", Signal::Len));
    for r in ours() {
        if let Golden::Setup { file, .. } = r.golden {
            v.push((file, Signal::Setup(r.id)));
        }
    }
    for r in ours() {
        if let Golden::Pixels(file) = r.golden {
            v.push((file, Signal::Pixels(r.id)));
        }
    }
    v
}

impl Signal {
    /// The format of the words (`len` is an unsigned integer wide enough for max_len).
    pub fn format(self, cfg: &DatapathConfig) -> Format {
        match self {
            Signal::Len => Format::unsigned(32 - cfg.max_len.leading_zeros(), 0),
            Signal::Input { reg, .. } | Signal::Setup(reg) | Signal::Pixels(reg) => {
                cfg.formats[reg]
            }
        }
    }
    /// Words per span (or per pixel).
    pub fn per(self) -> usize {
        match self {
            Signal::Len => 1,
            Signal::Input { reg, .. } | Signal::Setup(reg) | Signal::Pixels(reg) => {
                reg.reg().shape.words()
            }
        }
    }
    /// Whether it has words per pixel (else per span).
    pub fn per_pixel(self) -> bool {
        matches!(self, Signal::Pixels(_))
    }
    /// Its name in reports: `Nl`, `len`, `W0`, `N`.
    pub fn name(self) -> &'static str {
        match self {
            Signal::Len => "len",
            Signal::Input { reg, end } => match reg.reg().golden {
                Golden::Inputs(ends) => ends[end].1,
                _ => reg.name(),
            },
            Signal::Setup(reg) => match reg.reg().golden {
                Golden::Setup { name, .. } => name,
                _ => reg.name(),
            },
            Signal::Pixels(reg) => reg.name(),
        }
    }
    /// Its words for one span: the inputs, the setup registers after setup, or the pixels.
    pub fn words(self, input: &SpanInput, setup: &SetupRegs, pixels: &[Vec3Raw]) -> Vec<i128> {
        match self {
            Signal::Input { end: 0, .. } => input.nl.to_vec(),
            Signal::Input { .. } => input.np.to_vec(),
            Signal::Len => vec![input.len as i128],
            Signal::Setup(reg) => setup
                .words(reg)
                .expect("a register recorded after setup is a setup register")
                .to_vec(),
            Signal::Pixels(_) => pixels.iter().flatten().copied().collect(),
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
