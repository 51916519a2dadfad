//! `spanshade sweep`: word-width exploration against slerp.

use crate::design::load_config;
use crate::output::file::{check_writable, Incremental};
use crate::output::stdout::{note, note_raw};
use crate::output::{render, OutputFormat};
use crate::progress::Progress;
use crate::sweep::answer::answer;
use crate::sweep::axes::{parse_int_list, parse_name_list, Axes, Vary};
use crate::sweep::row::{rows, PointResult, SweepRow, TableRow, Target};
use crate::sweep::{plot, run_sweep};
use crate::workload::args::WorkloadArgs;
use crate::workload::Prepared;
use anyhow::{anyhow, bail};
use rtl_model::config::{DatapathConfig, HMethod};
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// The embedded default sweep (when no axis flag is given): every register at F = 6 ..= 22
/// fraction bits with automatic guards, for each h method, against one 8-bit display level.
pub const DEFAULT_FRAC: &str = "6..=22";
pub const DEFAULT_H: &str = "exact,cheb2,cheb3";
pub const DEFAULT_TARGET_LSB8: f64 = 1.0;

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
    /// Axis: h methods, a comma list (exact, cheb2, cheb3; poly:c0,c1,.. lists separate with ;).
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
    /// Target: max error in 8-bit display levels (255·max err_vec); marks and names the cheapest.
    #[arg(
        long,
        value_name = "X",
        allow_negative_numbers = true,
        conflicts_with = "target_ang_deg"
    )]
    pub target_lsb8: Option<f64>,
    /// Target: max angle to slerp in degrees.
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub target_ang_deg: Option<f64>,
    /// Output: a table, CSV (one row per design point) or JSON (the same fields).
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
    /// Worker threads [default: all cores]. Results are identical at any count.
    #[arg(short = 'j', long, value_name = "N")]
    pub jobs: Option<usize>,
    /// No progress bar.
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

/// The sweep these flags describe, validated before any work.
pub struct SweepPlan {
    pub points: Vec<crate::sweep::axes::Point>,
    pub target: Option<Target>,
    pub is_default: bool,
}

impl SweepArgs {
    pub fn plan(&self) -> anyhow::Result<SweepPlan> {
        self.workload.validate()?;
        let mut base = match &self.config {
            Some(p) => load_config(p)?,
            None => DatapathConfig::default(),
        };
        base.max_len = self.workload.max_len;
        let no_axes = self.frac.is_none()
            && self.guard_w.is_none()
            && self.guard_d.is_none()
            && self.vary.is_empty()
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
        let target = match (self.target_lsb8, self.target_ang_deg) {
            (Some(x), _) => Some(Target::Lsb8(positive("--target-lsb8", x)?)),
            (_, Some(x)) => Some(Target::AngDeg(positive("--target-ang-deg", x)?)),
            _ if is_default => Some(Target::Lsb8(DEFAULT_TARGET_LSB8)),
            _ => None,
        };
        if let Some(j) = self.jobs {
            if j == 0 {
                bail!("-j 0: at least one worker thread");
            }
        }
        if let Some(p) = &self.output {
            check_writable(p, "--output")?;
        }
        if let Some(p) = &self.plot {
            plot::plot_kind(p)?;
            check_writable(p, "--plot")?;
        }
        let points = axes.points(&base, &self.fmt)?;
        Ok(SweepPlan {
            points,
            target,
            is_default,
        })
    }
}

fn positive(flag: &str, x: f64) -> anyhow::Result<f64> {
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(anyhow!("{flag} {x}: must be a positive number"))
    }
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

pub fn run(a: SweepArgs) -> anyhow::Result<()> {
    let plan = a.plan()?;
    let pool = {
        let mut b = rayon::ThreadPoolBuilder::new();
        if let Some(j) = a.jobs {
            b = b.num_threads(j);
        }
        b.build()?
    };
    pool.install(|| execute(&a, &plan))
}

fn execute(a: &SweepArgs, plan: &SweepPlan) -> anyhow::Result<()> {
    let workload = a.workload.build()?;
    let prepared = Prepared::new(workload.as_ref());
    if plan.is_default && !a.quiet {
        note(&format!(
            "spanshade sweep: the embedded default (--frac {DEFAULT_FRAC} --h {DEFAULT_H} --target-lsb8 {DEFAULT_TARGET_LSB8}); {} design points",
            plan.points.len()
        ));
    }
    let progress = Progress::new(plan.points.len() as u64, "sweep", a.quiet);
    let output = a
        .output
        .as_deref()
        .map(|p| Incremental::new(p, "--output"))
        .transpose()?;
    let last_write = Mutex::new(Instant::now());
    let write_error: Mutex<Option<anyhow::Error>> = Mutex::new(None);
    let on_result = |so_far: &[PointResult]| {
        progress.set(so_far.len() as u64);
        let Some(out) = output.as_ref().filter(|o| o.partial().is_some()) else {
            return;
        };
        let mut last = last_write.lock().expect("lock");
        if last.elapsed() < Duration::from_millis(250) {
            return;
        }
        *last = Instant::now();
        let r = rows(so_far, plan.target);
        let text = render_rows(a.format, &r, "").and_then(|b| Ok(out.update(&b)?));
        if let Err(e) = text {
            *write_error.lock().expect("lock") = Some(e);
        }
    };
    let results = run_sweep(&plan.points, &prepared, &on_result)?;
    progress.finish();
    if let Some(e) = write_error.into_inner().expect("lock") {
        return Err(e);
    }
    let rows = rows(&results, plan.target);
    let ans = answer(&rows, plan.target, &prepared.description);
    let bytes = render_rows(a.format, &rows, &ans)?;
    match output {
        Some(out) => {
            out.finish(&bytes)?;
            if !a.quiet {
                note_raw(&ans);
            }
        }
        None => super::print_bytes(&bytes)?,
    }
    if a.format != OutputFormat::Table && a.output.is_none() && !a.quiet {
        note_raw(&ans);
    }
    if let Some(p) = &a.plot {
        let t = plan.target.and_then(|t| match t {
            Target::Lsb8(x) => Some(x / 255.0),
            Target::AngDeg(_) => None,
        });
        plot::plot(p, &rows, t)?;
    }
    Ok(())
}
