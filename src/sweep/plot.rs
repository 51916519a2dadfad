//! `--plot FILE.svg|.png`: max error against cost, log error axis, the floor as a line, the
//! Pareto front highlighted.

use super::row::SweepRow;
use anyhow::{anyhow, bail, Context};
use image::ImageEncoder;
use plotters::prelude::*;
use std::path::Path;

/// DejaVu Sans (Bitstream Vera license, see assets/fonts), so that text renders the same on
/// every machine without system fonts.
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Which backend a plot path asks for.
pub fn plot_kind(path: &Path) -> anyhow::Result<&'static str> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
    {
        Some(e) if e == "svg" => Ok("svg"),
        Some(e) if e == "png" => Ok("png"),
        _ => bail!(
            "--plot {}: the file must end in .svg or .png",
            path.display()
        ),
    }
}

pub fn plot(path: &Path, rows: &[SweepRow], target_err_vec: Option<f64>) -> anyhow::Result<()> {
    let bytes = render_plot(path, rows, target_err_vec)?;
    crate::output::file::write_file(path, "--plot", &bytes)?;
    Ok(())
}

/// The plot's bytes, SVG or PNG by `path`'s extension (drawn in memory, written by the caller
/// through the one file writer).
pub fn render_plot(
    path: &Path,
    rows: &[SweepRow],
    target_err_vec: Option<f64>,
) -> anyhow::Result<Vec<u8>> {
    register_font();
    let draw = |e: &dyn std::fmt::Display| anyhow!("--plot {}: {e}", path.display());
    let (w, h) = SIZE;
    match plot_kind(path)? {
        "svg" => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
                chart(&root, rows, target_err_vec).map_err(|e| draw(&e))?;
                root.present().map_err(|e| draw(&e))?;
            }
            Ok::<_, anyhow::Error>(svg.into_bytes())
        }
        _ => {
            let mut rgb = vec![0u8; w as usize * h as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
                chart(&root, rows, target_err_vec).map_err(|e| draw(&e))?;
                root.present().map_err(|e| draw(&e))?;
            }
            let mut png = Vec::new();
            image::codecs::png::PngEncoder::new(&mut png)
                .write_image(&rgb, w, h, image::ColorType::Rgb8)
                .map_err(|e| draw(&e))?;
            Ok(png)
        }
    }
    .with_context(|| format!("--plot {}", path.display()))
}

/// Plot size in pixels.
const SIZE: (u32, u32) = (960, 600);

fn chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    rows: &[SweepRow],
    target: Option<f64>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let errs: Vec<f64> = rows
        .iter()
        .flat_map(|r| [r.max_err_vec, r.floor_max_err_vec])
        .chain(target)
        .filter(|e| *e > 0.0 && e.is_finite())
        .collect();
    let lo = errs.iter().copied().fold(f64::INFINITY, f64::min).min(1.0) / 2.0;
    let hi = errs.iter().copied().fold(0.0f64, f64::max).max(lo * 4.0) * 2.0;
    let cmin = rows.iter().map(|r| r.cost_bits).min().unwrap_or(0) as f64;
    let cmax = rows.iter().map(|r| r.cost_bits).max().unwrap_or(1) as f64;
    let pad = ((cmax - cmin) * 0.05).max(10.0);
    let mut chart = ChartBuilder::on(root)
        .caption(
            "spanshade sweep: max |N - slerp| against cost",
            ("sans-serif", 22),
        )
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d((cmin - pad)..(cmax + pad), (lo..hi).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("cost (register bits + per-pixel adder bits)")
        .y_desc("max err_vec")
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()?;
    let x0 = cmin - pad;
    let x1 = cmax + pad;
    let mut floors: Vec<f64> = rows
        .iter()
        .map(|r| r.floor_max_err_vec)
        .filter(|f| *f > 0.0)
        .collect();
    floors.sort_by(f64::total_cmp);
    floors.dedup();
    for (k, f) in floors.iter().enumerate() {
        let s = chart.draw_series(LineSeries::new([(x0, *f), (x1, *f)], BLUE.stroke_width(1)))?;
        if k == 0 {
            s.label("error floor (float algorithm)")
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE));
        }
    }
    if let Some(t) = target {
        chart
            .draw_series(LineSeries::new([(x0, t), (x1, t)], GREEN.stroke_width(2)))?
            .label("target")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], GREEN));
    }
    let pts = |front: bool| {
        rows.iter()
            .filter(move |r| r.pareto == front && r.max_err_vec > 0.0)
            .map(|r| (r.cost_bits as f64, r.max_err_vec))
            .collect::<Vec<_>>()
    };
    chart
        .draw_series(
            pts(false)
                .into_iter()
                .map(|p| Circle::new(p, 3, BLACK.mix(0.4).filled())),
        )?
        .label("design point")
        .legend(|(x, y)| Circle::new((x + 10, y), 3, BLACK.mix(0.4).filled()));
    let mut front = pts(true);
    front.sort_by(|a, b| a.0.total_cmp(&b.0));
    chart.draw_series(LineSeries::new(front.clone(), RED.stroke_width(1)))?;
    chart
        .draw_series(front.into_iter().map(|p| Circle::new(p, 4, RED.filled())))?
        .label("Pareto front")
        .legend(|(x, y)| Circle::new((x + 10, y), 4, RED.filled()));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}
