//! An RGB canvas for the pictures: filled rectangles, blitted images, text in the project's
//! font (drawn by plotters into the same buffer, so every machine draws the same pixels), and
//! PNG encoding.

use anyhow::anyhow;
use image::ImageEncoder;
use plotters::prelude::*;

/// DejaVu Sans (Bitstream Vera license, see assets/fonts), under its own family name.
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
const FAMILY: &str = "spanshade-render";

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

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

    fn draw_texts(&mut self) -> anyhow::Result<()> {
        if self.texts.is_empty() {
            return Ok(());
        }
        register_font();
        let texts = std::mem::take(&mut self.texts);
        let err = |e: &dyn std::fmt::Display| anyhow!("drawing text: {e}");
        let root = BitMapBackend::with_buffer(&mut self.rgb, (self.width, self.height))
            .into_drawing_area();
        for (s, x, y, size) in &texts {
            let style = (FAMILY, *size as f64).into_font().color(&BLACK);
            root.draw_text(s, &style, (*x, *y)).map_err(|e| err(&e))?;
        }
        root.present().map_err(|e| err(&e))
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
