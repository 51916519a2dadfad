//! `--plot FILE.svg|.png`: two panels against cost, max |N - slerp| above and the max angle error
//! below, both on log axes. Points are coloured by method (the quadratic's h, and the iteration
//! when several are swept; nlerp and recurrence by name); the Pareto front is drawn large and joined; the cheapest point that meets the target
//! is ringed and named; each method's error floor (the float algorithm, nothing quantized) is a
//! dashed line in its colour, labelled at the right; the target is a solid red line labelled at
//! the left, in the panel of its kind (`--target-lsb8` above, `--target-ang-deg` below), so that
//! it stays distinguishable from a floor it coincides with. `--plot-levels` adds grey lines at
//! more 8-bit levels in the upper panel (the methods comparison's 1, 0.5 and 0.25).

use super::pareto::cheapest;
use super::row::{SweepRow, Target};
use anyhow::{anyhow, bail, Context};
use image::ImageEncoder;
use plotters::prelude::*;
use std::path::Path;

/// DejaVu Sans (Bitstream Vera license, see assets/fonts), so that text renders the same on
/// every machine without system fonts.
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

pub fn register_font() {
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

pub fn plot(
    path: &Path,
    rows: &[SweepRow],
    target: Option<Target>,
    levels: &[f64],
) -> anyhow::Result<()> {
    let bytes = render_plot(path, rows, target, levels)?;
    crate::output::file::write_file(path, "--plot", &bytes)?;
    Ok(())
}

/// The plot's bytes, SVG or PNG by `path`'s extension (drawn in memory, written by the caller
/// through the one file writer). The same rows give the same bytes.
pub fn render_plot(
    path: &Path,
    rows: &[SweepRow],
    target: Option<Target>,
    levels: &[f64],
) -> anyhow::Result<Vec<u8>> {
    register_font();
    let draw = |e: &dyn std::fmt::Display| anyhow!("--plot {}: {e}", path.display());
    let (w, h) = SIZE;
    match plot_kind(path)? {
        "svg" => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
                chart(&root, rows, target, levels).map_err(|e| draw(&e))?;
                root.present().map_err(|e| draw(&e))?;
            }
            Ok::<_, anyhow::Error>(svg.into_bytes())
        }
        _ => {
            let mut rgb = vec![0u8; w as usize * h as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
                chart(&root, rows, target, levels).map_err(|e| draw(&e))?;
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

/// Plot size in pixels: two panels of 960 x 430.
const SIZE: (u32, u32) = (960, 860);

/// Okabe-Ito colours (distinguishable with the common colour-vision deficiencies), one per
/// method in order of first appearance; then black and a dark grey-blue for a 7th and 8th.
const METHOD_COLOURS: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(230, 159, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(213, 94, 0),
    RGBColor(0, 0, 0),
    RGBColor(90, 90, 140),
];
const LEVEL_COLOUR: RGBColor = RGBColor(110, 110, 110);
const TARGET_COLOUR: RGBColor = RGBColor(200, 0, 0);

/// One panel's quantity: its title, axis name, and per row (measured, floor).
struct Metric {
    title: &'static str,
    axis: &'static str,
    value: fn(&SweepRow) -> (f64, f64),
    /// The target line in this panel's unit, if the target is of this kind.
    target: Option<(f64, String)>,
    /// More reference lines in this panel's unit (`--plot-levels`).
    levels: Vec<(f64, String)>,
}

/// What the points are grouped and coloured by: for the quadratic its h (plus the iteration
/// when several are swept; `quadratic h ...` when other methods are in the plot too); nlerp and
/// the recurrence by name.
fn method_of(rows: &[SweepRow]) -> impl Fn(&SweepRow) -> String {
    let quadratic = |r: &SweepRow| r.method == "quadratic";
    let several_iters = rows.iter().filter(|r| quadratic(r)).any(|r| {
        rows.iter()
            .find(|q| quadratic(q))
            .is_some_and(|q| q.iter != r.iter)
    });
    let mixed = rows.iter().any(|r| !quadratic(r));
    move |r: &SweepRow| {
        if !quadratic(r) {
            return match r.rsqrt.as_str() {
                "" => r.method.clone(),
                u => format!("{} rsqrt {u}", r.method),
            };
        }
        let h = if several_iters {
            format!("{} {}", r.h, r.iter)
        } else {
            r.h.clone()
        };
        if mixed {
            format!("quadratic h {h}")
        } else {
            h
        }
    }
}

/// A group's legend entry: `h ...` where the plot holds the quadratic alone.
fn legend_of(rows: &[SweepRow], key: &str) -> String {
    if rows.iter().all(|r| r.method == "quadratic") {
        format!("h {key}")
    } else {
        key.to_string()
    }
}

fn chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    rows: &[SweepRow],
    target: Option<Target>,
    levels: &[f64],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(SIZE.1 / 2);
    let lsb8 = match target {
        Some(Target::Lsb8(x)) => Some((x / 255.0, format!("target: {x} 8-bit levels"))),
        _ => None,
    };
    let ang = match target {
        Some(Target::AngDeg(x)) => Some((x, format!("target: {x} deg"))),
        _ => None,
    };
    let meets: Vec<bool> = rows.iter().map(|r| r.meets_target == Some(true)).collect();
    let pts: Vec<(u64, f64)> = rows.iter().map(|r| (r.cost(), r.max_err_vec)).collect();
    let chosen = cheapest(&pts, &meets);
    panel(
        &top,
        rows,
        chosen,
        &Metric {
            title: "spanshade sweep: max |N - slerp| against cost",
            axis: "max err_vec",
            value: |r| (r.max_err_vec, r.floor_max_err_vec),
            target: lsb8,
            levels: levels
                .iter()
                .map(|&x| (x / 255.0, format!("{x} levels")))
                .collect(),
        },
    )?;
    panel(
        &bottom,
        rows,
        chosen,
        &Metric {
            title: "max angle between N and slerp against cost",
            axis: "max err_ang (deg)",
            value: |r| (r.max_err_ang_deg, r.floor_max_err_ang_deg),
            target: ang,
            levels: Vec::new(),
        },
    )
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    rows: &[SweepRow],
    chosen: Option<usize>,
    m: &Metric,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let method = method_of(rows);
    let mut methods: Vec<String> = Vec::new();
    for r in rows {
        let k = method(r);
        if !methods.contains(&k) {
            methods.push(k);
        }
    }
    let colour = |k: &str| {
        let i = methods.iter().position(|m| m == k).unwrap_or(0);
        METHOD_COLOURS[i % METHOD_COLOURS.len()]
    };
    let vals: Vec<f64> = rows
        .iter()
        .flat_map(|r| {
            let (v, f) = (m.value)(r);
            [v, f]
        })
        .chain(m.target.as_ref().map(|t| t.0))
        .chain(m.levels.iter().map(|l| l.0))
        .filter(|e| *e > 0.0 && e.is_finite())
        .collect();
    let lo = vals.iter().copied().fold(f64::INFINITY, f64::min).min(1.0) / 2.0;
    let hi = vals.iter().copied().fold(0.0f64, f64::max).max(lo * 4.0) * 2.0;
    let cmin = rows.iter().map(|r| r.cost()).min().unwrap_or(0) as f64;
    let cmax = rows.iter().map(|r| r.cost()).max().unwrap_or(1) as f64;
    let pad = ((cmax - cmin) * 0.05).max(10.0);
    let (x0, x1) = (cmin - pad, cmax + pad);
    let mut chart = ChartBuilder::on(area)
        .caption(m.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, (lo..hi).log_scale())?;
    chart
        .configure_mesh()
        .x_desc(match rows.first().and_then(|r| r.synth) {
            Some((m, _)) => format!("cost: {} (Yosys synthesis)", m.name()),
            None => "cost bits (registers, adders, multiplier partial products, ROMs)".into(),
        })
        .y_desc(m.axis)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;

    // Floors: one dashed line per method, labelled at the right end; methods whose floors
    // coincide (within 2 %) share a line and a label.
    let mut floors: Vec<(f64, Vec<String>)> = Vec::new();
    for k in &methods {
        let f = rows
            .iter()
            .filter(|r| &method(r) == k)
            .map(|r| (m.value)(r).1)
            .fold(f64::INFINITY, f64::min);
        if !(f > 0.0 && f.is_finite()) {
            continue;
        }
        match floors.iter_mut().find(|(g, _)| (f / *g - 1.0).abs() < 0.02) {
            Some((_, ks)) => ks.push(k.clone()),
            None => floors.push((f, vec![k.clone()])),
        }
    }
    let label_font = ("sans-serif", 14).into_font();
    // Text goes on the panel's own area, whose origin is not the backend's.
    let (ox, oy) = area.get_base_pixel();
    let on_area = |(x, y): (i32, i32)| (x - ox, y - oy);
    // The target first, broad and pale, so that a floor it coincides with stays visible on it.
    if let Some((t, text)) = &m.target {
        chart
            .draw_series(LineSeries::new(
                [(x0, *t), (x1, *t)],
                TARGET_COLOUR.mix(0.45).stroke_width(7),
            ))?
            .label(text.clone())
            .legend(|(x, y)| {
                PathElement::new(
                    [(x, y), (x + 20, y)],
                    TARGET_COLOUR.mix(0.45).stroke_width(7),
                )
            });
        let at = on_area(chart.backend_coord(&(x0, *t)));
        area.draw(&Text::new(
            text.clone(),
            (at.0 + 6, at.1 + 6),
            label_font.clone().color(&TARGET_COLOUR),
        ))?;
    }
    for (k, (v, text)) in m.levels.iter().enumerate() {
        let s = chart.draw_series(LineSeries::new(
            [(x0, *v), (x1, *v)],
            LEVEL_COLOUR.stroke_width(1),
        ))?;
        if k == 0 {
            s.label("8-bit levels compared").legend(|(x, y)| {
                PathElement::new([(x, y), (x + 20, y)], LEVEL_COLOUR.stroke_width(1))
            });
        }
        let at = on_area(chart.backend_coord(&(x0, *v)));
        area.draw(&Text::new(
            text.clone(),
            (at.0 + 6, at.1 - 16),
            label_font.clone().color(&LEVEL_COLOUR),
        ))?;
    }
    // Floor labels at the right end, pushed apart where floors lie close.
    let mut label_y: Vec<i32> = Vec::new();
    for (k, (f, ks)) in floors.iter().enumerate() {
        let s = chart.draw_series(DashedLineSeries::new(
            [(x0, *f), (x1, *f)],
            8,
            5,
            colour(&ks[0]).stroke_width(2),
        ))?;
        if k == 0 {
            s.label("error floor of a method (float algorithm)")
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.stroke_width(2)));
        }
        let text = format!("floor {}", ks.join(", "));
        let at = on_area(chart.backend_coord(&(x1, *f)));
        let mut y = at.1 - 16;
        while label_y.iter().any(|&u| (u - y).abs() < 15) {
            y -= 15;
        }
        label_y.push(y);
        area.draw(&Text::new(
            text.clone(),
            (at.0 - 6 - 7 * text.len() as i32, y),
            label_font.clone().color(&colour(&ks[0])),
        ))?;
    }

    // The points: every design point small and pale, the front large and joined.
    let point = |r: &SweepRow| (r.cost() as f64, (m.value)(r).0);
    let shown = |r: &&SweepRow| (m.value)(r).0 > 0.0 && (m.value)(r).0.is_finite();
    for k in &methods {
        let c = colour(k);
        chart
            .draw_series(
                rows.iter()
                    .filter(shown)
                    .filter(|r| &method(r) == k && !r.pareto)
                    .map(|r| Circle::new(point(r), 3, c.mix(0.55).filled())),
            )?
            .label(legend_of(rows, k))
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
    }
    let mut front: Vec<&SweepRow> = rows.iter().filter(shown).filter(|r| r.pareto).collect();
    front.sort_by(|a, b| point(a).0.total_cmp(&point(b).0));
    chart
        .draw_series(LineSeries::new(
            front.iter().map(|r| point(r)),
            BLACK.mix(0.6).stroke_width(1),
        ))?
        .label("Pareto front (cost vs max err_vec)")
        .legend(|(x, y)| Circle::new((x + 10, y), 5, BLACK.stroke_width(1)));
    for r in &front {
        let c = colour(&method(r));
        chart.draw_series([
            Circle::new(point(r), 5, c.filled()),
            Circle::new(point(r), 5, BLACK.stroke_width(1)),
        ])?;
    }
    if let Some(r) = chosen.map(|i| &rows[i]).filter(|r| shown(r)) {
        chart
            .draw_series([Circle::new(point(r), 10, BLACK.stroke_width(2))])?
            .label("cheapest meeting the target")
            .legend(|(x, y)| Circle::new((x + 10, y), 7, BLACK.stroke_width(2)));
        let at = on_area(chart.backend_coord(&point(r)));
        area.draw(&Text::new(
            format!("{} ({} {})", r.config, r.cost(), r.cost_unit()),
            (at.0 + 13, at.1 - 22),
            label_font.clone().color(&BLACK),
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
