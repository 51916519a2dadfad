//! Combining shard outputs (see [`super::shard`]) into the bytes the one-machine sweep writes:
//! rows interleaved back into design-point order, the Pareto front recomputed over all of them.
//!
//! Every check names the file at fault: not a shard, cut short, a corrupt record, a shard of
//! another sweep, a shard given twice, shards missing (by number), rows out of place.

use super::pareto::pareto_front;
use super::row::{SweepRow, Target};
use super::shard::{csv_trailer, ShardHeader, SweepDefinition, CSV_HEAD, JSON_KEY};
use crate::output::flags::yes_no;
use anyhow::{anyhow, bail, Context};
use rtl_model::config::registers::in_csv_order;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One shard's rows, each as its cells in column order.
enum Rows {
    Csv(Vec<csv::StringRecord>),
    Json(Vec<serde_json::Map<String, Value>>),
}

struct Shard {
    path: PathBuf,
    header: ShardHeader,
    columns: Vec<String>,
    rows: Rows,
}

/// The merged sweep: its definition, its columns and rows (cells as text, for the answer), and
/// the output bytes.
pub struct Merged {
    pub definition: SweepDefinition,
    pub columns: Vec<String>,
    pub cells: Vec<Vec<String>>,
    pub bytes: Vec<u8>,
}

fn read_shard(path: &Path) -> anyhow::Result<Shard> {
    let name = path.display();
    let text = std::fs::read_to_string(path).with_context(|| format!("{name}: cannot read"))?;
    if let Some(rest) = text.strip_prefix(CSV_HEAD) {
        let (head, body) = rest
            .split_once('\n')
            .ok_or_else(|| anyhow!("{name}: truncated: the shard record has no end of line"))?;
        let header: ShardHeader = serde_json::from_str(head)
            .map_err(|e| anyhow!("{name}: the shard record is not valid: {e}"))?;
        check_record(path, &header)?;
        let trailer = csv_trailer(&header);
        let body = body.strip_suffix(trailer.as_str()).ok_or_else(|| {
            anyhow!(
                "{name}: truncated: it does not end with `{}` (the shard did not finish, or the file was cut)",
                trailer.trim_end()
            )
        })?;
        let mut r = csv::ReaderBuilder::new().from_reader(body.as_bytes());
        let columns = r
            .headers()
            .map_err(|e| anyhow!("{name}: bad CSV header: {e}"))?
            .iter()
            .map(String::from)
            .collect();
        let rows = r
            .records()
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| anyhow!("{name}: bad CSV: {e}"))?;
        return Ok(Shard {
            path: path.into(),
            header,
            columns,
            rows: Rows::Csv(rows),
        });
    }
    if text.trim_start().starts_with('{') {
        let v: Value = serde_json::from_str(&text)
            .map_err(|e| anyhow!("{name}: not valid JSON (truncated?): {e}"))?;
        let header: ShardHeader = v
            .get(JSON_KEY)
            .cloned()
            .ok_or_else(|| anyhow!("{name}: no `{JSON_KEY}` record: not a sweep shard"))
            .and_then(|h| {
                serde_json::from_value(h)
                    .map_err(|e| anyhow!("{name}: the shard record is not valid: {e}"))
            })?;
        check_record(path, &header)?;
        let rows: Vec<serde_json::Map<String, Value>> = match v.get("rows") {
            Some(Value::Array(a)) => a
                .iter()
                .map(|r| match r {
                    Value::Object(m) => Ok(m.clone()),
                    _ => Err(anyhow!("{name}: a row is not an object")),
                })
                .collect::<anyhow::Result<_>>()?,
            _ => bail!("{name}: no `rows` array"),
        };
        let columns = rows
            .first()
            .map(|m| m.keys().cloned().collect())
            .unwrap_or_default();
        return Ok(Shard {
            path: path.into(),
            header,
            columns,
            rows: Rows::Json(rows),
        });
    }
    bail!("{name}: not a sweep shard (write shards with `spanshade sweep --shard K/N --format csv|json`)")
}

fn check_record(path: &Path, h: &ShardHeader) -> anyhow::Result<()> {
    let name = path.display();
    if h.definition.digest() != h.digest {
        bail!("{name}: the shard record is corrupt (its digest does not match its definition)");
    }
    if h.of == 0 || h.shard == 0 || h.shard > h.of {
        bail!("{name}: shard {}/{} is not a valid slice", h.shard, h.of);
    }
    if h.rows != h.spec().count(h.definition.points) {
        bail!("{name}: the shard record's row count is wrong");
    }
    Ok(())
}

impl Shard {
    fn len(&self) -> usize {
        match &self.rows {
            Rows::Csv(r) => r.len(),
            Rows::Json(r) => r.len(),
        }
    }

