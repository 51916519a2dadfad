//! The error heatmap: each covered pixel coloured by its shading error in 8-bit levels (viridis,
//! from 0 to the scale's top level), a colour bar with a legend beside it, and the statistics
//! below.

use super::canvas::Canvas;
use super::frame::{Frame, FrameStats};
use plotters::style::colors::colormaps::{ColorMap, ViridisRGB};

pub const PANEL: u32 = 150;
pub const FOOTER: u32 = 26;
/// Uncovered pixels of a heatmap: light grey, unlike any viridis colour.
pub const UNCOVERED: [u8; 3] = [225, 225, 225];
pub const PAPER: [u8; 3] = [255, 255, 255];

/// The colour of `e` levels on a scale of 0 ..= `top` levels.
pub fn level_colour(e: u8, top: u8) -> [u8; 3] {
    let top = top.max(1) as f64;
    let c = ViridisRGB.get_color_normalized((e as f64).min(top), 0.0, top);
    [c.0, c.1, c.2]
}

/// The heatmap image alone (w×h RGB).
pub fn heat_pixels(frame: &Frame, top: u8) -> Vec<u8> {
    let mut out = Vec::with_capacity(frame.error.len() * 3);
    for e in &frame.error {
        out.extend_from_slice(&match e {
            Some(e) => level_colour(*e, top),
            None => UNCOVERED,
        });
    }
    out
}

/// A vertical colour bar of levels 0 ..= `top` (bottom to top) at (x, y), `h` tall, with ticks.
pub fn colour_bar(c: &mut Canvas, x: u32, y: u32, h: u32, top: u8) {
    c.text("shading error", x as i32 - 6, y as i32 - 34, 13);
    c.text("(8-bit levels)", x as i32 - 6, y as i32 - 18, 13);
    let levels = top.max(1) as u32 + 1;
    let bar_w = 22;
    for yy in 0..h {
        // Level of this row of the bar: the bottom band is 0, the top band `top`.
        let lv = ((h - 1 - yy) * levels / h).min(levels - 1) as u8;
        c.rect(x, y + yy, bar_w, 1, level_colour(lv, top));
    }
    let step = (levels as f64 / 8.0).ceil().max(1.0) as u32;
    let mut ticks: Vec<u32> = (0..levels).step_by(step as usize).collect();
    if *ticks.last().unwrap_or(&0) != levels - 1 {
        ticks.push(levels - 1);
    }
    for lv in ticks {
        // Centre of the band of level lv.
        let band = h as f64 / levels as f64;
        let cy = y as f64 + h as f64 - (lv as f64 + 0.5) * band;
        c.rect(x + bar_w, cy as u32, 5, 1, [0, 0, 0]);
        c.text(format!("{lv}"), (x + bar_w + 8) as i32, cy as i32 - 7, 13);
    }
}

/// One line of statistics.
pub fn stats_line(s: &FrameStats) -> String {
    format!(
        "max {}  mean {:.4}  p99.9 {}  differing {} of {} px",
        s.max_levels, s.mean_levels, s.p999_levels, s.differing, s.covered
    )
}

/// The heatmap picture of one frame: the map, the colour bar and legend, the statistics.
pub fn heatmap(frame: &Frame) -> Canvas {
    let top = frame.stats.max_levels.max(1);
    let (w, h) = (frame.width, frame.height);
    let mut c = Canvas::new(w + PANEL, h + FOOTER, PAPER);
    c.blit(0, 0, w, h, &heat_pixels(frame, top));
    colour_bar(&mut c, w + 24, 44, h.saturating_sub(64).max(40), top);
    c.text(stats_line(&frame.stats), 6, h as i32 + 5, 14);
    c
}
