//! Sweep axes and the design points they span (their cartesian product).

use anyhow::{anyhow, bail};
use rtl_model::config::{DatapathConfig, Formats, HMethod, IterMethod, Method, RegId};
use rtl_model::fixed_point::{OverflowMode, Rounding};
use rtl_model::units::Rsqrt;
use std::str::FromStr;

/// Integers from `A..=B`, `A..B`, `A` or `A,B,C`; an empty or reversed range is an error
/// naming `flag`.
pub fn parse_int_list<T>(flag: &str, text: &str) -> anyhow::Result<Vec<T>>
where
    T: FromStr + Copy + PartialOrd + TryFrom<i64>,
{
    let bad = || anyhow!("{flag} `{text}`: expected A..=B, A..B, A or A,B,C (integers)");
    let num = |s: &str| -> anyhow::Result<i64> { s.trim().parse::<i64>().map_err(|_| bad()) };
    let values: Vec<i64> = if let Some((a, b)) = text.split_once("..=") {
        let (a, b) = (num(a)?, num(b)?);
        if a > b {
            bail!("{flag} `{text}`: the range is reversed ({a} > {b})");
        }
        too_many(flag, text, (b as i128 - a as i128 + 1) as u128)?;
        (a..=b).collect()
    } else if let Some((a, b)) = text.split_once("..") {
        let (a, b) = (num(a)?, num(b)?);
        if a >= b {
            bail!("{flag} `{text}`: the range is empty");
        }
        too_many(flag, text, (b as i128 - a as i128) as u128)?;
        (a..b).collect()
    } else {
        text.split(',').map(num).collect::<anyhow::Result<_>>()?
    };
    if values.is_empty() {
        bail!("{flag} `{text}`: the range is empty");
    }
    too_many(flag, text, values.len() as u128)?;
    if let Some(d) = first_repeat(&values) {
        bail!("{flag} `{text}`: {d} is listed twice");
    }
    values
        .into_iter()
        .map(|v| T::try_from(v).map_err(|_| anyhow!("{flag} `{text}`: {v} is out of range")))
        .collect()
}

/// An axis has at most 4096 values (checked before a range is expanded).
fn too_many(flag: &str, text: &str, n: u128) -> anyhow::Result<()> {
    if n > 4096 {
        bail!("{flag} `{text}`: more than 4096 values");
    }
    Ok(())
}

/// The first value that occurs twice (a design point would run twice, or be overridden).
pub fn first_repeat<T: PartialEq + Clone>(items: &[T]) -> Option<T> {
    items
        .iter()
        .enumerate()
        .find(|(i, x)| items[..*i].contains(x))
        .map(|(_, x)| x.clone())
}

/// A comma list of named values (`--h exact,cheb2`).
pub fn parse_name_list<T: FromStr + PartialEq>(flag: &str, text: &str) -> anyhow::Result<Vec<T>>
where
    T::Err: std::fmt::Display,
{
    parse_items(flag, text, split_list(text))
}

/// A list of the rsqrt unit's `S,I` pairs: `6,1`, `6,1,8,2` or `6,1;8,2` (`--rsqrt`).
pub fn parse_rsqrt_list(flag: &str, text: &str) -> anyhow::Result<Vec<Rsqrt>> {
    let names: Vec<String> = if text.contains(';') {
        text.split(';')
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect()
    } else {
        let nums: Vec<&str> = text
            .split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .collect();
        if !nums.len().is_multiple_of(2) {
            bail!("{flag} `{text}`: expected S,I pairs (e.g. 6,1 or 6,1,8,2 or 6,1;8,2)");
        }
        nums.chunks(2)
            .map(|c| format!("{},{}", c[0], c[1]))
            .collect()
    };
    parse_items(flag, text, names)
}

