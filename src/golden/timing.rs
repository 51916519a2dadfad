//! The cycle-level part of a golden set: per span the accept edge, the pixel-0 edge and the
//! overflow flags, as the cycle driver produces them when fed as the testbench feeds the RTL
//! (reset on edge 0, then `in_valid` held high while spans remain); the set's counts; and the
//! design digest a testbench checks before it compares anything.

use super::check::{CheckReport, Mismatch};
use super::files::{FileEntry, Manifest};
use super::write::{hex_lines, sha256_hex};
use anyhow::{anyhow, bail, Context};
use rtl_model::config::{DatapathConfig, RegId, NREG};
use rtl_model::datapath::{CycleView, Simulator, SpanInput, SpanOverflow};
use rtl_model::fixed_point::Format;
use rtl_model::Datapath;
use std::path::Path;

/// The files this module adds to a set, in manifest order.
pub const TIMING_FILES: [&str; 5] = [
    "count.hex",
    "accept.hex",
    "pix0.hex",
    "ovf.hex",
    "digest.hex",
];

/// Edge numbers (edge 0 is the reset) and span counts are 32-bit words.
fn cycle_format() -> Format {
    Format::unsigned(32, 0)
}

/// What the cycle driver did with each span.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Timing {
    pub accept: Vec<u64>,
    pub pix0: Vec<u64>,
    /// Bit k: register `RegId::ALL[k]` overflowed in the span (setup and pixels).
    pub flags: Vec<u64>,
}

/// The overflow flags of a span: one bit per register, in `RegId::ALL` order.
pub fn flag_word(o: &SpanOverflow) -> u64 {
    RegId::ALL
        .iter()
        .filter(|r| o.count(**r) > 0)
        .fold(0, |w, r| w | 1u64 << r.index())
}

/// The format of the flags word.
pub fn flags_format() -> Format {
    Format::unsigned(NREG as u32, 0)
}

/// SHA-256 of the design point's canonical TOML: a testbench refuses a set of another one.
pub fn design_sha256(cfg: &DatapathConfig) -> String {
    sha256_hex(cfg.to_toml_string().as_bytes())
}

/// Run `spans` through the cycle driver back to back. The spans are the raw input words a unit
/// receives (so `in` never overflows inside it).
pub fn run_timing(dp: &Datapath, spans: &[SpanInput]) -> anyhow::Result<Timing> {
    let n = spans.len();
    let mut t = Timing {
        accept: Vec::with_capacity(n),
        pix0: Vec::with_capacity(n),
        flags: vec![0; n],
    };
    let pixels: u64 = spans.iter().map(|s| s.len as u64).sum();
    let limit = 100 + pixels + n as u64 * (dp.latency() as u64 + 1);
    let raw = spans.iter().map(|s| SpanInput {
        in_overflows: 0,
        ..*s
    });
    let mut sim = Simulator::new(dp);
    let mut obs = |v: &CycleView<'_>| {
        if v.outputs.accepted {
            t.accept.push(v.cycle);
        }
        if v.regs.out_valid && v.regs.iter.i == 0 {
            t.pix0.push(v.cycle);
        }
        if let Some((span, o)) = v.outputs.done {
            if let Some(f) = t.flags.get_mut(span as usize) {
                *f = flag_word(&o);
            }
        }
    };
    let sum = sim.run_stream(raw, limit, &mut obs);
    if sum.truncated || t.accept.len() != n || t.pix0.len() != n {
        bail!("the cycle driver did not finish {n} spans in {limit} edges");
    }
    Ok(t)
}

/// The words of every timing file, and their formats (`None`: the 256-bit digest).
fn timing_words(
    t: &Timing,
    pixels: usize,
) -> Vec<(&'static str, Option<Format>, Vec<i128>, &'static str)> {
    let n = t.accept.len();
    vec![
        (
            "count.hex",
            Some(cycle_format()),
            vec![n as i128, pixels as i128],
            "set",
        ),
        (
            "accept.hex",
            Some(cycle_format()),
            t.accept.iter().map(|&c| c as i128).collect(),
            "span",
        ),
        (
            "pix0.hex",
            Some(cycle_format()),
            t.pix0.iter().map(|&c| c as i128).collect(),
            "span",
        ),
        (
            "ovf.hex",
            Some(flags_format()),
            t.flags.iter().map(|&f| f as i128).collect(),
            "span",
        ),
        ("digest.hex", None, Vec::new(), "set"),
    ]
}

