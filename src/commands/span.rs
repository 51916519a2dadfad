//! `spanshade span`: one span through the datapath, every pixel beside slerp.

use crate::design::{parse_vec3, DesignArgs};
use crate::metrics::PixelError;
use crate::output::stdout::{note, note_raw};
use crate::output::{render, OutputFormat};
use crate::reference::vec3::{dot, norm, scale};
use crate::reference::{slerp, Coefficients, V3};
use crate::workload::t_of;
use anyhow::{anyhow, bail};
use rtl_model::config::{HMethod, RegId};
use rtl_model::datapath::{SetupRegs, SpanOverflow};
use rtl_model::fixed_point::{Format, Fx};
use rtl_model::Datapath;
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct SpanArgs {
    /// Left end normal (t = 0), X,Y,Z; normalised first.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub nl: String,
    /// Right end normal (t = 1), X,Y,Z; normalised first.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub np: String,
    /// Span length in pixels, ends included (1 ..= the unit's max length).
    #[arg(long)]
    pub len: u64,
    #[command(flatten)]
    pub design: DesignArgs,
    /// Output: a table (setup registers above the pixels), CSV (one row per pixel; the setup
    /// registers go to stderr) or JSON (setup, overflows and pixels in one object).
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
}

/// A validated span: unit end normals and a length.
#[derive(Clone, Copy, Debug)]
pub struct SpanSpec {
    pub nl: V3,
    pub np: V3,
    pub len: u64,
}

/// Normalise the end normals and check the span makes sense for `h`; warnings go to stderr.
pub fn span_spec(nl: &str, np: &str, len: u64, h: &HMethod) -> anyhow::Result<SpanSpec> {
    let mut ends = [[0.0; 3]; 2];
    for (k, (flag, text)) in [("--nl", nl), ("--np", np)].into_iter().enumerate() {
        let v = parse_vec3(flag, text)?;
        let n = norm(v);
        if n == 0.0 {
            bail!("{flag} `{text}`: a zero vector has no direction");
        }
        if (n - 1.0).abs() > 1e-12 {
            note(&format!(
                "note: {flag} was not unit length (|v| = {n}); normalised"
            ));
        }
        ends[k] = scale(v, 1.0 / n);
    }
    let r = dot(ends[0], ends[1]);
    if r <= -1.0 + 1e-12 && *h == HMethod::Exact {
        bail!("--nl and --np are antiparallel: the exact midpoint h = 1/sqrt(2(1 + r)) is infinite at r = -1");
    }
    if r < 0.0 {
        note(&format!(
            "warning: the span is {:.2} degrees wide, outside the Chebyshev fit (r in [0, 1], up to 90 degrees)",
            r.clamp(-1.0, 1.0).acos().to_degrees()
        ));
    }
    Ok(SpanSpec {
        nl: ends[0],
        np: ends[1],
        len,
    })
}

#[derive(Serialize, Debug, Clone)]
pub struct PixelRow {
    pub i: u64,
    pub t: f64,
    pub n_x: f64,
    pub n_y: f64,
    pub n_z: f64,
    pub raw_x: String,
    pub raw_y: String,
    pub raw_z: String,
    pub ref_x: f64,
    pub ref_y: f64,
    pub ref_z: f64,
    pub err_vec: f64,
    pub err_ang_deg: f64,
    pub err_len: f64,
}

#[derive(Serialize, Debug, Clone)]
pub struct RegRow {
    pub register: String,
    pub format: String,
    pub hex: String,
    pub value: f64,
}

#[derive(Serialize, Debug, Clone)]
pub struct OverflowRow {
    pub register: String,
    pub count: u32,
    pub first_cycle: u32,
}

/// The result of one span, ready to print.
pub struct SpanReport {
    pub setup: Vec<RegRow>,
    pub overflows: Vec<OverflowRow>,
    pub pixels: Vec<PixelRow>,
    pub max_err_vec: f64,
    pub floor_max_err_vec: f64,
}

pub fn hex(fmt: Format, raw: i128) -> String {
    format!("0x{}", fmt.hex(raw))
}

fn value(fmt: Format, raw: i128) -> f64 {
    Fx::from_raw(raw, fmt).map(Fx::to_f64).unwrap_or(f64::NAN)
}

fn setup_rows(dp: &Datapath, s: &SetupRegs) -> Vec<RegRow> {
    let mut rows = Vec::new();
    let mut push = |name: String, reg: RegId, raw: i128| {
        let f = dp.format(reg);
        rows.push(RegRow {
            register: name,
            format: f.to_string(),
            hex: hex(f, raw),
            value: value(f, raw),
        });
    };
    push("r".into(), RegId::R, s.r);
    push("h".into(), RegId::H, s.h);
    push("dt".into(), RegId::Dt, s.dt);
    for (name, reg, v) in [
        ("G", RegId::G, s.g),
        ("P", RegId::P, s.p),
        ("Q", RegId::Q, s.q),
        ("W0", RegId::W, s.w0),
        ("D", RegId::D, s.d),
    ] {
        for (c, axis) in ["x", "y", "z"].iter().enumerate() {
            push(format!("{name}_{axis}"), reg, v[c]);
        }
    }
    rows
}

