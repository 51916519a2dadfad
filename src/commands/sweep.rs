//! `spanshade sweep`: word-width exploration against slerp.

use crate::cost::{CostArgs, CostModel, Coster};
use crate::design::load_config;
use crate::output::file::{check_writable, Incremental};
use crate::output::stdout::{note, note_raw, stream};
use crate::output::{render, render_to, OutputFormat};
use crate::progress::Progress;
use crate::search_args::{PoolArgs, TargetArgs, DEFAULT_TARGET_LSB8};
use crate::sweep::answer::answer;
use crate::sweep::axes::{
    first_repeat, parse_int_list, parse_name_list, parse_rsqrt_list, Axes, Vary,
};
use crate::sweep::row::{mark_pareto, row, SweepRow, TableRow, Target};
use crate::sweep::shard::{self, ShardHeader, ShardSpec, SweepDefinition};
use crate::sweep::{engine, plot, EngineOptions};
use crate::workload::args::WorkloadArgs;
use anyhow::{anyhow, bail};
use rtl_model::config::{DatapathConfig, HMethod, Method};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The embedded default sweep (when no axis flag is given): every register at F = 6 ..= 22
/// fraction bits with automatic guards, for each h method, against one 8-bit display level.
pub const DEFAULT_FRAC: &str = "6..=22";
pub const DEFAULT_H: &str = "exact,cheb2,cheb3";

#[derive(clap::Args, Debug, Clone)]
pub struct SweepArgs {
    #[command(flatten)]
    pub workload: WorkloadArgs,
    /// Base design point from a TOML file (its max_len is replaced by --max-len).
    #[arg(long, value_name = "FILE.toml")]
    pub config: Option<PathBuf>,
    /// Base register formats, REG=FMT (repeatable), applied after --frac.
    #[arg(long = "fmt", value_name = "REG=FMT")]
    pub fmt: Vec<String>,
    /// Axis: every register gets F fraction bits (W, D, N with guard bits), F over A..=B.
    #[arg(long, value_name = "RANGE")]
    pub frac: Option<String>,
    /// Axis (with --frac): guard bits of W and N over a range [default: ceil(log2(max-len - 1))].
    #[arg(long, value_name = "RANGE")]
    pub guard_w: Option<String>,
    /// Axis (with --frac): guard bits of D over a range [default: twice the W guard].
    #[arg(long, value_name = "RANGE")]
    pub guard_d: Option<String>,
    /// Axis: one register's width or fraction bits, REG.width=A..=B or REG.frac=A..=B (repeatable).
    #[arg(long, value_name = "REG.FIELD=RANGE")]
    pub vary: Vec<String>,
    /// Axis: datapath methods, a comma list (quadratic, nlerp, recurrence); --h and --iter
    /// apply to the quadratic's points.
    #[arg(long, value_name = "LIST")]
    pub method: Option<String>,
    /// Axis: the rsqrt unit of nlerp and recurrence points, S,I pairs (6,1,8,2 or 6,1;8,2)
    /// [default: 6,2]; the quadratic's points are listed once.
    #[arg(long, value_name = "LIST")]
    pub rsqrt: Option<String>,
    /// Axis: h methods, a comma list (exact, cheb2, cheb3, rsqrt:S,I; poly:c0,c1,.. lists
    /// separate with ;).
    #[arg(long = "h", value_name = "LIST")]
    pub h: Option<String>,
    /// Axis: iteration methods, a comma list (fdiff, horner).
    #[arg(long, value_name = "LIST")]
    pub iter: Option<String>,
    /// Axis: rounding modes, a comma list (trunc, nearest, even).
    #[arg(long, value_name = "LIST")]
    pub rounding: Option<String>,
    /// Axis: overflow modes, a comma list (wrap, sat).
    #[arg(long, value_name = "LIST")]
    pub overflow: Option<String>,
    #[command(flatten)]
    pub target: TargetArgs,
    #[command(flatten)]
    pub cost: CostArgs,
    /// Output: a table, CSV (one row per design point) or JSON (the same fields). max, mean and
    /// rms errors are exact; p999_err_vec comes from a log histogram: an upper bound on the
    /// exact nearest-rank p99.9, at most 0.79% (2^-7) above it.
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
    /// Write the output to FILE instead of stdout. While the sweep runs, the results so far are
    /// re-written to FILE.partial; FILE itself appears (atomically, replacing any old one) only
    /// when the sweep has finished. A device or FIFO is written once, at the end.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Draw max error against cost to FILE.svg or FILE.png.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// With --plot: grey reference lines at these 8-bit levels, a comma list (e.g. 1,0.5,0.25),
    /// each above 0 and at most 255.
    #[arg(long, value_name = "LIST", requires = "plot", value_delimiter = ',', value_parser = plot_level)]
    pub plot_levels: Vec<f64>,
    #[command(flatten)]
    pub pool: PoolArgs,
    /// No progress bar and no notes; the answer (the cheapest point, the Pareto front and,
    /// under --cost gates|lut, how well bits predicts it) is still printed.
    #[arg(long, short = 'q')]
    pub quiet: bool,
    /// Evaluate only the K-th of N deterministic slices of the design points (1 <= K <= N), for
    /// a job array: combine the N outputs (csv or json) with `spanshade merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Spans per chunk of the streamed workload (rounded up to a multiple of 32; results do not
    /// depend on it).
    #[arg(long, value_name = "N", hide = true)]
    pub chunk_spans: Option<usize>,
    /// Design points per pass over the workload (results do not depend on it).
    #[arg(long, value_name = "N", hide = true)]
    pub block_points: Option<usize>,
    /// Keep a workload of at most this many pixels in memory between blocks (results do not
    /// depend on it).
    #[arg(long, value_name = "N", hide = true)]
    pub cache_pixels: Option<usize>,
}

