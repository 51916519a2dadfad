//! `spanshade optimize`: the cheapest per-register word widths that meet an error target.

use crate::cost::{CostArgs, Coster};
use crate::design::DesignArgs;
use crate::optimize::report::{RegisterRow, Summary};
use crate::optimize::validate::{
    validation_workload, DEFAULT_VALIDATE_SEED, VALIDATE_SPANS_FACTOR,
};
use crate::optimize::{optimize, Outcome, Request};
use crate::output::file::{check_writable, write_file};
use crate::output::stdout::{note_raw, print};
use crate::output::{human_f64, render, OutputFormat};
use crate::progress::Progress;
use crate::search_args::{PoolArgs, TargetArgs, DEFAULT_TARGET_LSB8};
use crate::sweep::evaluate::Prepared;
use crate::sweep::row::Target;
use crate::workload::args::WorkloadArgs;
use anyhow::{anyhow, bail};
use rtl_model::config::RegId;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct OptimizeArgs {
    #[command(flatten)]
    pub design: DesignArgs,
    #[command(flatten)]
    pub workload: WorkloadArgs,
    #[command(flatten)]
    pub target: TargetArgs,
    #[command(flatten)]
    pub cost: CostArgs,
    /// Registers to size, a comma list [default: every register the design pays for, but those
    /// fixed with --fmt]; the others keep the base design's format.
    #[arg(long, value_name = "REG,..")]
    pub free: Option<String>,
    /// Seed of the independent validation workload [default: 20261214, never the search's]; it
    /// is the search's kind of workload with this seed, or for a mesh random spans up to the
    /// mesh's largest angle; 0 to 2^63 - 1, as --seed.
    #[arg(long, value_name = "S", value_parser = crate::workload::args::parse_seed)]
    pub validate_seed: Option<u64>,
    /// Spans of the validation workload [default: 4 × --spans].
    #[arg(long, value_name = "N")]
    pub validate_spans: Option<usize>,
    /// Write the design point as TOML (load it with --config) to FILE.
    #[arg(long, value_name = "FILE.toml")]
    pub output: Option<PathBuf>,
    /// Report: a table (with the TOML below it), CSV (one row per register) or JSON.
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
    #[command(flatten)]
    pub pool: PoolArgs,
    /// No progress bar. The summary (cost, target, validation) is a result and stays: on
    /// stderr with CSV, in the table or JSON otherwise.
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

fn parse_regs(text: &str) -> anyhow::Result<Vec<RegId>> {
    let mut v: Vec<RegId> = Vec::new();
    for part in text.split(',') {
        let r: RegId = part.parse().map_err(|e| anyhow!("--free {text}: {e}"))?;
        if v.contains(&r) {
            bail!("--free {text}: {r} is listed twice");
        }
        v.push(r);
    }
    Ok(v)
}

/// The flags, validated into a request and the two workloads' flags.
fn plan(a: &OptimizeArgs) -> anyhow::Result<(Request, WorkloadArgs, WorkloadArgs)> {
    a.workload.validate()?;
    let target = a
        .target
        .target()?
        .unwrap_or(Target::Lsb8(DEFAULT_TARGET_LSB8));
    let mut design = a.design.clone();
    design.unit_max_len = design.unit_max_len.or(Some(a.workload.max_len));
    let base = design.resolve()?;
    if base.max_len < a.workload.max_len {
        bail!(
            "--unit-max-len {}: below --max-len {}; the unit must take the workload's spans",
            base.max_len,
            a.workload.max_len
        );
    }
    let pinned: Vec<RegId> = a
        .design
        .fmt
        .iter()
        .filter_map(|s| s.split_once('=').and_then(|(r, _)| r.parse().ok()))
        .collect();
    let h_fixed = a.design.h.is_some() || a.design.config.is_some();
    let validate_seed = match a.validate_seed {
        Some(s) if s == a.workload.seed => bail!(
            "--validate-seed {s}: the same as --seed; the validation workload must be independent"
        ),
        Some(s) => s,
        None if a.workload.seed == DEFAULT_VALIDATE_SEED => DEFAULT_VALIDATE_SEED + 1,
        None => DEFAULT_VALIDATE_SEED,
    };
    let validate_spans = a
        .validate_spans
        .unwrap_or((a.workload.spans * VALIDATE_SPANS_FACTOR).min(10_000_000));
    let validation = WorkloadArgs {
        seed: validate_seed,
        spans: validate_spans,
        ..a.workload.clone()
    };
    validation
        .validate()
        .map_err(|e| anyhow!("{}", e.to_string().replace("--spans", "--validate-spans")))?;
    if let Some(p) = &a.output {
        check_writable(p, "--output")?;
    }
    // A synthesized cost needs hardware: a base that fixes `exact` h is refused by name.
    // Without a fixed h the optimizer chooses among its default candidates for the workload's
    // angle (the quadratic's; nlerp and recurrence have no h).
    let coster = Coster::new(&a.cost);
    coster.check(&base)?;
    let h_candidates = if h_fixed {
        vec![base.h.clone()]
    } else {
        Vec::new()
    };
    let req = Request {
        h_candidates,
        base,
        guard_w: a.design.guard_w,
        guard_d: a.design.guard_d,
        pinned,
        keep_base: a.design.config.is_some() || a.design.frac.is_some(),
        free: a.free.as_deref().map(parse_regs).transpose()?,
        target,
        cost: a.cost.cost,
        synth: a.cost.synth.clone(),
    };
    Ok((req, a.workload.clone(), validation))
}

pub fn run(a: OptimizeArgs) -> anyhow::Result<()> {
    let (req, search, validation) = plan(&a)?;
    let pool = a.pool.pool()?;
    let outcome = pool.install(|| -> anyhow::Result<Outcome> {
        let search_p = Prepared::new(search.build()?.as_ref());
        let validation = Prepared::new(
            validation_workload(&search, &search_p, validation)
                .build()?
                .as_ref(),
        );
        let search = search_p;
        let progress = Progress::new(1, "optimize", a.quiet);
        let on_step = |s: crate::optimize::StepInfo| {
            progress.set_length(s.start_bits);
            progress.set_message(format!(
                "optimize: step {}, {} points, {} bits; frac bits removed",
                s.steps, s.evaluated, s.cost
            ));
            progress.set(s.removed_bits);
        };
        let r = optimize(&req, &search, &validation, &on_step);
        progress.finish();
        r
    })?;
    let toml = outcome.config.to_toml_string();
    let text = summary_text(&outcome.summary);
    let bytes = match a.format {
        OutputFormat::Table => {
            let mut b = render(OutputFormat::Table, &table_rows(&outcome.registers))?;
            b.extend_from_slice(text.as_bytes());
            if a.output.is_none() {
                b.extend_from_slice(
                    format!("\ndesign point (save it and load with --config):\n{toml}").as_bytes(),
                );
            }
            b
        }
        OutputFormat::Csv => render(OutputFormat::Csv, &outcome.registers)?,
        OutputFormat::Json => {
            let doc = serde_json::json!({
                "summary": outcome.summary,
                "registers": outcome.registers,
                "config": toml,
            });
            let mut b = serde_json::to_vec_pretty(&doc)?;
            b.push(b'\n');
            b
        }
    };
    if let Some(p) = &a.output {
        let file = format!(
            "# spanshade optimize: {}; cost {} {} (uniform --frac {}: {}).\n# Load with --config FILE.toml.\n\n{toml}",
            outcome.summary.target,
            outcome.summary.cost,
            outcome.summary.cost_model,
            outcome.summary.uniform_frac,
            outcome.summary.uniform_cost
        );
        write_file(p, "--output", file.as_bytes())?;
    }
    print(&bytes)?;
    if a.format == OutputFormat::Csv {
        note_raw(&text);
    }
    Ok(())
}

/// The register rows as the terminal shows them (empty cells as `-`).
#[derive(serde::Serialize)]
struct TableRow<'a> {
    register: &'a str,
    free: &'a str,
    format: &'a str,
    uniform: &'a str,
    bits_saved: i64,
    restored_error: String,
    error_share_pct: String,
}