/// `names` parsed, with `flag` and `text` named in errors (an empty list, a repeat).
fn parse_items<T: FromStr + PartialEq>(
    flag: &str,
    text: &str,
    names: Vec<String>,
) -> anyhow::Result<Vec<T>>
where
    T::Err: std::fmt::Display,
{
    let items: Vec<T> = names
        .iter()
        .map(|s| s.parse::<T>().map_err(|e| anyhow!("{flag}: {e}")))
        .collect::<anyhow::Result<_>>()?;
    if items.is_empty() {
        bail!("{flag} `{text}`: empty list");
    }
    if let Some(i) = (0..items.len()).find(|&i| items[..i].contains(&items[i])) {
        bail!("{flag} `{text}`: `{}` is listed twice", names[i]);
    }
    Ok(items)
}

/// Split at commas, but keep `poly:a,b,c` together (a poly's coefficients are comma-separated;
/// in a list, separate several with `;`) and `rsqrt:S,I` (`--h exact,rsqrt:6,1,rsqrt:8,2`).
fn split_list(text: &str) -> Vec<String> {
    if text.contains("poly:") {
        return text
            .split(';')
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect();
    }
    let mut items: Vec<String> = Vec::new();
    for s in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        // `rsqrt:S,I` keeps its own comma: an integer after `rsqrt:S` is its I
        let joins = items.last().is_some_and(|last| {
            last.to_ascii_lowercase().starts_with("rsqrt:") && !last.contains(',')
        }) && s.bytes().all(|b| b.is_ascii_digit());
        match items.last_mut() {
            Some(last) if joins => *last = format!("{last},{s}"),
            _ => items.push(s.to_string()),
        }
    }
    items
}

/// Which field of a register `--vary` changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    Width,
    Frac,
}

impl Field {
    pub fn name(self) -> &'static str {
        match self {
            Field::Width => "width",
            Field::Frac => "frac",
        }
    }
}

/// `--vary REG.width=A..=B` or `REG.frac=A..=B`.
#[derive(Clone, Debug, PartialEq)]
pub struct Vary {
    pub reg: RegId,
    pub field: Field,
    pub values: Vec<i32>,
}

impl Vary {
    pub fn parse(text: &str) -> anyhow::Result<Vary> {
        let (lhs, range) = text.split_once('=').ok_or_else(|| {
            anyhow!("--vary `{text}`: expected REG.width=A..=B or REG.frac=A..=B")
        })?;
        let (reg, field) = lhs
            .split_once('.')
            .ok_or_else(|| anyhow!("--vary `{text}`: expected REG.width or REG.frac before `=`"))?;
        let reg: RegId = reg.parse().map_err(|e| anyhow!("--vary `{text}`: {e}"))?;
        let field = match field.trim().to_ascii_lowercase().as_str() {
            "width" | "w" => Field::Width,
            "frac" | "f" => Field::Frac,
            other => bail!("--vary `{text}`: unknown field `{other}` (expected width or frac)"),
        };
        let values = parse_int_list::<i32>("--vary", range.trim())?;
        Ok(Vary { reg, field, values })
    }
}

/// Every axis of a sweep. An empty list means "the base design point's value".
#[derive(Clone, Debug, Default)]
pub struct Axes {
    pub frac: Vec<u32>,
    pub guard_w: Vec<u32>,
    pub guard_d: Vec<u32>,
    pub vary: Vec<Vary>,
    /// The datapath; h and iter apply to the quadratic's points alone.
    pub method: Vec<Method>,
    /// The rsqrt unit of nlerp and the recurrence (the quadratic's points are listed once).
    pub rsqrt: Vec<Rsqrt>,
    pub h: Vec<HMethod>,
    pub iter: Vec<IterMethod>,
    pub rounding: Vec<Rounding>,
    pub overflow: Vec<OverflowMode>,
}

/// One design point of the sweep: its configuration and a label of its axis values.
#[derive(Clone, Debug)]
pub struct Point {
    pub index: usize,
    pub label: String,
    pub cfg: DatapathConfig,
}

/// Options (None = keep) in the cartesian order.
fn opts<T: Clone>(v: &[T]) -> Vec<Option<T>> {
    if v.is_empty() {
        vec![None]
    } else {
        v.iter().cloned().map(Some).collect()
    }
}