    /// Row `j`'s cell in column `c`, as text.
    fn cell(&self, j: usize, c: usize) -> String {
        match &self.rows {
            Rows::Csv(r) => r[j].get(c).unwrap_or("").to_string(),
            Rows::Json(r) => match r[j].get(&self.columns[c]) {
                Some(Value::String(s)) => s.clone(),
                // JSON writes the infinite bound as null
                Some(Value::Null) => "inf".into(),
                None => String::new(),
                Some(v) => v.to_string(),
            },
        }
    }
}

/// How two definitions differ: per field, the first differing value of each side.
fn differences(a: &SweepDefinition, b: &SweepDefinition) -> Vec<String> {
    let (Ok(Value::Object(a)), Ok(Value::Object(b))) =
        (serde_json::to_value(a), serde_json::to_value(b))
    else {
        return vec![];
    };
    let show = |v: Option<&Value>| {
        let s = match v {
            Some(Value::String(s)) => s.clone(),
            Some(v) => v.to_string(),
            None => "nothing".into(),
        };
        s.chars().take(60).collect::<String>()
    };
    a.iter()
        .filter(|(k, v)| b.get(*k) != Some(*v))
        .map(|(k, va)| match (va, b.get(k)) {
            (Value::Array(x), Some(Value::Array(y))) => {
                let i = (0..x.len().max(y.len()))
                    .find(|&i| x.get(i) != y.get(i))
                    .unwrap_or(0);
                format!("{k}: {} vs {}", show(x.get(i)), show(y.get(i)))
            }
            (va, vb) => format!("{k}: {} vs {}", show(Some(va)), show(vb)),
        })
        .collect()
}