fn file_text(cfg: &DatapathConfig, fmt: Option<Format>, words: &[i128]) -> String {
    match fmt {
        Some(f) => hex_lines(words, f),
        None => format!("{}\n", design_sha256(cfg)),
    }
}

/// The timing files' texts and manifest entries for a set of `spans` with `pixels` pixels.
pub fn timing_files(
    dp: &Datapath,
    spans: &[SpanInput],
    pixels: usize,
) -> anyhow::Result<Vec<(FileEntry, String)>> {
    let t = run_timing(dp, spans)?;
    let cfg = dp.config();
    Ok(timing_words(&t, pixels)
        .into_iter()
        .map(|(name, fmt, words, per)| {
            let text = file_text(cfg, fmt, &words);
            let entry = FileEntry {
                name: name.to_string(),
                format: fmt.map_or("sha256".to_string(), |f| f.to_string()),
                digits: fmt.map_or(64, |f| f.hex_digits()),
                per: per.to_string(),
                words_each: 1,
                words: if fmt.is_some() { words.len() } else { 1 },
                sha256: sha256_hex(text.as_bytes()),
            };
            (entry, text)
        })
        .collect())
}

/// Compare the set's timing files with the cycle driver's run of `spans`, word by word.
pub fn check_timing(
    dir: &Path,
    m: &Manifest,
    dp: &Datapath,
    spans: &[SpanInput],
    report: &mut CheckReport,
) -> anyhow::Result<()> {
    // a manifest edited by hand (its design point or its digest) is a difference, like a word
    let want = design_sha256(dp.config());
    if m.design_sha256 != want {
        report.mismatches += 1;
        report.first.insert(
            0,
            Mismatch {
                file: "manifest.toml".into(),
                line: 0,
                span: 0,
                pixel: None,
                register: "design_sha256 (not the digest of its design point)".into(),
                expected: m.design_sha256.clone(),
                actual: want,
            },
        );
        report.first.truncate(10);
    }
    let t = run_timing(dp, spans)?;
    let cfg = dp.config();
    for (name, fmt, words, _) in timing_words(&t, m.pixels) {
        let entry = m
            .files
            .iter()
            .find(|f| f.name == name)
            .ok_or_else(|| anyhow!("{}: the manifest lists no {name}", dir.display()))?;
        let path = dir.join(name);
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("{}: cannot read", path.display()))?;
        if sha256_hex(text.as_bytes()) != entry.sha256 {
            report.sha_mismatches.push(name.to_string());
        }
        let expected = file_text(cfg, fmt, &words);
        let (got, exp): (Vec<&str>, Vec<&str>) =
            (text.lines().collect(), expected.lines().collect());
        if got.len() != exp.len() {
            bail!(
                "{}: {} words, the model gives {} (truncated or extended?)",
                path.display(),
                got.len(),
                exp.len()
            );
        }
        for (line, (g, e)) in got.iter().zip(&exp).enumerate() {
            report.words += 1;
            if g != e {
                report.mismatches += 1;
                if report.first.len() < 10 {
                    report.first.push(Mismatch {
                        file: name.to_string(),
                        line: line + 1,
                        span: if entry.per == "span" { line } else { 0 },
                        pixel: None,
                        register: match name {
                            "accept.hex" => "accept edge".into(),
                            "pix0.hex" => "pixel-0 edge".into(),
                            "ovf.hex" => "overflow flags".into(),
                            "digest.hex" => "design digest".into(),
                            _ => "counts".into(),
                        },
                        // as for every file: expected is the set's word, actual the model's
                        expected: g.to_string(),
                        actual: e.to_string(),
                    });
                }
            }
        }
    }
    Ok(())
}
const _: () = assert!(
    NREG <= 64,
    "the overflow flags word is a u64: one bit per register"
);
