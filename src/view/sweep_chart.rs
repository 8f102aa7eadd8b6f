//! A small raster chart (PNG) of a frequency sweep: forced amplitude and mean opening over a
//! logarithmic frequency axis, the analytic 1-DOF curve, f0 and √2·f0, the under-/over-critical
//! regions and the paper's Sec. 7 values. CPU only, no GPU needed.

use image::{Rgba, RgbaImage};

use crate::render::hud::Hud;

/// A series to draw.
pub struct Series<'a> {
    /// Legend name.
    pub name: &'a str,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub color: [u8; 3],
    /// Markers instead of a line.
    pub markers: bool,
}

/// What to draw.
pub struct SweepChart<'a> {
    /// Title.
    pub title: String,
    /// Series.
    pub series: Vec<Series<'a>>,
    /// Natural frequency f0 to mark, Hz.
    pub f0_hz: f64,
    /// x range, Hz.
    pub x_range: (f64, f64),
    /// y range, °.
    pub y_range: (f64, f64),
}

fn put(img: &mut RgbaImage, x: i64, y: i64, c: [u8; 3]) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        *img.get_pixel_mut(x as u32, y as u32) = Rgba([c[0], c[1], c[2], 255]);
    }
}

fn line(img: &mut RgbaImage, (x0, y0): (f64, f64), (x1, y1): (f64, f64), c: [u8; 3], width: i64) {
    let steps = ((x1 - x0).abs().max((y1 - y0).abs()).ceil() as i64).max(1);
    for s in 0..=steps {
        let t = s as f64 / steps as f64;
        let (x, y) = (
            (x0 + t * (x1 - x0)).round() as i64,
            (y0 + t * (y1 - y0)).round() as i64,
        );
        for dx in -(width / 2)..=(width / 2) {
            for dy in -(width / 2)..=(width / 2) {
                put(img, x + dx, y + dy, c);
            }
        }
    }
}

impl SweepChart<'_> {
    /// Draws the chart at `width`×`height` px.
    pub fn draw(&self, width: u32, height: u32) -> RgbaImage {
        let mut img = RgbaImage::from_pixel(width, height, Rgba([255, 255, 255, 255]));
        let hud = Hud::new();
        let (l, r, t, b) = (70.0, width as f64 - 20.0, 40.0, height as f64 - 50.0);
        let (x_lo, x_hi) = (self.x_range.0.ln(), self.x_range.1.ln());
        let (y_lo, y_hi) = self.y_range;
        let px = |x: f64| l + (x.ln() - x_lo) / (x_hi - x_lo) * (r - l);
        let py = |y: f64| b - (y - y_lo) / (y_hi - y_lo) * (b - t);
        // Over-critical region shaded.
        let f0x = px(self.f0_hz).clamp(l, r);
        for x in f0x as u32..r as u32 {
            for y in t as u32..b as u32 {
                *img.get_pixel_mut(x, y) = Rgba([244, 246, 252, 255]);
            }
        }
        // Grid: decades and y ticks.
        let mut decade = 10f64.powf(self.x_range.0.log10().floor());
        while decade <= self.x_range.1 {
            for m in 1..10 {
                let f = decade * f64::from(m);
                if f >= self.x_range.0 && f <= self.x_range.1 {
                    let x = px(f);
                    line(
                        &mut img,
                        (x, t),
                        (x, b),
                        if m == 1 {
                            [200, 200, 200]
                        } else {
                            [232, 232, 232]
                        },
                        1,
                    );
                    if m == 1
                        && let Some(h) = &hud
                    {
                        h.text(
                            &mut img,
                            x as f32 - 10.0,
                            b as f32 + 6.0,
                            14.0,
                            &format!("{f}"),
                            [40, 40, 40],
                        );
                    }
                }
            }
            decade *= 10.0;
        }
        let y_step = ((y_hi - y_lo) / 8.0).max(1e-9);
        let y_step = [1.0, 2.0, 5.0, 10.0, 20.0]
            .iter()
            .copied()
            .find(|s| *s >= y_step)
            .unwrap_or(y_step);
        let mut y = (y_lo / y_step).ceil() * y_step;
        while y <= y_hi {
            line(&mut img, (l, py(y)), (r, py(y)), [225, 225, 225], 1);
            if let Some(h) = &hud {
                h.text(
                    &mut img,
                    20.0,
                    py(y) as f32 - 8.0,
                    14.0,
                    &format!("{y:>4}"),
                    [40, 40, 40],
                );
            }
            y += y_step;
        }
        line(&mut img, (l, b), (r, b), [60, 60, 60], 1);
        line(&mut img, (l, t), (l, b), [60, 60, 60], 1);
        // f0 and √2·f0.
        line(&mut img, (f0x, t), (f0x, b), [120, 60, 160], 2);
        let s2 = px(self.f0_hz * std::f64::consts::SQRT_2);
        for yy in (t as i64..b as i64).step_by(8) {
            line(
                &mut img,
                (s2, yy as f64),
                (s2, (yy + 4) as f64),
                [120, 60, 160],
                1,
            );
        }
        for s in &self.series {
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .filter(|(x, y)| x.is_finite() && y.is_finite() && *x > 0.0)
                .map(|(x, y)| (px(*x), py(*y)))
                .collect();
            if s.markers {
                for p in &pts {
                    for d in -4..=4 {
                        put(&mut img, p.0 as i64 + d, p.1 as i64, s.color);
                        put(&mut img, p.0 as i64, p.1 as i64 + d, s.color);
                        put(&mut img, p.0 as i64 + d, p.1 as i64 + d, s.color);
                        put(&mut img, p.0 as i64 + d, p.1 as i64 - d, s.color);
                    }
                }
            } else {
                for w in pts.windows(2) {
                    line(&mut img, w[0], w[1], s.color, 2);
                }
            }
        }
        if let Some(h) = &hud {
            h.text(&mut img, l as f32, 10.0, 18.0, &self.title, [20, 20, 20]);
            h.text(
                &mut img,
                ((l + r) / 2.0) as f32 - 60.0,
                b as f32 + 26.0,
                14.0,
                "excitation frequency, Hz",
                [40, 40, 40],
            );
            h.text(
                &mut img,
                f0x as f32 + 4.0,
                t as f32 + 4.0,
                13.0,
                &format!("f0 = {:.3} Hz", self.f0_hz),
                [120, 60, 160],
            );
            h.text(
                &mut img,
                s2 as f32 + 4.0,
                t as f32 + 20.0,
                13.0,
                "√2·f0",
                [120, 60, 160],
            );
            h.text(
                &mut img,
                l as f32 + 8.0,
                t as f32 + 4.0,
                13.0,
                "under-critical",
                [90, 90, 90],
            );
            h.text(
                &mut img,
                (r as f32 - 110.0).max(f0x as f32 + 60.0),
                t as f32 + 36.0,
                13.0,
                "over-critical",
                [90, 90, 90],
            );
            for (i, s) in self.series.iter().enumerate() {
                let y = b as f32 - 20.0 - 18.0 * (self.series.len() - 1 - i) as f32 - 10.0;
                let x = r as f32 - 360.0;
                line(
                    &mut img,
                    (f64::from(x), f64::from(y) + 7.0),
                    (f64::from(x) + 24.0, f64::from(y) + 7.0),
                    s.color,
                    3,
                );
                h.text(&mut img, x + 30.0, y, 13.0, s.name, [30, 30, 30]);
            }
        }
        img
    }
}
