//! Several design points side by side: per point a label, the fixed-point image, its heatmap on
//! one shared scale (so colours compare across points) and its statistics; one colour bar.

use super::canvas::Canvas;
use super::frame::Frame;
use super::heatmap::{colour_bar, heat_pixels, PANEL, PAPER};

const LABEL: u32 = 26;
const GAP: u32 = 8;
const FOOTER: u32 = 44;

pub fn montage(points: &[(String, Frame)]) -> Canvas {
    let (w, h) = points
        .first()
        .map(|(_, f)| (f.width, f.height))
        .unwrap_or((1, 1));
    let n = points.len() as u32;
    let top = points
        .iter()
        .map(|(_, f)| f.stats.max_levels)
        .max()
        .unwrap_or(0)
        .max(1);
    let cw = n * w + n.saturating_sub(1) * GAP + PANEL;
    let ch = LABEL + 2 * h + GAP + FOOTER;
    let mut c = Canvas::new(cw, ch, PAPER);
    for (k, (label, f)) in points.iter().enumerate() {
        let x = k as u32 * (w + GAP);
        c.text(label.clone(), x as i32 + 4, 5, 15);
        c.blit(x, LABEL, w, h, &f.fixed);
        c.blit(x, LABEL + h + GAP, w, h, &heat_pixels(f, top));
        let s = &f.stats;
        c.text(
            format!(
                "max {}  mean {:.4}  p99.9 {}",
                s.max_levels, s.mean_levels, s.p999_levels
            ),
            x as i32 + 4,
            (LABEL + 2 * h + GAP + 4) as i32,
            13,
        );
        c.text(
            format!("{} of {} px differ", s.differing, s.covered),
            x as i32 + 4,
            (LABEL + 2 * h + GAP + 22) as i32,
            13,
        );
    }
    let bar_y = LABEL + h + GAP + 40;
    colour_bar(
        &mut c,
        n * (w + GAP) + 16,
        bar_y,
        h.saturating_sub(50).max(40),
        top,
    );
    c
}