/// The sweep these flags describe, validated before any work.
pub struct SweepPlan {
    /// The design points to evaluate (this shard's, with --shard).
    pub points: Vec<crate::sweep::axes::Point>,
    pub target: Option<Target>,
    pub is_default: bool,
    /// With --shard: the record its output carries.
    pub shard: Option<ShardHeader>,
}

impl SweepArgs {
    pub fn plan(&self) -> anyhow::Result<SweepPlan> {
        self.workload.validate()?;
        crate::design::check_fmt_repeats(&self.fmt)?;
        let mut base = match &self.config {
            Some(p) => load_config(p)?,
            None => DatapathConfig::default(),
        };
        base.max_len = self.workload.max_len;
        // the unit is sized for the workload: its step dt too (an explicit --fmt dt= wins)
        base.formats
            .fit_minimums(base.max_len)
            .map_err(|e| anyhow!("--max-len {}: {e}", base.max_len))?;
        let no_axes = self.frac.is_none()
            && self.guard_w.is_none()
            && self.guard_d.is_none()
            && self.vary.is_empty()
            && self.method.is_none()
            && self.rsqrt.is_none()
            && self.h.is_none()
            && self.iter.is_none()
            && self.rounding.is_none()
            && self.overflow.is_none();
        let is_default = no_axes && self.config.is_none() && self.fmt.is_empty();
        let mut axes = Axes::default();
        let frac = self
            .frac
            .clone()
            .or_else(|| is_default.then(|| DEFAULT_FRAC.to_string()));
        let h = self
            .h
            .clone()
            .or_else(|| is_default.then(|| DEFAULT_H.to_string()));
        if let Some(f) = &frac {
            axes.frac = parse_int_list("--frac", f)?;
        }
        if let Some(g) = &self.guard_w {
            axes.guard_w = parse_int_list("--guard-w", g)?;
        }
        if let Some(g) = &self.guard_d {
            axes.guard_d = parse_int_list("--guard-d", g)?;
        }
        if (self.guard_w.is_some() || self.guard_d.is_some()) && frac.is_none() {
            bail!("--guard-w and --guard-d are axes of the --frac shorthand: give --frac too");
        }
        axes.vary = self
            .vary
            .iter()
            .map(|v| Vary::parse(v))
            .collect::<anyhow::Result<_>>()?;
        let keys: Vec<(String, &str)> = axes
            .vary
            .iter()
            .map(|v| (v.reg.name().to_string(), v.field.name()))
            .collect();
        if let Some((reg, field)) = first_repeat(&keys) {
            bail!("--vary {reg}.{field} is given twice: give one range per register field");
        }
        if let Some(m) = &self.method {
            axes.method = parse_name_list("--method", m)?;
        }
        if let Some(r) = &self.rsqrt {
            axes.rsqrt = parse_rsqrt_list("--rsqrt", r)?;
        }
        if let Some(h) = &h {
            axes.h = parse_name_list::<HMethod>("--h", h)?;
        }
        if let Some(i) = &self.iter {
            axes.iter = parse_name_list("--iter", i)?;
        }
        if let Some(r) = &self.rounding {
            axes.rounding = parse_name_list("--rounding", r)?;
        }
        if let Some(o) = &self.overflow {
            axes.overflow = parse_name_list("--overflow", o)?;
        }
        let target = match self.target.target()? {
            None if is_default => Some(Target::Lsb8(DEFAULT_TARGET_LSB8)),
            t => t,
        };
        if let Some(p) = &self.output {
            check_writable(p, "--output")?;
        }
        if let Some(p) = &self.plot {
            plot::plot_kind(p)?;
            check_writable(p, "--plot")?;
        }
        let shard = self.shard.as_deref().map(ShardSpec::parse).transpose()?;
        if shard.is_some() && self.cost.cost != CostModel::Bits {
            bail!("--shard: only with --cost bits (a merged output has no synthesized costs)");
        }
        if shard.is_some() && self.format == OutputFormat::Table {
            bail!("--shard: give --format csv or --format json (what `spanshade merge` reads)");
        }
        let mut points = axes.points(&base, &self.fmt)?;
        crate::sweep::applies::check(
            &points,
            self.h.as_deref(),
            self.iter.as_deref(),
            &self.vary,
            &self.fmt,
        )?;
        if self.rsqrt.is_some() && points.iter().all(|p| p.cfg.method == Method::Quadratic) {
            bail!(
                "--rsqrt: the rsqrt unit is nlerp's and the recurrence's, and the sweep has no \
                 such point (add --method nlerp,recurrence; the quadratic's unit is --h rsqrt:S,I)"
            );
        }
        let coster = Coster::new(&self.cost);
        for p in &points {
            coster.check(&p.cfg)?;
        }
        let shard = shard.map(|spec| {
            let mut flags: Vec<String> = self.fmt.iter().map(|f| format!("--fmt {f}")).collect();
            let mut flag = |name: &str, v: &Option<String>| {
                if let Some(v) = v {
                    flags.push(format!("--{name} {v}"));
                }
            };
            flag("frac", &frac);
            flag("guard-w", &self.guard_w);
            flag("guard-d", &self.guard_d);
            for v in &self.vary {
                flag("vary", &Some(v.clone()));
            }
            flag("method", &self.method);
            flag("rsqrt", &self.rsqrt);
            flag("h", &h);
            flag("iter", &self.iter);
            flag("rounding", &self.rounding);
            flag("overflow", &self.overflow);
            let w = &self.workload;
            let definition = SweepDefinition {
                spanshade: env!("CARGO_PKG_VERSION").into(),
                workload: w.build().map(|w| w.describe()).unwrap_or_default(),
                workload_flags: vec![
                    format!("--workload {:?}", w.workload),
                    format!("--seed {}", w.seed),
                    format!("--spans {}", w.spans),
                    format!("--max-angle {}", w.max_angle),
                    format!("--max-len {}", w.max_len),
                ],
                base: base.to_toml_string(),
                axes: flags,
                target: target.map(|t| match t {
                    Target::Lsb8(x) => format!("--target-lsb8 {x}"),
                    Target::AngDeg(x) => format!("--target-ang-deg {x}"),
                }),
                format: format!("{:?}", self.format).to_lowercase(),
                points: points.len(),
            };
            points.retain(|p| spec.holds(p.index));
            ShardHeader::new(spec, definition)
        });
        Ok(SweepPlan {
            points,
            target,
            is_default,
            shard,
        })
    }
}

