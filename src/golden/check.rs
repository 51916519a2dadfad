//! Checking a golden set: re-run the model on the set's own input words and compare every
//! output word, bit for bit.

use super::files::{signals, Manifest, Signal, MANIFEST, VERSION};
use super::spans::golden_spans;
use super::write::sha256_hex;
use crate::workload::args::WorkloadArgs;
use anyhow::{anyhow, bail, Context};
use rtl_model::fixed_point::Format;
use rtl_model::Datapath;
use std::fmt;
use std::path::Path;

/// One differing word.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mismatch {
    pub file: String,
    pub line: usize,
    pub span: usize,
    /// The pixel, for N.
    pub pixel: Option<usize>,
    /// e.g. `N_y`, `G_x`, `h`.
    pub register: String,
    pub expected: String,
    pub actual: String,
}

impl fmt::Display for Mismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "span {}", self.span)?;
        if let Some(p) = self.pixel {
            write!(f, " pixel {p}")?;
        }
        write!(
            f,
            " {}: expected {}, actual {} ({} line {})",
            self.register, self.expected, self.actual, self.file, self.line
        )
    }
}

/// What a check found.
#[derive(Clone, Debug, Default)]
pub struct CheckReport {
    pub words: usize,
    /// The first differences, in file order.
    pub first: Vec<Mismatch>,
    pub mismatches: usize,
    /// Files whose SHA-256 differs from the manifest's.
    pub sha_mismatches: Vec<String>,
    /// Manifest fields that differ from what the model recomputes (`setup_latency 7, the
    /// model says 6`; the workload fields against the inputs they generate).
    pub manifest_mismatches: Vec<String>,
}

impl CheckReport {
    pub fn passed(&self) -> bool {
        self.mismatches == 0
            && self.sha_mismatches.is_empty()
            && self.manifest_mismatches.is_empty()
    }
}

const SHOWN: usize = 10;

pub fn read_manifest(dir: &Path) -> anyhow::Result<Manifest> {
    let path = dir.join(MANIFEST);
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("{}: cannot read the manifest", path.display()))?;
    let m: Manifest = toml::from_str(&text)
        .map_err(|e| anyhow!("{}: malformed manifest: {e}", path.display()))?;
    if m.version != VERSION {
        bail!(
            "{}: golden format version {}, this spanshade reads {VERSION}",
            path.display(),
            m.version
        );
    }
    m.design
        .validate()
        .map_err(|e| anyhow!("{}: design point: {e}", path.display()))?;
    let workload = WorkloadArgs {
        seed: m.seed,
        spans: m.spans,
        max_angle: m.max_angle,
        max_len: m.max_len,
        ..WorkloadArgs::default()
    };
    workload
        .validate_for_unit(m.design.max_len)
        .map_err(|e| anyhow!("{}: {e}", path.display()))?;
    Ok(m)
}

/// The words of one hex file, each checked for its digit count.
fn read_words(
    dir: &Path,
    name: &str,
    fmt: Format,
    want: usize,
) -> anyhow::Result<(Vec<i128>, String)> {
    let path = dir.join(name);
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("{}: cannot read", path.display()))?;
    let digits = fmt.hex_digits();
    // Counted before anything is allocated for them: the manifest's counts are only claims.
    let lines = text.lines().count();
    if lines != want {
        bail!(
            "{}: {lines} words, the manifest says {want} (truncated or extended?)",
            path.display()
        );
    }
    let mut words = Vec::with_capacity(lines);
    for (i, line) in text.lines().enumerate() {
        let ok = line.len() == digits && line.bytes().all(|b| b.is_ascii_hexdigit());
        let bits = if ok {
            u128::from_str_radix(line, 16).ok()
        } else {
            None
        };
        match bits {
            Some(b) if b <= fmt.bit_pattern(-1) => words.push(fmt.from_bit_pattern(b)),
            _ => bail!(
                "{}:{}: `{line}` is not a {digits}-digit hex word of {fmt}",
                path.display(),
                i + 1
            ),
        }
    }
    if words.len() != want {
        bail!(
            "{}: {} words, the manifest says {want} (truncated or extended?)",
            path.display(),
            words.len()
        );
    }
    Ok((words, text))
}

