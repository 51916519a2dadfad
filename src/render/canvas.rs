//! An RGB canvas for the pictures: filled rectangles, blitted images, text in the project's
//! font (laid out and rasterized by `ab_glyph`, so every machine draws the same pixels), and
//! PNG encoding.

use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};
use anyhow::anyhow;
use image::ImageEncoder;

/// DejaVu Sans (Bitstream Vera license, see assets/fonts): text renders the same on every
/// machine without system fonts.
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

pub struct Canvas {
    pub width: u32,
    pub height: u32,
    /// Row-major RGB, 3 bytes a pixel.
    pub rgb: Vec<u8>,
    texts: Vec<(String, i32, i32, u32)>,
}

impl Canvas {
    pub fn new(width: u32, height: u32, fill: [u8; 3]) -> Canvas {
        let mut rgb = Vec::with_capacity(width as usize * height as usize * 3);
        for _ in 0..width as usize * height as usize {
            rgb.extend_from_slice(&fill);
        }
        Canvas {
            width,
            height,
            rgb,
            texts: Vec::new(),
        }
    }

    pub fn put(&mut self, x: u32, y: u32, c: [u8; 3]) {
        if x < self.width && y < self.height {
            let i = 3 * (y as usize * self.width as usize + x as usize);
            self.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    pub fn rect(&mut self, x: u32, y: u32, w: u32, h: u32, c: [u8; 3]) {
        for yy in y..y + h {
            for xx in x..x + w {
                self.put(xx, yy, c);
            }
        }
    }

    /// Copy a `w`×`h` RGB image with its top-left corner at (x, y).
    pub fn blit(&mut self, x: u32, y: u32, w: u32, h: u32, rgb: &[u8]) {
        for yy in 0..h {
            for xx in 0..w {
                let i = 3 * (yy as usize * w as usize + xx as usize);
                self.put(x + xx, y + yy, [rgb[i], rgb[i + 1], rgb[i + 2]]);
            }
        }
    }

    /// Black text of `size` pixels, top-left at (x, y); drawn when the canvas is encoded.
    pub fn text(&mut self, s: impl Into<String>, x: i32, y: i32, size: u32) {
        self.texts.push((s.into(), x, y, size));
    }

    /// Lay the texts out with the font's advances and kerning and blend their coverage in
    /// (black, so a pixel keeps (1 - coverage) of its colour).
    fn draw_texts(&mut self) -> anyhow::Result<()> {
        if self.texts.is_empty() {
            return Ok(());
        }
        let font = FontRef::try_from_slice(FONT).map_err(|e| anyhow!("the embedded font: {e}"))?;
        for (s, x, y, size) in std::mem::take(&mut self.texts) {
            let sf = font.as_scaled(PxScale::from(size as f32));
            let baseline = y as f32 + sf.ascent();
            let mut caret = x as f32;
            let mut prev = None;
            for ch in s.chars() {
                let id = sf.glyph_id(ch);
                if let Some(p) = prev {
                    caret += sf.kern(p, id);
                }
                prev = Some(id);
                let glyph = id.with_scale_and_position(sf.scale(), point(caret, baseline));
                caret += sf.h_advance(id);
                let Some(outline) = font.outline_glyph(glyph) else {
                    continue;
                };
                let b = outline.px_bounds();
                outline.draw(|gx, gy, cov| {
                    let (px, py) = (b.min.x as i64 + gx as i64, b.min.y as i64 + gy as i64);
                    if px < 0 || py < 0 || px >= self.width as i64 || py >= self.height as i64 {
                        return;
                    }
                    let i = 3 * (py as usize * self.width as usize + px as usize);
                    let keep = 1.0 - cov.clamp(0.0, 1.0);
                    for c in &mut self.rgb[i..i + 3] {
                        *c = (*c as f32 * keep).round() as u8;
                    }
                });
            }
        }
        Ok(())
    }

    /// The picture as PNG bytes (text drawn first).
    pub fn png(mut self) -> anyhow::Result<Vec<u8>> {
        self.draw_texts()?;
        png_bytes(self.width, self.height, &self.rgb)
    }
}

/// An RGB image as PNG bytes.
pub fn png_bytes(width: u32, height: u32, rgb: &[u8]) -> anyhow::Result<Vec<u8>> {
    let mut out = Vec::new();
    image::codecs::png::PngEncoder::new(&mut out)
        .write_image(rgb, width, height, image::ColorType::Rgb8)
        .map_err(|e| anyhow!("PNG encoding: {e}"))?;
    Ok(out)
}
