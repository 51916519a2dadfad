//! `spanshade render`: the mesh shaded from the datapath's normals and from slerp's, the error
//! heatmap, a montage of design points; the error statistics in 8-bit levels.

use crate::design::{parse_vec3, DesignArgs};
use crate::output::file::{check_writable, write_file};
use crate::output::stdout::{note, note_raw};
use crate::output::{render, OutputFormat};
use crate::render::canvas::png_bytes;
use crate::render::shade::{default_lights, DEFAULT_SPECULAR_EXP};
use crate::render::{heatmap, montage, render_frame, Frame, Light, Shader};
use crate::workload::mesh::{MeshArgs, Scene};
use anyhow::{anyhow, bail};
use clap::Parser;
use rtl_model::config::DatapathConfig;
use rtl_model::Datapath;
use serde::Serialize;
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    pub mesh: MeshArgs,
    #[command(flatten)]
    pub design: DesignArgs,
    /// Write the image shaded from the datapath's normals (PNG).
    #[arg(long, value_name = "FILE.png")]
    pub out: Option<PathBuf>,
    /// Write the reference image, shaded from slerp's normals (PNG).
    #[arg(long, value_name = "FILE.png")]
    pub reference: Option<PathBuf>,
    /// Write the heatmap of the per-pixel error in 8-bit levels, with colour bar and legend (PNG).
    #[arg(long, value_name = "FILE.png")]
    pub diff: Option<PathBuf>,
    /// Write a montage (PNG): this design point and each --point side by side, with labels and
    /// heatmaps on one scale.
    #[arg(long, value_name = "FILE.png", requires = "point")]
    pub montage: Option<PathBuf>,
    /// A further design point for --montage, as design flags (e.g. "--frac 9 --h cheb2");
    /// repeatable.
    #[arg(long, value_name = "FLAGS", allow_hyphen_values = true)]
    pub point: Vec<String>,
    /// A directional light towards X,Y,Z in camera space (x right, y up, z to the viewer), with
    /// intensity I [default 1]; repeatable [default: a key light above left, a fill light right].
    #[arg(long, value_name = "X,Y,Z[,I]", allow_hyphen_values = true)]
    pub light: Vec<String>,
    /// Blinn–Phong specular exponent (1 to 10000).
    #[arg(long, default_value_t = DEFAULT_SPECULAR_EXP)]
    pub specular_exp: f64,
    /// Output of the statistics: a table, CSV or JSON (one row per design point).
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
}

/// The statistics of one design point's frame.
#[derive(Serialize, Debug, Clone)]
pub struct RenderRow {
    pub point: String,
    pub covered_px: u64,
    pub differing_px: u64,
    pub max_levels: u8,
    pub mean_levels: f64,
    pub p999_levels: u8,
    /// The float quadratic (nothing quantized): the floor of the algorithm itself.
    pub floor_max_levels: u8,
    pub floor_mean_levels: f64,
    pub spans: u64,
    pub spans_run: u64,
    pub overflows: String,
}

#[derive(Parser)]
#[command(no_binary_name = true)]
struct PointFlags {
    #[command(flatten)]
    design: DesignArgs,
}

fn point_config(spec: &str) -> anyhow::Result<DatapathConfig> {
    let flags = PointFlags::try_parse_from(spec.split_whitespace()).map_err(|e| {
        let msg = e.to_string();
        anyhow!(
            "--point `{spec}`: {}",
            msg.lines()
                .next()
                .unwrap_or("")
                .trim_start_matches("error: ")
        )
    })?;
    flags
        .design
        .resolve()
        .map_err(|e| anyhow!("--point `{spec}`: {e:#}"))
}

fn parse_light(text: &str) -> anyhow::Result<Light> {
    let parts: Vec<&str> = text.split(',').collect();
    let (dir, intensity) = match parts.len() {
        3 => (parse_vec3("--light", text)?, 1.0),
        4 => {
            let i: f64 = parts[3].trim().parse().map_err(|_| {
                anyhow!(
                    "--light `{text}`: the intensity `{}` is not a number",
                    parts[3]
                )
            })?;
            if !(i.is_finite() && i >= 0.0) {
                bail!("--light `{text}`: the intensity must be a finite number >= 0");
            }
            (parse_vec3("--light", &parts[..3].join(","))?, i)
        }
        _ => bail!("--light `{text}`: expected X,Y,Z or X,Y,Z,I"),
    };
    if dir == [0.0; 3] {
        bail!("--light `{text}`: a zero vector has no direction");
    }
    Ok(Light::new(dir, intensity))
}