impl Axes {
    /// The design points: base, then --frac (with the guards), then --fmt overrides, then
    /// --vary values, then the categorical axes (method, h, iter, rounding, overflow); in
    /// cartesian order with the last axis fastest. A point of a method other than the quadratic
    /// is listed once, not once per h and iteration (which it does not use); points are
    /// numbered in the order listed.
    pub fn points(
        &self,
        base: &DatapathConfig,
        overrides: &[String],
    ) -> anyhow::Result<Vec<Point>> {
        let fracs = opts(&self.frac);
        let gws = opts(&self.guard_w);
        let gds = opts(&self.guard_d);
        let varies: Vec<Vec<Option<i32>>> = self.vary.iter().map(|v| opts(&v.values)).collect();
        let methods = opts(&self.method);
        let rsqrts = opts(&self.rsqrt);
        let hs = opts(&self.h);
        let iters = opts(&self.iter);
        let rnds = opts(&self.rounding);
        let ovfs = opts(&self.overflow);
        let mut radix = vec![fracs.len(), gws.len(), gds.len()];
        radix.extend(varies.iter().map(|v| v.len()));
        radix.extend([
            methods.len(),
            rsqrts.len(),
            hs.len(),
            iters.len(),
            rnds.len(),
            ovfs.len(),
        ]);
        let total: usize = radix.iter().product();
        if total > 100_000 {
            bail!("the sweep has {total} design points; at most 100000 (narrow the axes)");
        }
        let mut out = Vec::with_capacity(total);
        for index in 0..total {
            let mut digits = vec![0; radix.len()];
            let mut rest = index;
            for (d, r) in digits.iter_mut().zip(&radix).rev() {
                *d = rest % r;
                rest /= r;
            }
            let mut cfg = base.clone();
            let mut label = Vec::new();
            let (f, gw, gd) = (fracs[digits[0]], gws[digits[1]], gds[digits[2]]);
            if f.is_some() || gw.is_some() || gd.is_some() {
                let frac = f.ok_or_else(|| anyhow!("--guard-w and --guard-d need --frac"))?;
                cfg.formats = Formats::from_frac(frac, gw, gd, cfg.max_len)
                    .map_err(|e| anyhow!("--frac {frac}: {e}"))?;
                label.push(format!("frac={frac}"));
                if let Some(g) = gw {
                    label.push(format!("gw={g}"));
                }
                if let Some(g) = gd {
                    label.push(format!("gd={g}"));
                }
            }
            for spec in overrides {
                cfg.apply_override(spec)
                    .map_err(|e| anyhow!("--fmt {spec}: {e}"))?;
            }
            for (k, v) in self.vary.iter().enumerate() {
                if let Some(x) = varies[k][digits[3 + k]] {
                    let fmt = cfg.formats.get(v.reg);
                    let new = match v.field {
                        Field::Width => fmt.with_width(x.max(0) as u32),
                        Field::Frac => fmt.with_frac(x),
                    }
                    .map_err(|e| anyhow!("--vary {}: {e}", v.reg))?;
                    cfg.formats.set(v.reg, new);
                    let name = if v.field == Field::Width {
                        "width"
                    } else {
                        "frac"
                    };
                    label.push(format!("{}.{name}={x}", v.reg));
                }
            }
            let c = 3 + self.vary.len();
            if let Some(m) = methods[digits[c]] {
                cfg.method = m;
                label.push(format!("method={m}"));
            }
            if cfg.method == Method::Quadratic {
                // the rsqrt axis is nlerp's and the recurrence's: a quadratic point is listed once
                if digits[c + 1] > 0 {
                    continue;
                }
                cfg.rsqrt = None;
            } else if let Some(u) = rsqrts[digits[c + 1]] {
                cfg.rsqrt = Some(u);
                label.push(format!("rsqrt={u}"));
            }
            cfg.rsqrt = cfg.method_rsqrt();
            let c = c + 1;
            if cfg.method != Method::Quadratic && (digits[c + 1] > 0 || digits[c + 2] > 0) {
                // h and iter are the quadratic's: another method's point is listed once
                continue;
            }
            if let Some(h) = &hs[digits[c + 1]] {
                if cfg.method == Method::Quadratic {
                    cfg.h = h.clone();
                    label.push(format!("h={h}"));
                }
            }
            if let Some(i) = iters[digits[c + 2]] {
                if cfg.method == Method::Quadratic {
                    cfg.iter = i;
                    label.push(format!("iter={i}"));
                }
            }
            if let Some(r) = rnds[digits[c + 3]] {
                cfg.rounding = r;
                label.push(format!("rounding={r}"));
            }
            if let Some(o) = ovfs[digits[c + 4]] {
                cfg.overflow = o;
                label.push(format!("overflow={o}"));
            }
            cfg.validate()
                .map_err(|e| anyhow!("design point {} ({}): {e}", index, label.join(" ")))?;
            out.push(Point {
                index: out.len(),
                label: if label.is_empty() {
                    "base".into()
                } else {
                    label.join(" ")
                },
                cfg,
            });
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_parse_and_bad_ones_are_named() {
        assert_eq!(
            parse_int_list::<u32>("--frac", "3..=5").unwrap(),
            vec![3, 4, 5]
        );
        assert_eq!(parse_int_list::<u32>("--frac", "3..5").unwrap(), vec![3, 4]);
        assert_eq!(parse_int_list::<u32>("--frac", "7,9").unwrap(), vec![7, 9]);
        for bad in ["5..=3", "3..3", "", "a..=b", "-1"] {
            let e = parse_int_list::<u32>("--frac", bad)
                .unwrap_err()
                .to_string();
            assert!(e.starts_with("--frac"), "{e}");
        }
    }

    #[test]
    fn rsqrt_methods_keep_their_comma_in_a_list() {
        assert_eq!(
            split_list("exact, rsqrt:6,1,rsqrt:8,2,cheb3"),
            ["exact", "rsqrt:6,1", "rsqrt:8,2", "cheb3"]
        );
        // a bare `rsqrt:6` followed by a name is left alone (the h parser names it)
        assert_eq!(split_list("rsqrt:6,cheb2"), ["rsqrt:6", "cheb2"]);
    }

    #[test]
    fn vary_parses_and_names_unknown_registers() {
        let v = Vary::parse("W.frac=20..=22").unwrap();
        assert_eq!((v.reg, v.field, v.values.len()), (RegId::W, Field::Frac, 3));
        assert!(Vary::parse("Z.frac=1..=2")
            .unwrap_err()
            .to_string()
            .contains("`Z`"));
        assert!(Vary::parse("W.bits=1..=2").is_err());
    }

    #[test]
    fn points_are_the_cartesian_product_in_order() {
        let axes = Axes {
            frac: vec![10, 11],
            h: vec![HMethod::Exact, HMethod::Cheb2],
            vary: vec![Vary::parse("W.frac=20,21").unwrap()],
            ..Axes::default()
        };
        let pts = axes.points(&DatapathConfig::default(), &[]).unwrap();
        assert_eq!(pts.len(), 8);
        assert_eq!(pts[0].label, "frac=10 W.frac=20 h=exact");
        assert_eq!(pts[7].label, "frac=11 W.frac=21 h=cheb2");
        assert_eq!(pts[3].cfg.formats[RegId::W].frac(), 21);
    }

    #[test]
    fn other_methods_are_listed_once_whatever_the_h_axis() {
        let axes = Axes {
            frac: vec![10],
            method: Method::ALL.to_vec(),
            h: vec![HMethod::Exact, HMethod::Cheb2],
            iter: IterMethod::ALL.to_vec(),
            ..Axes::default()
        };
        let pts = axes.points(&DatapathConfig::default(), &[]).unwrap();
        let labels: Vec<&str> = pts.iter().map(|p| p.label.as_str()).collect();
        assert_eq!(
            labels,
            [
                "frac=10 method=quadratic h=exact iter=fdiff",
                "frac=10 method=quadratic h=exact iter=horner",
                "frac=10 method=quadratic h=cheb2 iter=fdiff",
                "frac=10 method=quadratic h=cheb2 iter=horner",
                "frac=10 method=nlerp",
                "frac=10 method=recurrence",
            ]
        );
        assert!(pts.iter().enumerate().all(|(i, p)| p.index == i));
        assert_eq!(pts[5].cfg.method, Method::Recurrence);
    }
}