/// Re-run the model on the set in `dir` and compare. An unreadable or malformed set is an
/// error; differing bits are a report.
pub fn check(dir: &Path) -> anyhow::Result<CheckReport> {
    let m = read_manifest(dir)?;
    let dp = Datapath::new(m.design.clone())
        .map_err(|e| anyhow!("{}: design point: {e}", dir.display()))?;
    let cfg = dp.config();
    let sigs = signals(cfg.method);
    let mut report = CheckReport::default();
    let mut data = Vec::new();
    for (name, sig) in sigs.iter() {
        let entry = m
            .files
            .iter()
            .find(|f| f.name == *name)
            .ok_or_else(|| anyhow!("{}: the manifest lists no {name}", dir.display()))?;
        let count = if sig.per_pixel() { m.pixels } else { m.spans };
        let want = sig.per().checked_mul(count).ok_or_else(|| {
            anyhow!(
                "{}: {name}: {count} {} of {} words each is more words than can be counted",
                dir.display(),
                if sig.per_pixel() { "pixels" } else { "spans" },
                sig.per()
            )
        })?;
        let fmt = sig.format(cfg);
        for (field, says, is) in [
            ("format", entry.format.clone(), fmt.to_string()),
            (
                "digits",
                entry.digits.to_string(),
                fmt.hex_digits().to_string(),
            ),
            (
                "per",
                entry.per.clone(),
                if sig.per_pixel() { "pixel" } else { "span" }.to_string(),
            ),
            (
                "words_each",
                entry.words_each.to_string(),
                sig.per().to_string(),
            ),
        ] {
            if says != is {
                bail!(
                    "{}: {name}: the manifest says {field} = {says}, the design point gives {is}",
                    dir.display()
                );
            }
        }
        if entry.words != want {
            bail!(
                "{}: {name}: the manifest says {} words, its counts {want}",
                dir.display(),
                entry.words
            );
        }
        let (words, text) = read_words(dir, name, fmt, want)?;
        if sha256_hex(text.as_bytes()) != entry.sha256 {
            report.sha_mismatches.push(name.to_string());
        }
        data.push(words);
    }
    let find = |f: fn(&Signal) -> bool| &data[sigs.iter().position(|(_, x)| f(x)).expect("listed")];
    let nl = find(|s| matches!(s, Signal::Input { end: 0, .. }));
    let np = find(|s| matches!(s, Signal::Input { end: 1, .. }));
    let len = find(|s| *s == Signal::Len);
    if m.rom != super::rom::rom(&dp) {
        report.manifest_mismatches.push(
            "[rom] (coefficient words, dt rule or rsqrt seed ROMs) is not the model's".into(),
        );
    }
    if m.setup_latency != dp.setup_latency() {
        report.manifest_mismatches.push(format!(
            "setup_latency = {}, the model's is {}",
            m.setup_latency,
            dp.setup_latency()
        ));
    }
    // The inputs are the spans that the manifest's workload (seed, spans, max_angle, max_len)
    // generates: regenerate them and compare, so those fields are checked too.
    let regenerated = golden_spans(m.seed, m.spans, m.max_angle, m.max_len, cfg.max_len);
    let same_inputs = regenerated.len() == m.spans
        && regenerated.iter().enumerate().all(|(k, s)| {
            dp.span_from_f64(s.nl, s.np, s.len as u64).is_ok_and(|i| {
                i.nl[..] == nl[3 * k..3 * k + 3]
                    && i.np[..] == np[3 * k..3 * k + 3]
                    && i.len as i128 == len[k]
            })
        });
    if !same_inputs {
        report.manifest_mismatches.push(format!(
            "the inputs are not the spans of seed = {}, spans = {}, max_angle = {}, max_len = {}",
            m.seed, m.spans, m.max_angle, m.max_len
        ));
    }
    let mut pixel_base = 0usize;
    let mut out = Vec::new();
    let mut inputs = Vec::with_capacity(m.spans);
    let axes = ["x", "y", "z"];
    for span in 0..m.spans {
        let v3 = |w: &Vec<i128>| [w[3 * span], w[3 * span + 1], w[3 * span + 2]];
        let input = dp
            .span_from_raw(v3(nl), v3(np), len[span] as u64)
            .map_err(|e| anyhow!("{}: span {span}: {e}", dir.display()))?;
        let setup = dp.run_setup(&input, 0);
        inputs.push(input);
        out.clear();
        dp.run_span(&input, &mut out);
        if pixel_base + out.len() > m.pixels {
            bail!(
                "{}: the spans' lengths add up to more than the manifest's {} pixels",
                dir.display(),
                m.pixels
            );
        }
        for (k, (name, sig)) in sigs.iter().enumerate() {
            let fmt = sig.format(cfg);
            let (first_word, pixel0) = match sig {
                Signal::Input { .. } | Signal::Len => continue,
                Signal::Setup(_) => (span * sig.per(), None),
                Signal::Pixels(_) => (sig.per() * pixel_base, Some(0)),
            };
            let actual = sig.words(&input, &setup, &out);
            for (j, a) in actual.iter().enumerate() {
                let line = first_word + j;
                let expected = data[k][line];
                report.words += 1;
                if expected != *a {
                    report.mismatches += 1;
                    if report.first.len() < SHOWN {
                        let per = sig.per();
                        let register = if per == 3 {
                            format!("{}_{}", sig.name(), axes[j % 3])
                        } else {
                            sig.name().to_string()
                        };
                        report.first.push(Mismatch {
                            file: name.to_string(),
                            line: line + 1,
                            span,
                            pixel: pixel0.map(|_| j / per),
                            register,
                            expected: fmt.hex(expected),
                            actual: fmt.hex(*a),
                        });
                    }
                }
            }
        }
        pixel_base += out.len();
    }
    if pixel_base != m.pixels {
        bail!(
            "{}: the spans' lengths add up to {pixel_base} pixels, the manifest says {}",
            dir.display(),
            m.pixels
        );
    }
    super::timing::check_timing(dir, &m, &dp, &inputs, &mut report)?;
    Ok(report)
}
