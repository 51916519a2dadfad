//! An axis or base format that changes no design point of the sweep is refused, not run: `--h`
//! and `--iter` are the quadratic's, and a register's `--fmt`/`--vary` only matter to the
//! methods whose datapath has it (the rule `DesignArgs` applies to one design point).

use super::axes::Point;
use anyhow::bail;
use rtl_model::config::{Method, RegId};

/// `h` and `iter` are the `--h`/`--iter` lists as given; `vary` and `fmt` the `--vary` and
/// `--fmt` specs.
pub fn check(
    points: &[Point],
    h: Option<&str>,
    iter: Option<&str>,
    vary: &[String],
    fmt: &[String],
) -> anyhow::Result<()> {
    let methods: Vec<Method> = points.iter().fold(Vec::new(), |mut v, p| {
        if !v.contains(&p.cfg.method) {
            v.push(p.cfg.method);
        }
        v
    });
    let names = || {
        methods
            .iter()
            .map(|m| m.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    if !methods.contains(&Method::Quadratic) {
        for (flag, list) in [("--h", h), ("--iter", iter)] {
            if let Some(list) = list {
                bail!(
                    "{flag} {list}: the quadratic's, and the sweep has no quadratic point (its \
                     methods: {}; add quadratic to --method)",
                    names()
                );
            }
        }
    }
    let specs = vary
        .iter()
        .map(|s| ("--vary", s, s.split_once('.')))
        .chain(fmt.iter().map(|s| ("--fmt", s, s.split_once('='))));
    for (flag, spec, split) in specs {
        // malformed specs are named where they are parsed
        let Some(reg) = split.and_then(|(r, _)| r.parse::<RegId>().ok()) else {
            continue;
        };
        if !methods.iter().any(|&m| reg.reg().uses.in_method(m)) {
            bail!(
                "{flag} {spec}: register {} is in no design point's datapath (the sweep's \
                 methods: {})",
                reg.name(),
                names()
            );
        }
    }
    Ok(())
}
