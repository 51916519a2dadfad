//! Writing a golden set.

use super::files::{signals, FileEntry, Manifest, MANIFEST, VERSION};
use super::spans::golden_spans;
use crate::output::file::{create_dir_all, write_file};
use anyhow::anyhow;
use rtl_model::Datapath;
use sha2::{Digest, Sha256};
use std::path::Path;

/// The workload of a set, and the command line recorded in its manifest.
#[derive(Clone, Debug)]
pub struct GoldenParams {
    pub seed: u64,
    pub spans: usize,
    pub max_angle: f64,
    pub max_len: u32,
    pub command: String,
}

/// One word per line, `digits` hex digits, the two's-complement pattern at the format's width.
pub fn hex_lines(words: &[i128], fmt: rtl_model::fixed_point::Format) -> String {
    let mut s = String::with_capacity(words.len() * (fmt.hex_digits() + 1));
    for &w in words {
        s.push_str(&fmt.hex(w));
        s.push('\n');
    }
    s
}

pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Run the model over the set's spans and write every file and the manifest into `dir`.
pub fn write_set(dir: &Path, dp: &Datapath, p: &GoldenParams) -> anyhow::Result<Manifest> {
    write_set_as(dir, "--out", dp, p)
}

/// [`write_set`], with `flag` (`--out` or `--update`) naming the folder in errors.
pub fn write_set_as(
    dir: &Path,
    flag: &str,
    dp: &Datapath,
    p: &GoldenParams,
) -> anyhow::Result<Manifest> {
    let cfg = dp.config();
    let spans = golden_spans(p.seed, p.spans, p.max_angle, p.max_len, cfg.max_len);
    let inputs = spans
        .iter()
        .map(|s| dp.span_from_f64(s.nl, s.np, s.len.into()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| anyhow!("golden span: {e}"))?;
    let sigs = signals(cfg.method);
    let mut words: Vec<Vec<i128>> = vec![Vec::new(); sigs.len()];
    let mut out = Vec::new();
    for s in &inputs {
        let setup = dp.run_setup(s, 0);
        out.clear();
        dp.run_span(s, &mut out);
        for (k, (_, sig)) in sigs.iter().enumerate() {
            words[k].extend(sig.words(s, &setup, &out));
        }
    }
    create_dir_all(dir, flag)?;
    let mut files = Vec::new();
    for (k, (name, sig)) in sigs.iter().enumerate() {
        let fmt = sig.format(cfg);
        let text = hex_lines(&words[k], fmt);
        write_file(&dir.join(name), flag, text.as_bytes())?;
        files.push(FileEntry {
            name: name.to_string(),
            format: fmt.to_string(),
            digits: fmt.hex_digits(),
            per: if sig.per_pixel() { "pixel" } else { "span" }.into(),
            words_each: sig.per(),
            words: words[k].len(),
            sha256: sha256_hex(text.as_bytes()),
        });
    }
    let pixels = inputs.iter().map(|s| s.len as usize).sum();
    for (entry, text) in super::timing::timing_files(dp, &inputs, pixels)? {
        write_file(&dir.join(&entry.name), flag, text.as_bytes())?;
        files.push(entry);
    }
    let manifest = Manifest {
        version: VERSION,
        command: p.command.clone(),
        seed: p.seed,
        spans: inputs.len(),
        max_angle: p.max_angle,
        max_len: p.max_len,
        pixels,
        setup_latency: dp.setup_latency(),
        design_sha256: super::timing::design_sha256(cfg),
        design: cfg.clone(),
        rom: super::rom::rom(dp),
        files,
    };
    let text = format!(
        "# spanshade golden vectors: see tests/golden/README.md. Written by `{}`.\n{}",
        p.command,
        toml::to_string(&manifest).map_err(|e| anyhow!("manifest: {e}"))?
    );
    write_file(&dir.join(MANIFEST), flag, text.as_bytes())?;
    Ok(manifest)
}