fn table_rows(rows: &[RegisterRow]) -> Vec<TableRow<'_>> {
    let opt = |x: Option<f64>| x.map_or("-".to_string(), human_f64);
    rows.iter()
        .map(|r| TableRow {
            register: &r.register,
            free: if r.free { "yes" } else { "fixed" },
            format: &r.format,
            uniform: &r.uniform_format,
            bits_saved: r.bits_saved,
            restored_error: opt(r.restored_error),
            error_share_pct: opt(r.error_share_pct),
        })
        .collect()
}

fn summary_text(s: &Summary) -> String {
    let h = human_f64;
    let mut t = String::new();
    let choices = match (&s.h, &s.iter, &s.rsqrt) {
        (Some(h), Some(i), _) => format!("{}, h {h}, {i}", s.method),
        (_, _, Some(u)) => format!("{}, rsqrt {u}", s.method),
        _ => s.method.clone(),
    };
    t += &format!(
        "\ntarget: {} ({choices}, {}, {}; cost model {})\n",
        s.target, s.rounding, s.overflow, s.cost_model
    );
    t += &format!(
        "cost: {} {u}, {}% below the cheapest uniform design (--frac {}: {} {u}); search started at --frac {} ({} {u} with integer bits from ranges)\n",
        s.cost,
        h(s.saving_pct),
        s.uniform_frac,
        s.uniform_cost,
        s.floor_frac,
        s.start_cost,
        u = s.cost_model
    );
    t += &format!(
        "max error: search {} levels ({} deg), validation {} levels ({} deg); analytic bound {}; error floor (float algorithm) {}\n",
        h(s.search_max_lsb8),
        h(s.search_max_ang_deg),
        h(s.validation_max_lsb8),
        h(s.validation_max_ang_deg),
        s.bound_lsb8.map_or("not finite".to_string(), |b| format!("{} levels", h(b))),
        h(s.floor_error)
    );
    t += &format!(
        "search: {} steps, {} design points measured; look-ahead exchanges: {}; validation repairs: {}\n",
        s.steps,
        s.evaluated,
        if s.exchanges.is_empty() { "none" } else { &s.exchanges },
        if s.repairs.is_empty() { "none" } else { &s.repairs }
    );
    t += &format!(
        "integer bits: from the range analysis of the analytic bound (never moved by the search)\nsearch workload: {}\nvalidation workload: {}\n",
        s.search_workload, s.validation_workload
    );
    t
}
