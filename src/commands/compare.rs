//! `spanshade compare`: the cheapest design of each method at each 8-bit level, side by side.

use crate::compare::candidates::candidates;
use crate::compare::LevelRow;
use crate::compare::{compare, plot, Comparison, Request};
use crate::optimize::validate::{default_validation_args, validation_workload};
use crate::output::file::{check_writable, write_file};
use crate::output::stdout::{note_raw, print};
use crate::output::{human_f64, render, OutputFormat};
use crate::progress::Progress;
use crate::search_args::PoolArgs;
use crate::sweep::axes::parse_int_list;
use crate::sweep::evaluate::Prepared;
use crate::workload::args::WorkloadArgs;
use anyhow::bail;
use rtl_model::config::Method;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    #[command(flatten)]
    pub workload: WorkloadArgs,
    /// The methods to compare, a comma list (quadratic, nlerp, recurrence).
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        default_value = "quadratic,nlerp,recurrence"
    )]
    pub methods: Vec<Method>,
    /// The 8-bit levels to compare at, a comma list, each above 0 and at most 255.
    #[arg(long, value_name = "LIST", value_delimiter = ',', default_value = "1,0.5,0.25", value_parser = level)]
    pub levels: Vec<f64>,
    /// The uniform designs' fraction bits (every register, automatic guard bits), A..=B or a
    /// comma list, each 1..=40.
    #[arg(long, value_name = "RANGE", default_value = "6..=24")]
    pub frac: String,
    /// Uniform designs only: do not run the optimizer per method and level (much faster).
    #[arg(long)]
    pub no_optimize: bool,
    /// Draw the comparison (cost against max error, one colour per method) to FILE.png.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Also write every uniform design point and optimizer answer as JSON to FILE.
    #[arg(long, value_name = "FILE.json")]
    pub points: Option<PathBuf>,
    /// Output: one row per level and method, as a table, CSV or JSON.
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
    #[command(flatten)]
    pub pool: PoolArgs,
    /// No progress line on stderr.
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

/// One `--levels` value: a level in (0, 255].
fn level(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(x) if x > 0.0 && x <= 255.0 => Ok(x),
        _ => Err(format!(
            "`{s}` is not an 8-bit level above 0 and at most 255"
        )),
    }
}

pub fn run(a: CompareArgs) -> anyhow::Result<()> {
    a.workload.validate()?;
    let fracs: Vec<u32> = parse_int_list("--frac", &a.frac)?;
    if let Some(m) = crate::sweep::axes::first_repeat(&a.methods) {
        bail!("--methods: {m} is listed twice");
    }
    if let Some(f) = fracs.iter().find(|f| !(1..=40).contains(*f)) {
        bail!("--frac {}: {f} is outside 1..=40", a.frac);
    }
    for (flag, p) in [("--plot", &a.plot), ("--points", &a.points)] {
        if let Some(p) = p {
            check_writable(p, flag)?;
        }
    }
    if let Some(p) = &a.plot {
        if !p.extension().is_some_and(|e| e.eq_ignore_ascii_case("png")) {
            bail!("--plot {}: the file must end in .png", p.display());
        }
    }
    let pool = a.pool.pool()?;
    let c: Comparison = pool.install(|| -> anyhow::Result<Comparison> {
        let search = Prepared::new(a.workload.build()?.as_ref());
        let validation = Prepared::new(
            validation_workload(&a.workload, &search, default_validation_args(&a.workload))
                .build()?
                .as_ref(),
        );
        let req = Request {
            levels: a.levels.clone(),
            fracs,
            candidates: candidates(search.max_angle_deg, a.workload.max_len)
                .into_iter()
                .filter(|c| a.methods.contains(&c.method))
                .collect(),
            optimize: !a.no_optimize,
        };
        let progress = Progress::new(1, "compare", a.quiet);
        let r = compare(&req, &search, &validation, &|s| {
            progress.set_message(format!("compare: {s}"))
        });
        progress.finish();
        r
    })?;
    if let Some(p) = &a.plot {
        write_file(p, "--plot", &plot::render_png(&c, p)?)?;
    }
    if let Some(p) = &a.points {
        let mut b = serde_json::to_vec_pretty(&c)?;
        b.push(b'\n');
        write_file(p, "--points", &b)?;
    }
    let bytes = match a.format {
        OutputFormat::Table => render(a.format, &table_rows(&c.rows))?,
        f => render(f, &c.rows)?,
    };
    print(&bytes)?;
    if !a.quiet && a.format == OutputFormat::Table {
        note_raw(&format!("workload: {}\n", c.workload));
    }
    Ok(())
}

/// A level row as the terminal shows it: the cheaper answer only.
#[derive(serde::Serialize)]
struct TableRow {
    level: String,
    method: String,
    cheapest: String,
    cost_bits: String,
    max_err_lsb8: String,
    vs_cheapest: String,
    note: String,
}

fn table_rows(rows: &[LevelRow]) -> Vec<TableRow> {
    let dash = || "-".to_string();
    rows.iter()
        .map(|r| {
            let (what, err) = match r.how.as_str() {
                "optimize" => (
                    format!(
                        "optimize, {}",
                        r.optimized_variant.clone().unwrap_or_default()
                    ),
                    r.optimized_validation_lsb8,
                ),
                "uniform" => (
                    format!(
                        "--frac {}, {}",
                        r.uniform_frac.unwrap_or_default(),
                        r.uniform_variant.clone().unwrap_or_default()
                    ),
                    r.uniform_max_lsb8,
                ),
                _ => ("not met".to_string(), None),
            };
            TableRow {
                level: r.level.to_string(),
                method: r.method.clone(),
                cheapest: what,
                cost_bits: r.cost.map_or_else(dash, |c| c.to_string()),
                max_err_lsb8: err.map_or_else(dash, human_f64),
                vs_cheapest: r
                    .ratio_to_cheapest
                    .map_or_else(dash, |x| format!("{:+.1} %", 100.0 * (x - 1.0))),
                note: r.note.clone(),
            }
        })
        .collect()
}