/// Under `--cost gates|lut`: every design point synthesized (in parallel, or from the cache),
/// by point index, before the sweep measures any.
fn synthesize(
    a: &SweepArgs,
    plan: &SweepPlan,
) -> anyhow::Result<Option<(CostModel, std::collections::HashMap<usize, u64>)>> {
    use rayon::prelude::*;
    if a.cost.cost == CostModel::Bits {
        return Ok(None);
    }
    let coster = Coster::new(&a.cost);
    if !a.quiet {
        note(&format!(
            "--cost {}: synthesizing {} design points with Yosys (cached in {})",
            a.cost.cost.name(),
            plan.points.len(),
            a.cost.synth.cache_dir()?.display()
        ));
    }
    let costs = plan
        .points
        .par_iter()
        .map(|p| Ok((p.index, coster.cost(&p.cfg)?)))
        .collect::<anyhow::Result<_>>()?;
    Ok(Some((a.cost.cost, costs)))
}

/// Under `--cost gates|lut`, the cheapest design point meeting the target, cell counts per
/// stage (from the synthesis cache: it was synthesized before the sweep measured).
fn cheapest_by_stage(a: &SweepArgs, plan: &SweepPlan, rows: &[SweepRow]) -> anyhow::Result<String> {
    let (Some(flow), Some(_)) = (a.cost.cost.flow(), plan.target) else {
        return Ok(String::new());
    };
    let pts: Vec<(u64, f64)> = rows.iter().map(|r| (r.cost(), r.max_err_vec)).collect();
    let meets: Vec<bool> = rows.iter().map(|r| r.meets_target == Some(true)).collect();
    let Some(i) = crate::sweep::pareto::cheapest(&pts, &meets) else {
        return Ok(String::new());
    };
    let Some(point) = plan
        .points
        .iter()
        .find(|p| format!("dp{:03}", p.index) == rows[i].config)
    else {
        return Ok(String::new());
    };
    let cfg = &point.cfg;
    let area = crate::area::area(cfg, flow, &a.cost.synth)?;
    Ok(crate::area::report::stage_line(
        &format!("cheapest meeting the target ({})", rows[i].config),
        &area,
    ))
}

