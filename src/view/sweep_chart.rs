//! A raster chart (PNG) of a frequency sweep, drawn with `plotters` on its bitmap backend:
//! series over a logarithmic frequency axis, f0 and √2·f0 marked, the over-critical region
//! shaded. CPU only, no GPU needed; text in egui's bundled Hack font (no system fonts).

use image::RgbaImage;
use plotters::prelude::*;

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

/// The bundled font, registered with plotters once.
pub(crate) fn register_font() -> bool {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *REGISTERED.get_or_init(|| {
        plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            epaint_default_fonts::HACK_REGULAR,
        )
        .is_ok()
    })
}

/// An opaque RGBA image of plotters' RGB bitmap (shared by the study charts).
pub(crate) fn to_rgba(rgb: &[u8], width: u32, height: u32) -> RgbaImage {
    let mut img = RgbaImage::new(width, height);
    for (px, c) in img.pixels_mut().zip(rgb.chunks_exact(3)) {
        *px = image::Rgba([c[0], c[1], c[2], 255]);
    }
    img
}

impl SweepChart<'_> {
    /// Draws the chart at `width`×`height` px (white if plotters fails, which it does not on a
    /// bitmap of this size).
    pub fn draw(&self, width: u32, height: u32) -> RgbaImage {
        let mut rgb = vec![255u8; (width * height * 3) as usize];
        let _ = self.draw_into(&mut rgb, width, height);
        to_rgba(&rgb, width, height)
    }

    fn draw_into(
        &self,
        rgb: &mut [u8],
        width: u32,
        height: u32,
    ) -> Result<(), Box<dyn std::error::Error + '_>> {
        let text = register_font();
        let root = BitMapBackend::with_buffer(rgb, (width, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let (x0, x1) = self.x_range;
        let (y0, y1) = self.y_range;
        let mut builder = ChartBuilder::on(&root);
        builder
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(56);
        if text {
            builder.caption(&self.title, ("sans-serif", 18));
        }
        let mut chart = builder.build_cartesian_2d((x0..x1).log_scale(), y0..y1)?;
        // The over-critical region, then the grid and the axes.
        let f0 = self.f0_hz.clamp(x0, x1);
        chart.draw_series(std::iter::once(Rectangle::new(
            [(f0, y0), (x1, y1)],
            RGBColor(238, 241, 250).filled(),
        )))?;
        let mut mesh = chart.configure_mesh();
        mesh.x_desc("excitation frequency, Hz")
            .light_line_style(RGBColor(235, 235, 235));
        if !text {
            mesh.disable_x_axis().disable_y_axis();
        }
        mesh.draw()?;
        let marker = RGBColor(120, 60, 160);
        chart.draw_series(LineSeries::new(
            [(f0, y0), (f0, y1)],
            marker.stroke_width(2),
        ))?;
        let s2 = (self.f0_hz * std::f64::consts::SQRT_2).clamp(x0, x1);
        chart.draw_series(LineSeries::new(
            [(s2, y0), (s2, y1)],
            marker.stroke_width(1),
        ))?;
        if text {
            let label = |x: f64, y: f64, t: String| {
                Text::new(t, (x, y), ("sans-serif", 13).into_font().color(&marker))
            };
            let top = y1 - 0.03 * (y1 - y0);
            chart.draw_series([
                label(f0, top, format!(" f0 = {:.3} Hz", self.f0_hz)),
                label(s2, top - 0.05 * (y1 - y0), " √2·f0".to_string()),
                label(x0, top, " under-critical".to_string()),
                label(f0, top - 0.1 * (y1 - y0), " over-critical".to_string()),
            ])?;
        }
        for s in &self.series {
            let color = RGBColor(s.color[0], s.color[1], s.color[2]);
            let points: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite() && *x > 0.0)
                .map(|(x, y)| (x, y.clamp(y0, y1)))
                .collect();
            let drawn = if s.markers {
                chart.draw_series(
                    points
                        .iter()
                        .map(|p| Cross::new(*p, 5, color.stroke_width(2))),
                )?
            } else {
                chart.draw_series(LineSeries::new(points, color.stroke_width(2)))?
            };
            if text {
                drawn.label(s.name).legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], color.stroke_width(3))
                });
            }
        }
        if text {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(200, 200, 200))
                .label_font(("sans-serif", 13))
                .draw()?;
        }
        root.present()?;
        Ok(())
    }
}