/// Merge the shard outputs at `paths` (any order) into the one-machine output.
pub fn merge(paths: &[PathBuf]) -> anyhow::Result<Merged> {
    if paths.is_empty() {
        bail!("merge: give the shard outputs to merge");
    }
    let shards: Vec<Shard> = paths
        .iter()
        .map(|p| read_shard(p))
        .collect::<anyhow::Result<_>>()?;
    let first = &shards[0];
    let mut by_k: BTreeMap<u32, &Shard> = BTreeMap::new();
    for s in &shards {
        if s.header.digest != first.header.digest {
            bail!(
                "{} and {} are shards of different sweeps ({})",
                first.path.display(),
                s.path.display(),
                differences(&first.header.definition, &s.header.definition).join("; ")
            );
        }
        if s.header.of != first.header.of {
            bail!(
                "{} is shard {}/{} but {} is shard {}/{}: one sweep, one N",
                s.path.display(),
                s.header.shard,
                s.header.of,
                first.path.display(),
                first.header.shard,
                first.header.of
            );
        }
        if let Some(other) = by_k.insert(s.header.shard, s) {
            bail!(
                "shard {}/{} is given twice: {} and {}",
                s.header.shard,
                s.header.of,
                other.path.display(),
                s.path.display()
            );
        }
        if s.columns != first.columns {
            bail!(
                "{}: its columns differ from {}'s",
                s.path.display(),
                first.path.display()
            );
        }
        if s.len() != s.header.rows {
            bail!(
                "{}: {} rows, but shard {}/{} of {} design points has {} (the file was cut or edited)",
                s.path.display(),
                s.len(),
                s.header.shard,
                s.header.of,
                s.header.definition.points,
                s.header.rows
            );
        }
    }
    let n = first.header.of;
    let missing: Vec<String> = (1..=n)
        .filter(|k| !by_k.contains_key(k))
        .map(|k| k.to_string())
        .collect();
    if !missing.is_empty() {
        bail!(
            "missing shard{} {} of {n} (given: {})",
            if missing.len() > 1 { "s" } else { "" },
            missing.join(", "),
            by_k.keys()
                .map(|k| k.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let col = |name: &str| {
        first
            .columns
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| anyhow!("{}: no `{name}` column", first.path.display()))
    };
    let (c_config, c_cost, c_err, c_pareto) = (
        col("config")?,
        col("cost_bits")?,
        col("max_err_vec")?,
        col("pareto")?,
    );
    let points = first.header.definition.points;
    // (shard, row) of each design point, in order
    let mut order = Vec::with_capacity(points);
    for i in 0..points {
        let k = (i % n as usize) as u32 + 1;
        order.push((by_k[&k], i / n as usize));
    }
    let mut cells: Vec<Vec<String>> = Vec::with_capacity(points);
    let mut pts = Vec::with_capacity(points);
    for (i, &(s, j)) in order.iter().enumerate() {
        let row: Vec<String> = (0..first.columns.len()).map(|c| s.cell(j, c)).collect();
        let want = format!("dp{i:03}");
        if row[c_config] != want {
            bail!(
                "{}: row {} is {}, expected {want} (rows out of place)",
                s.path.display(),
                j + 1,
                row[c_config]
            );
        }
        let bad = |c: usize| anyhow!("{}: {want}: bad {}", s.path.display(), first.columns[c]);
        let cost: u64 = row[c_cost].parse().map_err(|_| bad(c_cost))?;
        let err: f64 = row[c_err].parse().map_err(|_| bad(c_err))?;
        pts.push((cost, err));
        cells.push(row);
    }
    let front = pareto_front(&pts);
    for (row, on) in cells.iter_mut().zip(&front) {
        row[c_pareto] = yes_no(*on).into();
    }
    let bytes = match first.rows {
        Rows::Csv(_) => {
            let mut w = csv::Writer::from_writer(Vec::new());
            w.write_record(&first.columns)?;
            for r in &cells {
                w.write_record(r)?;
            }
            w.into_inner().map_err(|e| anyhow!("csv: {e}"))?
        }
        Rows::Json(_) => {
            let mut out = Vec::with_capacity(points);
            for (&(s, j), on) in order.iter().zip(&front) {
                let Rows::Json(r) = &s.rows else {
                    unreachable!("one format: the digest covers it")
                };
                let mut m = r[j].clone();
                let p = &first.columns[c_pareto];
                let v = match m.get(p) {
                    Some(Value::Bool(_)) => Value::Bool(*on),
                    _ => Value::String(yes_no(*on).into()),
                };
                m.insert(p.clone(), v);
                out.push(Value::Object(m));
            }
            let mut b = serde_json::to_vec_pretty(&out)?;
            b.push(b'\n');
            b
        }
    };
    Ok(Merged {
        definition: first.header.definition.clone(),
        columns: first.columns.clone(),
        cells,
        bytes,
    })
}

impl Merged {
    /// The merged rows as the sweep builds them (for its answer), read back from their cells.
    pub fn rows(&self) -> anyhow::Result<Vec<SweepRow>> {
        let col = |name: &str| {
            self.columns
                .iter()
                .position(|c| c == name)
                .ok_or_else(|| anyhow!("merged rows lack the `{name}` column"))
        };
        let mut out = Vec::with_capacity(self.cells.len());
        for r in &self.cells {
            let text = |name: &str| -> anyhow::Result<String> { Ok(r[col(name)?].clone()) };
            let num = |name: &str| -> anyhow::Result<f64> {
                let t = text(name)?;
                t.parse().map_err(|_| anyhow!("{}: bad {name} `{t}`", r[0]))
            };
            let int = |name: &str| -> anyhow::Result<u64> {
                let t = text(name)?;
                t.parse().map_err(|_| anyhow!("{}: bad {name} `{t}`", r[0]))
            };
            let mut formats = rtl_model::DatapathConfig::default().formats;
            for reg in in_csv_order() {
                let t = text(reg.column)?;
                formats[reg.id] = t
                    .parse()
                    .map_err(|e| anyhow!("{}: bad {} `{t}`: {e}", r[0], reg.column))?;
            }
            out.push(SweepRow {
                config: text("config")?,
                label: text("label")?,
                formats,
                method: text("method")?,
                rsqrt: text("rsqrt")?,
                h: text("h")?,
                iter: text("iter")?,
                rounding: text("rounding")?,
                overflow: text("overflow")?,
                cost_bits: int("cost_bits")?,
                synth: None,
                max_err_vec: num("max_err_vec")?,
                mean_err_vec: num("mean_err_vec")?,
                rms_err_vec: num("rms_err_vec")?,
                p999_err_vec: num("p999_err_vec")?,
                max_err_ang_deg: num("max_err_ang_deg")?,
                max_err_len: num("max_err_len")?,
                max_err_lsb8: num("max_err_lsb8")?,
                overflows: int("overflows")?,
                overflow_regs: text("overflow_regs")?,
                zero_n_pixels: int("zero_n_pixels")?,
                floor_max_err_vec: num("floor_max_err_vec")?,
                floor_max_err_ang_deg: num("floor_max_err_ang_deg")?,
                floor_max_err_lsb8: num("floor_max_err_lsb8")?,
                bound_err_vec: num("bound_err_vec")?,
                pixels: int("pixels")?,
                pareto: text("pareto")? == yes_no(true),
                meets_target: match text("meets_target")?.as_str() {
                    "" => None,
                    t => Some(t == yes_no(true)),
                },
            });
        }
        Ok(out)
    }

    /// The sweep's target, from its definition.
    pub fn target(&self) -> anyhow::Result<Option<Target>> {
        let Some(t) = &self.definition.target else {
            return Ok(None);
        };
        let bad = || anyhow!("the shards' target `{t}` is not one this version reads");
        let (flag, x) = t.split_once(' ').ok_or_else(bad)?;
        let x: f64 = x.parse().map_err(|_| bad())?;
        match flag {
            "--target-lsb8" => Ok(Some(Target::Lsb8(x))),
            "--target-ang-deg" => Ok(Some(Target::AngDeg(x))),
            _ => Err(bad()),
        }
    }
}