/// The whole output in `format`, with the answer lines under a table.
pub fn render_rows(
    format: OutputFormat,
    rows: &[SweepRow],
    answer: &str,
) -> anyhow::Result<Vec<u8>> {
    match format {
        OutputFormat::Table => {
            let compact: Vec<TableRow<'_>> = rows.iter().map(TableRow::from).collect();
            let mut out = render(OutputFormat::Table, &compact)?;
            out.extend_from_slice(answer.as_bytes());
            Ok(out)
        }
        f => render(f, rows),
    }
}

/// [`render_rows`] streamed into `w` (CSV and JSON row by row; a table is rendered whole).
fn write_rows(
    format: OutputFormat,
    rows: &[SweepRow],
    answer: &str,
    w: &mut dyn Write,
) -> anyhow::Result<()> {
    match format {
        OutputFormat::Table => Ok(w.write_all(&render_rows(format, rows, answer)?)?),
        f => render_to(f, rows, w),
    }
}

pub fn run(a: SweepArgs) -> anyhow::Result<()> {
    let plan = a.plan()?;
    let pool = a.pool.pool()?;
    pool.install(|| execute(&a, &plan))
}

fn execute(a: &SweepArgs, plan: &SweepPlan) -> anyhow::Result<()> {
    let workload = a.workload.build()?;
    if plan.is_default && !a.quiet {
        note(&format!(
            "spanshade sweep: the embedded default (--frac {DEFAULT_FRAC} --h {DEFAULT_H} --target-lsb8 {DEFAULT_TARGET_LSB8}); {} design points",
            plan.points.len()
        ));
    }
    let opts = EngineOptions {
        chunk_spans: a.chunk_spans.unwrap_or(engine::DEFAULT_CHUNK_SPANS),
        block_points: a.block_points,
        cache_pixels: a.cache_pixels.unwrap_or(engine::CACHE_PIXELS),
    };
    // Progress in design-point·spans where the workload knows its size, else in points.
    let span_count = workload.span_count();
    let total = plan.points.len() as u64 * span_count.unwrap_or(1);
    let progress = Progress::new(total, "sweep", a.quiet);
    let on_progress = |done: u64| {
        if span_count.is_some() {
            progress.set(done)
        }
    };
    // A block's results become rows as soon as it is done (the results, with their
    // accumulators and design points, are dropped): what is kept per design point is its row.
    let synth = synthesize(a, plan)?;
    let mut rows: Vec<SweepRow> = Vec::with_capacity(plan.points.len());
    let mut partial = PartialOutput::new(a.output.as_deref(), a.format, plan)?;
    engine::run(
        &plan.points,
        workload.as_ref(),
        opts,
        &on_progress,
        &mut |mut block| {
            if let Some((model, costs)) = &synth {
                for r in &mut block {
                    r.synth = Some((*model, costs[&r.point.index]));
                }
            }
            rows.extend(block.iter().map(|r| row(r, plan.target)));
            if span_count.is_none() {
                progress.set(rows.len() as u64);
            }
            partial.update(&mut rows)
        },
    )?;
    progress.finish();
    mark_pareto(&mut rows);
    let rows = rows;
    let ans = match &plan.shard {
        Some(h) => format!(
            "\nshard {}/{}: {} of {} design points; combine all {} with `spanshade merge`\n",
            h.shard, h.of, h.rows, h.definition.points, h.of
        ),
        None => {
            let mut ans = answer(&rows, plan.target, &workload.describe());
            if let Some((model, _)) = &synth {
                let labels: Vec<String> = rows
                    .iter()
                    .map(|r| format!("{} ({})", r.config, r.label))
                    .collect();
                let bits: Vec<u64> = rows.iter().map(|r| r.cost_bits).collect();
                let syn: Vec<u64> = rows.iter().map(|r| r.cost()).collect();
                ans += &crate::area::compare::report(model.name(), &labels, &bits, &syn, 5);
                ans += &cheapest_by_stage(a, plan, &rows)?;
            }
            ans
        }
    };
    // CSV and JSON are streamed from the rows, never held whole beside them.
    let write = |w: &mut dyn Write| -> anyhow::Result<()> {
        match &plan.shard {
            Some(h) => Ok(w.write_all(&shard_bytes(a.format, h, &rows)?)?),
            None => write_rows(a.format, &rows, &ans, w),
        }
    };
    match partial.out {
        Some(out) => {
            out.finish_with(|w| write(w))?;
            note_raw(&ans);
        }
        None => stream(write)?,
    }
    // The answer (and --cost's bits-vs-synthesis report) is a result, not a note: --quiet
    // keeps it (with CSV or JSON on stdout it goes to stderr, beside the data).
    if a.format != OutputFormat::Table && a.output.is_none() {
        note_raw(&ans);
    }
    if let Some(p) = &a.plot {
        plot::plot(p, &rows, plan.target, &a.plot_levels)?;
    }
    Ok(())
}

