//! The comparison's picture: max error (8-bit levels, log axis) against cost, one colour per
//! method. Every uniform design point is a small pale dot; each method's Pareto front over all
//! its variants is joined by a line; the optimizer's answers are large triangles with their
//! cost; the compared levels are grey lines; each method's float floor is a dashed line where
//! it falls inside the plot (else the legend says it is below). Drawn with the sweep plot's
//! bundled font, so the same comparison gives the same bytes.

use super::Comparison;
use crate::sweep::pareto::pareto_front;
use anyhow::{anyhow, bail, Context};
use image::ImageEncoder;
use plotters::prelude::*;
use std::path::Path;

const SIZE: (u32, u32) = (960, 600);
const COLOURS: [(&str, RGBColor); 3] = [
    ("quadratic", RGBColor(0, 114, 178)),
    ("nlerp", RGBColor(230, 159, 0)),
    ("recurrence", RGBColor(0, 158, 115)),
];
const LEVEL_COLOUR: RGBColor = RGBColor(110, 110, 110);

fn colour(method: &str) -> RGBColor {
    COLOURS
        .iter()
        .find(|(m, _)| *m == method)
        .map_or(BLACK, |(_, c)| *c)
}

/// The picture as PNG bytes (written by the caller through the one file writer).
pub fn render_png(c: &Comparison, path: &Path) -> anyhow::Result<Vec<u8>> {
    if !path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    {
        bail!("--plot {}: the file must end in .png", path.display());
    }
    crate::sweep::plot::register_font();
    let draw = |e: &dyn std::fmt::Display| anyhow!("--plot {}: {e}", path.display());
    let (w, h) = SIZE;
    let mut rgb = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
        chart(&root, c).map_err(|e| draw(&e))?;
        root.present().map_err(|e| draw(&e))?;
    }
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(&rgb, w, h, image::ColorType::Rgb8)
        .map_err(|e| draw(&e))
        .with_context(|| format!("--plot {}", path.display()))?;
    Ok(png)
}

fn chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    c: &Comparison,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let shown = |e: f64| e > 0.0 && e.is_finite();
    let levels: Vec<f64> = {
        let mut v: Vec<f64> = c.rows.iter().map(|r| r.level).collect();
        v.dedup();
        v
    };
    let errs: Vec<f64> = c
        .uniform
        .iter()
        .filter(|p| p.overflows == 0)
        .map(|p| p.max_err_lsb8)
        .chain(c.optimized.iter().map(|o| o.search_max_lsb8))
        .filter(|e| shown(*e))
        .collect();
    let lo_level = levels.iter().copied().fold(f64::INFINITY, f64::min);
    let lo = errs.iter().copied().fold(lo_level, f64::min).max(1e-3) / 1.5;
    let hi = errs.iter().copied().fold(lo * 10.0, f64::max) * 1.5;
    let costs: Vec<f64> = c.uniform.iter().map(|p| p.cost_bits as f64).collect();
    let cmin = costs.iter().copied().fold(f64::INFINITY, f64::min);
    let cmax = costs.iter().copied().fold(0.0, f64::max);
    let pad = ((cmax - cmin) * 0.04).max(10.0);
    let (x0, x1) = (cmin - pad, cmax + pad);
    let title = format!(
        "methods compared: max |N - slerp| against cost, spans up to {} deg",
        c.max_angle_deg
    );
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, (lo..hi).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("cost bits (registers, adders, multiplier partial products, ROMs)")
        .y_desc("max error (8-bit levels)")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_labels(12)
        .y_label_formatter(&|v| format!("{v}"))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    let font = ("sans-serif", 14).into_font();
    let (ox, oy) = root.get_base_pixel();
    let on_area = |(x, y): (i32, i32)| (x - ox, y - oy);

    for (k, l) in levels.iter().enumerate() {
        let s = chart.draw_series(LineSeries::new(
            [(x0, *l), (x1, *l)],
            LEVEL_COLOUR.stroke_width(2),
        ))?;
        if k == 0 {
            s.label("compared levels").legend(|(x, y)| {
                PathElement::new([(x, y), (x + 20, y)], LEVEL_COLOUR.stroke_width(2))
            });
        }
        let at = on_area(chart.backend_coord(&(x0, *l)));
        root.draw(&Text::new(
            format!("{l} level{}", if *l == 1.0 { "" } else { "s" }),
            (at.0 + 6, at.1 - 16),
            font.clone().color(&LEVEL_COLOUR),
        ))?;
    }

    let methods: Vec<&str> = COLOURS
        .iter()
        .map(|(m, _)| *m)
        .filter(|m| c.uniform.iter().any(|p| p.method == *m))
        .collect();
    for m in &methods {
        let col = colour(m);
        let pts: Vec<(f64, f64)> = c
            .uniform
            .iter()
            .filter(|p| p.method == *m && p.overflows == 0 && shown(p.max_err_lsb8))
            .map(|p| (p.cost_bits as f64, p.max_err_lsb8))
            .collect();
        chart.draw_series(
            pts.iter()
                .map(|&p| Circle::new(p, 3, col.mix(0.35).filled())),
        )?;
        let keyed: Vec<(u64, f64)> = pts.iter().map(|&(x, y)| (x as u64, y)).collect();
        let on: Vec<bool> = pareto_front(&keyed);
        let mut front: Vec<(f64, f64)> = pts
            .iter()
            .zip(&on)
            .filter(|(_, f)| **f)
            .map(|(p, _)| *p)
            .collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(front.clone(), col.stroke_width(2)))?
            .label(format!("{m} (uniform --frac, its front)"))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], col.stroke_width(2)));
        chart.draw_series(front.iter().map(|&p| Circle::new(p, 4, col.filled())))?;
        let floor = c
            .uniform
            .iter()
            .filter(|p| p.method == *m)
            .map(|p| p.floor_lsb8)
            .fold(f64::INFINITY, f64::min);
        if floor > lo && floor < hi {
            chart.draw_series(DashedLineSeries::new(
                [(x0, floor), (x1, floor)],
                8,
                5,
                col.mix(0.8).stroke_width(1),
            ))?;
            let at = on_area(chart.backend_coord(&(x1, floor)));
            let text = format!("{m} floor");
            root.draw(&Text::new(
                text.clone(),
                (at.0 - 8 - 7 * text.len() as i32, at.1 - 16),
                font.clone().color(&col),
            ))?;
        } else if floor.is_finite() && floor <= lo {
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
                .label(format!("{m} floor {floor:.0e} levels (below the plot)"))
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], col.mix(0.8).stroke_width(1))
                });
        }
    }
    let mut first = true;
    for o in &c.optimized {
        let col = colour(&o.method);
        let p = (o.cost_bits as f64, o.search_max_lsb8);
        if !shown(p.1) {
            continue;
        }
        let s = chart.draw_series([
            TriangleMarker::new(p, 9, col.filled()),
            TriangleMarker::new(p, 9, BLACK.stroke_width(1)),
        ])?;
        if first {
            s.label("optimize's answer per level (cost bits)")
                .legend(|(x, y)| TriangleMarker::new((x + 10, y), 7, BLACK.stroke_width(1)));
            first = false;
        }
        let at = on_area(chart.backend_coord(&p));
        root.draw(&Text::new(
            format!("{}", o.cost_bits),
            (at.0 + 10, at.1 + 4),
            font.clone().color(&col),
        ))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()?;
    Ok(())
}