fn check_png(path: &Path, flag: &str) -> anyhow::Result<()> {
    let ok = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !ok {
        bail!("{flag} {}: the file must end in .png", path.display());
    }
    Ok(check_writable(path, flag)?)
}

fn row(point: String, f: &Frame) -> RenderRow {
    let s = &f.stats;
    let mut ovf = s.overflow.summary();
    if s.in_overflows > 0 {
        ovf = format!("{ovf} in={}", s.in_overflows).trim().to_string();
    }
    RenderRow {
        point,
        covered_px: s.covered,
        differing_px: s.differing,
        max_levels: s.max_levels,
        mean_levels: s.mean_levels,
        p999_levels: s.p999_levels,
        floor_max_levels: s.floor_max_levels,
        floor_mean_levels: s.floor_mean_levels,
        spans: s.spans,
        spans_run: s.spans_run,
        overflows: if ovf.is_empty() { "none".into() } else { ovf },
    }
}

pub fn run(a: RenderArgs) -> anyhow::Result<()> {
    let main_cfg = a.design.resolve()?;
    let main_label = if main_cfg == DatapathConfig::default() {
        "default design point"
    } else {
        "this design point"
    };
    let mut points = vec![(main_label.to_string(), main_cfg)];
    for p in &a.point {
        points.push((p.trim().to_string(), point_config(p)?));
    }
    if !a.point.is_empty() && a.montage.is_none() {
        bail!("--point: only used with --montage FILE.png");
    }
    let lights = if a.light.is_empty() {
        default_lights()
    } else {
        a.light
            .iter()
            .map(|l| parse_light(l))
            .collect::<anyhow::Result<_>>()?
    };
    if !(a.specular_exp.is_finite() && (1.0..=10000.0).contains(&a.specular_exp)) {
        bail!("--specular-exp {}: must be 1 to 10000", a.specular_exp);
    }
    for (path, flag) in [
        (&a.out, "--out"),
        (&a.reference, "--reference"),
        (&a.diff, "--diff"),
        (&a.montage, "--montage"),
    ] {
        if let Some(p) = path {
            check_png(p, flag)?;
        }
    }
    let scene = Scene::load(&a.mesh.mesh, "--mesh", &a.mesh.view)?;
    let shader = Shader::new(lights, a.specular_exp);
    let mut frames = Vec::new();
    for (label, cfg) in points {
        let dp = Datapath::new(cfg).map_err(|e| anyhow!("design point `{label}`: {e}"))?;
        let raster = scene.rasterize(dp.config().max_len);
        if frames.is_empty() {
            for n in Scene::raster_notes(&raster) {
                note(&n);
            }
        }
        let frame = render_frame(&dp, &raster, &shader)
            .map_err(|e| anyhow!("design point `{label}`: {e:#}"))?;
        frames.push((label, frame));
    }
    let (_, main) = &frames[0];
    if let Some(p) = &a.out {
        write_file(
            p,
            "--out",
            &png_bytes(main.width, main.height, &main.fixed)?,
        )?;
    }
    if let Some(p) = &a.reference {
        let bytes = png_bytes(main.width, main.height, &main.reference)?;
        write_file(p, "--reference", &bytes)?;
    }
    if let Some(p) = &a.diff {
        write_file(p, "--diff", &heatmap::heatmap(main).png()?)?;
    }
    if let Some(p) = &a.montage {
        write_file(p, "--montage", &montage::montage(&frames).png()?)?;
    }
    let rows: Vec<RenderRow> = frames.iter().map(|(l, f)| row(l.clone(), f)).collect();
    let summary = format!(
        "{}; error = the largest R, G, B difference from the slerp-shaded reference, in 8-bit levels\n",
        scene.describe()
    );
    match a.format {
        OutputFormat::Table => {
            let mut out = summary.into_bytes();
            out.extend(render(OutputFormat::Table, &rows)?);
            super::print_bytes(&out)
        }
        OutputFormat::Csv => {
            note_raw(&summary);
            super::print_bytes(&render(OutputFormat::Csv, &rows)?)
        }
        OutputFormat::Json => super::print_bytes(&render(OutputFormat::Json, &rows)?),
    }
}