/// The output file while the sweep runs (`FILE.partial`, see `output::file::Incremental`):
/// rewritten whole with the rows so far, but only when the last rewrite is ten times its own
/// cost in the past, so that rewriting costs at most a tenth of the run however many rows there
/// are. A shard's partial file has no end line, so that `merge` refuses it.
struct PartialOutput<'a> {
    out: Option<Incremental>,
    format: OutputFormat,
    plan: &'a SweepPlan,
    last: Instant,
    wait: Duration,
}

impl<'a> PartialOutput<'a> {
    fn new(path: Option<&Path>, format: OutputFormat, plan: &'a SweepPlan) -> anyhow::Result<Self> {
        Ok(PartialOutput {
            out: path.map(|p| Incremental::new(p, "--output")).transpose()?,
            format,
            plan,
            last: Instant::now(),
            wait: Duration::from_millis(250),
        })
    }

    /// `so_far`'s Pareto marks are those among the rows so far after this (the final ones are
    /// set when every row is in).
    fn update(&mut self, so_far: &mut [SweepRow]) -> anyhow::Result<()> {
        let Some(out) = self.out.as_ref().filter(|o| o.partial().is_some()) else {
            return Ok(());
        };
        if self.last.elapsed() < self.wait {
            return Ok(());
        }
        let start = Instant::now();
        mark_pareto(so_far);
        match &self.plan.shard {
            Some(h) => {
                let mut bytes = shard_bytes(self.format, h, so_far)?;
                if self.format == OutputFormat::Csv {
                    bytes.truncate(bytes.len() - shard::csv_trailer(h).len());
                }
                out.update(&bytes)?;
            }
            None => out.update_with(|w| write_rows(self.format, so_far, "", w))?,
        }
        self.last = Instant::now();
        self.wait = Duration::from_millis(250).max(10 * start.elapsed());
        Ok(())
    }
}

/// A shard's output: its rows as the one-machine output has them, wrapped with its record.
fn shard_bytes(
    format: OutputFormat,
    h: &ShardHeader,
    rows: &[SweepRow],
) -> anyhow::Result<Vec<u8>> {
    let body = render_rows(format, rows, "")?;
    shard::wrap(h, &h.definition.format, &body)
}

/// One `--plot-levels` value: a level in (0, 255].
fn plot_level(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(x) if x > 0.0 && x <= 255.0 => Ok(x),
        _ => Err(format!(
            "`{s}` is not an 8-bit level above 0 and at most 255"
        )),
    }
}