pub fn overflow_rows(o: &SpanOverflow) -> Vec<OverflowRow> {
    RegId::ALL
        .iter()
        .filter_map(|&r| {
            o.first_cycle(r).map(|c| OverflowRow {
                register: r.name().into(),
                count: o.count(r),
                first_cycle: c,
            })
        })
        .collect()
}

pub fn run_one(dp: &Datapath, spec: &SpanSpec) -> anyhow::Result<SpanReport> {
    let input = dp
        .span_from_f64(spec.nl, spec.np, spec.len)
        .map_err(|e| anyhow!("--len: {e}"))?;
    let setup = dp.run_setup(&input, 0);
    let mut out = Vec::new();
    let ovf = dp.run_span(&input, &mut out);
    let nf = dp.format(RegId::N);
    let coeffs = Coefficients::new(spec.nl, spec.np, &dp.config().h);
    let mut floor = Vec::new();
    coeffs.pixels(dp.config().iter, out.len(), &mut floor);
    let mut pixels = Vec::with_capacity(out.len());
    let (mut max_err, mut floor_max) = (0.0f64, 0.0f64);
    for (i, raw) in out.iter().enumerate() {
        let t = t_of(i as u32, spec.len as u32);
        let n = raw.map(|r| value(nf, r));
        let r = slerp(spec.nl, spec.np, t);
        let e = PixelError::of(n, r);
        max_err = max_err.max(e.vec);
        floor_max = floor_max.max(PixelError::of(floor[i], r).vec);
        pixels.push(PixelRow {
            i: i as u64,
            t,
            n_x: n[0],
            n_y: n[1],
            n_z: n[2],
            raw_x: hex(nf, raw[0]),
            raw_y: hex(nf, raw[1]),
            raw_z: hex(nf, raw[2]),
            ref_x: r[0],
            ref_y: r[1],
            ref_z: r[2],
            err_vec: e.vec,
            err_ang_deg: e.ang_deg,
            err_len: e.len,
        });
    }
    Ok(SpanReport {
        setup: setup_rows(dp, &setup),
        overflows: overflow_rows(&ovf),
        pixels,
        max_err_vec: max_err,
        floor_max_err_vec: floor_max,
    })
}

pub fn run(a: SpanArgs) -> anyhow::Result<()> {
    let cfg = a.design.resolve()?;
    let spec = span_spec(&a.nl, &a.np, a.len, &cfg.h)?;
    let dp = Datapath::new(cfg).map_err(|e| anyhow!("design point: {e}"))?;
    let rep = run_one(&dp, &spec)?;
    let summary = format!(
        "setup latency {} clocks; max err_vec {} (float quadratic, nothing quantized: {}); overflows: {}",
        dp.setup_latency(),
        rep.max_err_vec,
        rep.floor_max_err_vec,
        if rep.overflows.is_empty() {
            "none".to_string()
        } else {
            rep.overflows
                .iter()
                .map(|o| format!("{}={}", o.register, o.count))
                .collect::<Vec<_>>()
                .join(" ")
        }
    );
    match a.format {
        OutputFormat::Table => {
            let mut out = render(OutputFormat::Table, &rep.setup)?;
            out.extend_from_slice(b"\n");
            if !rep.overflows.is_empty() {
                out.extend(render(OutputFormat::Table, &rep.overflows)?);
                out.extend_from_slice(b"\n");
            }
            out.extend(render(OutputFormat::Table, &rep.pixels)?);
            out.extend_from_slice(format!("\n{summary}\n").as_bytes());
            super::print_bytes(&out)
        }
        OutputFormat::Csv => {
            note_raw(&String::from_utf8_lossy(&render(
                OutputFormat::Table,
                &rep.setup,
            )?));
            note(&summary);
            super::print_bytes(&render(OutputFormat::Csv, &rep.pixels)?)
        }
        OutputFormat::Json => {
            let doc = serde_json::json!({
                "design_point": dp.config(),
                "setup_latency": dp.setup_latency(),
                "setup": rep.setup,
                "overflows": rep.overflows,
                "max_err_vec": rep.max_err_vec,
                "floor_max_err_vec": rep.floor_max_err_vec,
                "pixels": rep.pixels,
            });
            let mut bytes = serde_json::to_vec_pretty(&doc)?;
            bytes.push(b'\n');
            super::print_bytes(&bytes)
        }
    }
}
