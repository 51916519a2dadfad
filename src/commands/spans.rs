//! `spanshade spans`: the spans a mesh gives the unit — count, length and angle histograms.

use crate::mesh::histogram;
use crate::output::stdout::{note, note_raw};
use crate::output::{render, OutputFormat};
use crate::workload::args::DEFAULT_MAX_LEN;
use crate::workload::mesh::{MeshArgs, Scene};
use anyhow::bail;
use rtl_model::config::MAX_LEN_LIMIT;

#[derive(clap::Args, Debug)]
pub struct SpansArgs {
    #[command(flatten)]
    pub mesh: MeshArgs,
    /// Longest span the unit takes: longer rows are split (2 to the unit's limit).
    #[arg(long, default_value_t = DEFAULT_MAX_LEN)]
    pub max_len: u32,
    /// Output: tables, CSV or JSON (one row per histogram bin, the histogram named).
    #[arg(long, value_enum, default_value_t)]
    pub format: OutputFormat,
}

pub fn run(a: SpansArgs) -> anyhow::Result<()> {
    if a.max_len < 2 || a.max_len > MAX_LEN_LIMIT {
        bail!("--max-len {}: must be 2 to {MAX_LEN_LIMIT}", a.max_len);
    }
    let scene = Scene::load(&a.mesh.mesh, "--mesh", &a.mesh.view)?;
    let raster = scene.rasterize(a.max_len);
    for n in Scene::raster_notes(&raster) {
        note(&n);
    }
    let (lengths, angles) = (
        histogram::lengths(&raster.spans),
        histogram::angles(&raster.spans),
    );
    let st = &raster.stats;
    let pixels: u64 = raster.spans.iter().map(|s| s.len as u64).sum();
    let summary = format!(
        "{}\n{} triangles: {} back-facing, {} behind the camera, {} cover no pixel centre; {} rows split at --max-len {}, {} spans dropped (end normals cancel)\n{} spans, {} pixels, mean length {:.2}\n",
        scene.describe(),
        st.triangles,
        st.back_facing,
        st.behind_near,
        st.no_pixels,
        st.split_rows,
        a.max_len,
        st.zero_normal,
        raster.spans.len(),
        pixels,
        if raster.spans.is_empty() { 0.0 } else { pixels as f64 / raster.spans.len() as f64 },
    );
    match a.format {
        OutputFormat::Table => {
            let mut out = summary.into_bytes();
            out.extend_from_slice(b"\n");
            out.extend(render(OutputFormat::Table, &lengths)?);
            out.extend_from_slice(b"\n");
            out.extend(render(OutputFormat::Table, &angles)?);
            super::print_bytes(&out)
        }
        OutputFormat::Csv => {
            note_raw(&summary);
            let all: Vec<_> = lengths.into_iter().chain(angles).collect();
            super::print_bytes(&render(OutputFormat::Csv, &all)?)
        }
        OutputFormat::Json => {
            let doc = serde_json::json!({
                "mesh": scene.spec.to_string(),
                "triangles": st.triangles,
                "back_facing": st.back_facing,
                "behind_near": st.behind_near,
                "no_pixels": st.no_pixels,
                "split_rows": st.split_rows,
                "zero_normal": st.zero_normal,
                "spans": raster.spans.len(),
                "pixels": pixels,
                "length": lengths,
                "angle_deg": angles,
            });
            let mut bytes = serde_json::to_vec_pretty(&doc)?;
            bytes.push(b'\n');
            super::print_bytes(&bytes)
        }
    }
}
