//! The HUD band (time, voltage, flap angle, frequency, cycle) and the colour legend, drawn
//! onto a rendered frame on the CPU: a small band, far cheaper on a software rasteriser than
//! a full-frame UI pass.

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};
use image::{Rgba, RgbaImage};

use super::scene::Legend;

/// A loaded HUD font.
pub struct Hud {
    font: FontRef<'static>,
}

fn to_srgb8(c: f32) -> u8 {
    let c = c.clamp(0.0, 1.0);
    let s = if c <= 0.0031308 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0 + 0.5) as u8
}

/// `line` broken into lines of at most `columns` characters where its fields allow it: a
/// field starts after three or more spaces with a letter (a number after "t =   " is padding).
fn wrap(line: &str, columns: usize) -> Vec<String> {
    if line.chars().count() <= columns {
        return vec![line.to_string()];
    }
    let chars: Vec<char> = line.chars().collect();
    let mut fields: Vec<String> = Vec::new();
    let (mut start, mut i) = (0, 0);
    while i < chars.len() {
        let run = chars[i..].iter().take_while(|c| **c == ' ').count();
        if run >= 3 && chars.get(i + run).is_some_and(|c| c.is_alphabetic()) {
            fields.push(chars[start..i].iter().collect());
            start = i + run;
        }
        i += run.max(1);
    }
    fields.push(chars[start..].iter().collect());
    let mut out: Vec<String> = Vec::new();
    for field in fields {
        match out.last_mut() {
            Some(last) if last.chars().count() + 3 + field.chars().count() <= columns => {
                last.push_str("   ");
                last.push_str(&field);
            }
            _ => out.push(field),
        }
    }
    out
}

fn blend(px: &mut Rgba<u8>, color: [u8; 3], alpha: f32) {
    let a = alpha.clamp(0.0, 1.0);
    for i in 0..3 {
        px[i] = (f32::from(px[i]) * (1.0 - a) + f32::from(color[i]) * a + 0.5) as u8;
    }
}

impl Hud {
    /// The HUD with egui's bundled monospace font.
    pub fn new() -> Option<Self> {
        FontRef::try_from_slice(epaint_default_fonts::HACK_REGULAR)
            .ok()
            .map(|font| Self { font })
    }

    /// Draws `text` with its top-left at (x, y), `size` px high, in `color`.
    pub fn text(&self, img: &mut RgbaImage, x: f32, y: f32, size: f32, text: &str, color: [u8; 3]) {
        let scaled = self.font.as_scaled(PxScale::from(size));
        let mut caret = x;
        let baseline = y + scaled.ascent();
        let mut previous = None;
        for ch in text.chars() {
            let id = scaled.glyph_id(ch);
            if let Some(p) = previous {
                caret += scaled.kern(p, id);
            }
            let glyph = id.with_scale_and_position(PxScale::from(size), point(caret, baseline));
            caret += scaled.h_advance(id);
            previous = Some(id);
            if let Some(outlined) = self.font.outline_glyph(glyph) {
                let bounds = outlined.px_bounds();
                outlined.draw(|gx, gy, coverage| {
                    let px = bounds.min.x as i64 + i64::from(gx);
                    let py = bounds.min.y as i64 + i64::from(gy);
                    if px >= 0 && py >= 0 && (px as u32) < img.width() && (py as u32) < img.height()
                    {
                        blend(img.get_pixel_mut(px as u32, py as u32), color, coverage);
                    }
                });
            }
        }
    }

    /// Darkens a band at the top and writes the HUD lines into it, each wrapped at its fields
    /// (runs of three spaces) to the frame's width; draws the legend if any.
    pub fn draw(&self, img: &mut RgbaImage, lines: &[String], legend: Option<&Legend>) {
        let size = (img.height() as f32 / 30.0).clamp(11.0, 26.0);
        let advance = self
            .font
            .as_scaled(PxScale::from(size))
            .h_advance(self.font.glyph_id('M'));
        let columns = ((img.width() as f32 - 1.2 * size) / advance.max(1.0)).max(8.0) as usize;
        let lines: Vec<String> = lines.iter().flat_map(|l| wrap(l, columns)).collect();
        let band = ((lines.len() as f32) * size * 1.3 + size * 0.6) as u32;
        for y in 0..band.min(img.height()) {
            for x in 0..img.width() {
                blend(img.get_pixel_mut(x, y), [12, 14, 18], 0.62);
            }
        }
        for (i, line) in lines.iter().enumerate() {
            self.text(
                img,
                size * 0.6,
                size * 0.3 + i as f32 * size * 1.3,
                size,
                line,
                [235, 238, 242],
            );
        }
        if let Some(l) = legend {
            let (w, h) = (img.width(), img.height());
            let bar_w = (w / 4).max(60);
            let bar_h = (size * 0.8) as u32;
            let x0 = w.saturating_sub(bar_w + (size * 1.5) as u32);
            let y0 = h.saturating_sub(bar_h + (size * 1.6) as u32);
            for x in 0..bar_w {
                let t = x as f32 / bar_w.max(1) as f32;
                let c: Vec<u8> = (0..3)
                    .map(|i| to_srgb8(l.low.1[i] + (l.high.1[i] - l.low.1[i]) * t))
                    .collect();
                for y in 0..bar_h {
                    if x0 + x < w && y0 + y < h {
                        *img.get_pixel_mut(x0 + x, y0 + y) = Rgba([c[0], c[1], c[2], 255]);
                    }
                }
            }
            self.text(
                img,
                x0 as f32,
                y0 as f32 - size * 1.2,
                size * 0.8,
                &l.title,
                [20, 20, 24],
            );
            self.text(
                img,
                x0 as f32,
                (y0 + bar_h) as f32 + size * 0.15,
                size * 0.75,
                &format!("{:.0}", l.low.0),
                [20, 20, 24],
            );
            let hi = format!("{:.0}", l.high.0);
            self.text(
                img,
                (x0 + bar_w) as f32 - size * 0.5 * hi.len() as f32,
                (y0 + bar_h) as f32 + size * 0.15,
                size * 0.75,
                &hi,
                [20, 20, 24],
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn hud_lines_wrap_at_their_fields() {
        let line = "t =   1.000 s   U = 750.0 V   φ = +6.30°";
        assert_eq!(wrap(line, 80), vec![line.to_string()]);
        assert_eq!(
            wrap(line, 28),
            vec!["t =   1.000 s   U = 750.0 V", "φ = +6.30°"]
        );
    }
}
