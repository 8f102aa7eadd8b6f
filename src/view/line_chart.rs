//! A raster chart (PNG) of curves over a linear axis — a shaper's sensitivity curve, a shaped
//! against an unshaped run — with horizontal and vertical markers and a legend; `plotters`
//! on its bitmap backend, text in the bundled font (CPU only).

use image::RgbaImage;
use plotters::prelude::*;

use super::sweep_chart::{Series, register_font, to_rgba};

/// A marker line across the chart with its label.
pub struct Marker {
    /// Where (y for a horizontal marker, x for a vertical one).
    pub at: f64,
    /// Label.
    pub label: String,
}

/// What to draw.
pub struct LineChart<'a> {
    /// Title.
    pub title: String,
    /// x axis label.
    pub x_label: String,
    /// y axis label.
    pub y_label: String,
    /// Curves.
    pub series: Vec<Series<'a>>,
    /// x range.
    pub x_range: (f64, f64),
    /// y range.
    pub y_range: (f64, f64),
    /// Horizontal markers (a tolerance).
    pub horizontal: Vec<Marker>,
    /// Vertical markers (a design frequency, the command's end).
    pub vertical: Vec<Marker>,
}

impl LineChart<'_> {
    /// Draws the chart at `width`×`height` px (white if plotters fails).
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
            .y_label_area_size(64);
        if text {
            builder.caption(&self.title, ("sans-serif", 18));
        }
        let mut chart = builder.build_cartesian_2d(x0..x1, y0..y1)?;
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(self.x_label.as_str())
            .y_desc(self.y_label.as_str())
            .light_line_style(RGBColor(235, 235, 235));
        if !text {
            mesh.disable_x_axis().disable_y_axis();
        }
        mesh.draw()?;
        let marker = RGBColor(120, 60, 160);
        for m in &self.horizontal {
            chart.draw_series(LineSeries::new(
                [(x0, m.at), (x1, m.at)],
                marker.stroke_width(1),
            ))?;
            if text {
                chart.draw_series(std::iter::once(Text::new(
                    format!(" {}", m.label),
                    (x0, m.at + 0.01 * (y1 - y0)),
                    ("sans-serif", 13).into_font().color(&marker),
                )))?;
            }
        }
        for m in &self.vertical {
            chart.draw_series(LineSeries::new(
                [(m.at, y0), (m.at, y1)],
                marker.stroke_width(1),
            ))?;
            if text {
                chart.draw_series(std::iter::once(Text::new(
                    format!(" {}", m.label),
                    (m.at, y1 - 0.04 * (y1 - y0)),
                    ("sans-serif", 13).into_font().color(&marker),
                )))?;
            }
        }
        for s in &self.series {
            let color = RGBColor(s.color[0], s.color[1], s.color[2]);
            let points: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite())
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
