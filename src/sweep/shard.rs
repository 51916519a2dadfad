//! Shards: the K-th of N deterministic slices of a sweep's design points, and the record each
//! shard output carries so that `merge` can check and combine them.
//!
//! Slice K of N holds the design points whose index i has `i mod N = K - 1` (round robin, so
//! that every shard gets a like mix of cheap and costly points along any axis). A shard output
//! is the one-machine output of its rows wrapped with a record of the sweep:
//! * CSV: a first line `# spanshade sweep shard {JSON}` and a last line
//!   `# end of shard K/N: M rows` (a file cut short has no last line);
//! * JSON: an object `{"spanshade_sweep_shard": {...}, "rows": [...]}`.
//!
//! The record holds the sweep's full definition (every flag that shapes a row, the base design
//! point resolved, the workload) and its SHA-256 digest: shards of different sweeps do not merge.

use anyhow::{anyhow, bail};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// `--shard K/N`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ShardSpec {
    /// 1-based.
    pub k: u32,
    pub n: u32,
}

impl ShardSpec {
    pub fn parse(text: &str) -> anyhow::Result<ShardSpec> {
        let bad = || anyhow!("--shard `{text}`: expected K/N with 1 <= K <= N (e.g. 2/8)");
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let k: u32 = k.trim().parse().map_err(|_| bad())?;
        let n: u32 = n.trim().parse().map_err(|_| bad())?;
        if n == 0 {
            bail!("--shard `{text}`: N must be at least 1");
        }
        if k == 0 || k > n {
            bail!("--shard `{text}`: K must be 1 to {n}");
        }
        Ok(ShardSpec { k, n })
    }

    /// Whether design point `index` belongs to this shard.
    pub fn holds(&self, index: usize) -> bool {
        index % self.n as usize == (self.k - 1) as usize
    }

    /// How many of `points` design points this shard holds.
    pub fn count(&self, points: usize) -> usize {
        let (n, k) = (self.n as usize, (self.k - 1) as usize);
        points / n + usize::from(points % n > k)
    }

    /// The index of this shard's `j`-th design point.
    pub fn index(&self, j: usize) -> usize {
        (self.k - 1) as usize + j * self.n as usize
    }
}

/// Everything that shapes a sweep's rows, as the flags gave it (defaults filled in).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct SweepDefinition {
    pub spanshade: String,
    /// The workload (`describe()`), and its flags.
    pub workload: String,
    pub workload_flags: Vec<String>,
    /// The base design point as TOML, after --config and --max-len.
    pub base: String,
    /// --fmt, then every axis flag with its value, in flag order.
    pub axes: Vec<String>,
    pub target: Option<String>,
    /// csv or json.
    pub format: String,
    pub points: usize,
}

impl SweepDefinition {
    pub fn digest(&self) -> String {
        let text = serde_json::to_string(self).expect("serializable");
        Sha256::digest(text.as_bytes())
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    }
}

/// The record at the head of a shard output.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct ShardHeader {
    pub shard: u32,
    pub of: u32,
    pub rows: usize,
    pub digest: String,
    pub definition: SweepDefinition,
}

impl ShardHeader {
    pub fn new(spec: ShardSpec, definition: SweepDefinition) -> ShardHeader {
        ShardHeader {
            shard: spec.k,
            of: spec.n,
            rows: spec.count(definition.points),
            digest: definition.digest(),
            definition,
        }
    }

    pub fn spec(&self) -> ShardSpec {
        ShardSpec {
            k: self.shard,
            n: self.of,
        }
    }
}

pub const CSV_HEAD: &str = "# spanshade sweep shard ";
pub const JSON_KEY: &str = "spanshade_sweep_shard";

/// The last line of a CSV shard.
pub fn csv_trailer(h: &ShardHeader) -> String {
    format!("# end of shard {}/{}: {} rows\n", h.shard, h.of, h.rows)
}

/// A shard output from the one-machine bytes of its rows (`body`: CSV or JSON).
pub fn wrap(h: &ShardHeader, format: &str, body: &[u8]) -> anyhow::Result<Vec<u8>> {
    match format {
        "csv" => {
            let mut out = format!("{CSV_HEAD}{}\n", serde_json::to_string(h)?).into_bytes();
            out.extend_from_slice(body);
            out.extend_from_slice(csv_trailer(h).as_bytes());
            Ok(out)
        }
        "json" => {
            let rows: serde_json::Value = serde_json::from_slice(body)?;
            let mut v = serde_json::Map::new();
            v.insert(JSON_KEY.into(), serde_json::to_value(h)?);
            v.insert("rows".into(), rows);
            let mut out = serde_json::to_vec_pretty(&serde_json::Value::Object(v))?;
            out.push(b'\n');
            Ok(out)
        }
        other => bail!("--shard writes csv or json (for `spanshade merge`), not {other}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slices_cover_every_point_once() {
        for n in 1..7u32 {
            for points in 0..20usize {
                let mut seen = vec![0; points];
                for k in 1..=n {
                    let s = ShardSpec { k, n };
                    let mine: Vec<usize> = (0..points).filter(|&i| s.holds(i)).collect();
                    assert_eq!(mine.len(), s.count(points));
                    for (j, &i) in mine.iter().enumerate() {
                        assert_eq!(s.index(j), i);
                        seen[i] += 1;
                    }
                }
                assert!(seen.iter().all(|&c| c == 1));
            }
        }
    }

    #[test]
    fn bad_shards_are_named() {
        for (text, needle) in [
            ("0/3", "K must be 1 to 3"),
            ("4/3", "K must be 1 to 3"),
            ("1/0", "N must be at least 1"),
            ("1", "expected K/N"),
            ("a/b", "expected K/N"),
            ("-1/3", "expected K/N"),
        ] {
            let e = ShardSpec::parse(text).unwrap_err().to_string();
            assert!(e.contains("--shard") && e.contains(needle), "{text}: {e}");
        }
        assert_eq!(ShardSpec::parse("2/8").unwrap(), ShardSpec { k: 2, n: 8 });
    }
}
