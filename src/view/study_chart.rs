//! Raster charts (PNG) of a design study, drawn with `plotters` like the sweep chart: one
//! varied key — a panel per result over that key; two — a heat map of one result over both;
//! Morris screening — μ* against σ, one labelled point per key; Sobol indices — S1 and ST
//! bars per key with their confidence half-widths. Plain numbers in, no domain
//! types.

use image::RgbaImage;
use plotters::prelude::*;

use super::sweep_chart::{register_font, to_rgba};

type DrawResult<'a> = Result<(), Box<dyn std::error::Error + 'a>>;

/// The range of the finite values of `v`, widened a little (and made non-empty).
fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.06).max(1e-9 * lo.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// One panel: a result over the varied key.
pub struct Panel {
    /// The result's column name (with its unit).
    pub y_label: String,
    /// (value of the key, result) per point; NaN results are left out.
    pub points: Vec<(f64, f64)>,
}

/// Panels stacked over one varied key `x_label` (logarithmic if `log_x`).
pub fn panels(
    title: &str,
    x_label: &str,
    log_x: bool,
    panels: &[Panel],
    width: u32,
    height: u32,
) -> RgbaImage {
    let mut rgb = vec![255u8; (width * height * 3) as usize];
    let _ = draw_panels(&mut rgb, (width, height), title, x_label, log_x, panels);
    to_rgba(&rgb, width, height)
}

fn draw_panels<'a>(
    rgb: &'a mut [u8],
    size: (u32, u32),
    title: &str,
    x_label: &str,
    log_x: bool,
    panels: &[Panel],
) -> DrawResult<'a> {
    let text = register_font();
    let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    root.fill(&WHITE)?;
    let root = if text {
        root.titled(title, ("sans-serif", 18))?
    } else {
        root
    };
    let areas = root.split_evenly((panels.len().max(1), 1));
    let colors = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
    ];
    for (i, (panel, area)) in panels.iter().zip(&areas).enumerate() {
        // A logarithmic axis is padded by a factor: padded linearly, a span of decades would
        // start below zero and fall back to a linear axis.
        let (x0, x1) = if log_x && panel.points.iter().all(|p| p.0 > 0.0) {
            let (lo, hi) = range(panel.points.iter().map(|p| p.0.ln()));
            (lo.exp(), hi.exp())
        } else {
            range(panel.points.iter().map(|p| p.0))
        };
        let (y0, y1) = range(panel.points.iter().map(|p| p.1));
        let mut builder = ChartBuilder::on(area);
        builder
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(64);
        let color = colors[i % colors.len()];
        let pts: Vec<(f64, f64)> = panel
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect();
        macro_rules! body {
            ($chart:expr) => {{
                let mut chart = $chart;
                let mut mesh = chart.configure_mesh();
                mesh.x_desc(x_label)
                    .y_desc(panel.y_label.as_str())
                    .light_line_style(RGBColor(235, 235, 235));
                if !text {
                    mesh.disable_x_axis().disable_y_axis();
                }
                mesh.draw()?;
                chart.draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))?;
                chart.draw_series(pts.iter().map(|p| Circle::new(*p, 3, color.filled())))?;
            }};
        }
        if log_x && x0 > 0.0 {
            body!(builder.build_cartesian_2d((x0..x1).log_scale(), y0..y1)?);
        } else {
            body!(builder.build_cartesian_2d(x0..x1, y0..y1)?);
        }
    }
    root.present()?;
    Ok(())
}

/// A heat map of `z[j][i]` (NaN: grey) over the grid `xs` × `ys` of two varied keys.
pub struct HeatMap<'a> {
    /// Title.
    pub title: &'a str,
    /// First key (x) and its values.
    pub x_label: &'a str,
    /// Values of x.
    pub xs: &'a [f64],
    /// Second key (y).
    pub y_label: &'a str,
    /// Values of y.
    pub ys: &'a [f64],
    /// The result at `(xs[i], ys[j])` as `z[j][i]`.
    pub z: &'a [Vec<f64>],
    /// The result's name and unit.
    pub z_label: &'a str,
}

/// Viridis-like colour at t in 0…1.
fn ramp(t: f64) -> RGBColor {
    let stops = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = t.clamp(0.0, 1.0) * (stops.len() - 1) as f64;
    let i = (t as usize).min(stops.len() - 2);
    let f = t - i as f64;
    let (a, b) = (stops[i], stops[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

impl HeatMap<'_> {
    /// Draws the map with its colour bar at `width`×`height` px.
    pub fn draw(&self, width: u32, height: u32) -> RgbaImage {
        let mut rgb = vec![255u8; (width * height * 3) as usize];
        let _ = self.draw_into(&mut rgb, (width, height));
        to_rgba(&rgb, width, height)
    }

    fn draw_into<'a>(&self, rgb: &'a mut [u8], size: (u32, u32)) -> DrawResult<'a> {
        let text = register_font();
        let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
        root.fill(&WHITE)?;
        let (map, bar) = root.split_horizontally(size.0.saturating_sub(110));
        let (nx, ny) = (self.xs.len(), self.ys.len());
        let (zlo, zhi) = range(self.z.iter().flatten().copied());
        let mut builder = ChartBuilder::on(&map);
        builder
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70);
        if text {
            builder.caption(self.title, ("sans-serif", 18));
        }
        let mut chart =
            // A segmented range a..b has b − a + 1 segments.
            builder.build_cartesian_2d(
                (0..nx.saturating_sub(1)).into_segmented(),
                (0..ny.saturating_sub(1)).into_segmented(),
            )?;
        let (xs, ys) = (self.xs, self.ys);
        let label = |values: &[f64], s: &SegmentValue<usize>| match s {
            SegmentValue::CenterOf(i) => {
                values.get(*i).map_or(String::new(), |v| format!("{v:.3}"))
            }
            _ => String::new(),
        };
        let x_fmt = |s: &SegmentValue<usize>| label(xs, s);
        let y_fmt = |s: &SegmentValue<usize>| label(ys, s);
        let mut mesh = chart.configure_mesh();
        mesh.disable_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .x_labels(nx.min(12))
            .y_labels(ny.min(12))
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt);
        if !text {
            mesh.disable_x_axis().disable_y_axis();
        }
        mesh.draw()?;
        chart.draw_series((0..ny).flat_map(|j| {
            (0..nx).map(move |i| {
                let z = self
                    .z
                    .get(j)
                    .and_then(|r| r.get(i))
                    .copied()
                    .unwrap_or(f64::NAN);
                let color = if z.is_finite() {
                    ramp((z - zlo) / (zhi - zlo))
                } else {
                    RGBColor(200, 200, 200)
                };
                Rectangle::new(
                    [
                        (SegmentValue::Exact(i), SegmentValue::Exact(j)),
                        (SegmentValue::Exact(i + 1), SegmentValue::Exact(j + 1)),
                    ],
                    color.filled(),
                )
            })
        }))?;
        // The colour bar with the result's range.
        let mut cb = ChartBuilder::on(&bar);
        cb.margin_top(40)
            .margin_bottom(52)
            .margin_right(8)
            .y_label_area_size(56);
        let mut cbar = cb.build_cartesian_2d(0.0..1.0, zlo..zhi)?;
        let mut cmesh = cbar.configure_mesh();
        cmesh
            .disable_mesh()
            .disable_x_axis()
            .y_desc(self.z_label)
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 14));
        if !text {
            cmesh.disable_y_axis();
        }
        cmesh.draw()?;
        let steps = 64;
        cbar.draw_series((0..steps).map(|k| {
            let (a, b) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
            Rectangle::new(
                [(0.0, zlo + a * (zhi - zlo)), (1.0, zlo + b * (zhi - zlo))],
                ramp((a + b) / 2.0).filled(),
            )
        }))?;
        root.present()?;
        Ok(())
    }
}

/// Morris screening of one result: μ* against σ, a labelled point per key.
pub fn mu_sigma(title: &str, points: &[(String, f64, f64)], width: u32, height: u32) -> RgbaImage {
    let mut rgb = vec![255u8; (width * height * 3) as usize];
    let _ = draw_mu_sigma(&mut rgb, (width, height), title, points);
    to_rgba(&rgb, width, height)
}

fn draw_mu_sigma<'a>(
    rgb: &'a mut [u8],
    size: (u32, u32),
    title: &str,
    points: &[(String, f64, f64)],
) -> DrawResult<'a> {
    let text = register_font();
    let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    root.fill(&WHITE)?;
    let (_, x1) = range(points.iter().map(|p| p.1).chain([0.0]));
    let (_, y1) = range(points.iter().map(|p| p.2).chain([0.0]));
    let (x1, y1) = (x1 * 1.25, y1 * 1.15);
    let mut builder = ChartBuilder::on(&root);
    builder
        .margin(14)
        .x_label_area_size(40)
        .y_label_area_size(64);
    if text {
        builder.caption(title, ("sans-serif", 18));
    }
    let mut chart = builder.build_cartesian_2d(0.0..x1, 0.0..y1)?;
    let mut mesh = chart.configure_mesh();
    mesh.x_desc("μ* (mean |elementary effect|, per unit range)")
        .y_desc("σ of the effects")
        .light_line_style(RGBColor(235, 235, 235));
    if !text {
        mesh.disable_x_axis().disable_y_axis();
    }
    mesh.draw()?;
    let color = RGBColor(31, 119, 180);
    let pts: Vec<(f64, f64)> = points
        .iter()
        .map(|p| (p.1, if p.2.is_finite() { p.2 } else { 0.0 }))
        .collect();
    chart.draw_series(pts.iter().map(|p| Circle::new(*p, 5, color.filled())))?;
    if text {
        chart.draw_series(points.iter().zip(&pts).map(|(p, xy)| {
            Text::new(
                format!(" {}", p.0),
                *xy,
                ("sans-serif", 13).into_font().color(&BLACK),
            )
        }))?;
    }
    root.present()?;
    Ok(())
}

/// One result's Sobol indices: per key, a bar of S1 and one of ST with their half-widths.
pub struct SobolBars<'a> {
    /// The caption.
    pub title: &'a str,
    /// The varied keys.
    pub keys: &'a [String],
    /// First-order indices and their half-widths, per key.
    pub s1: (&'a [f64], &'a [f64]),
    /// Total indices and their half-widths, per key.
    pub st: (&'a [f64], &'a [f64]),
}

impl SobolBars<'_> {
    /// The chart as an image of `width` × `height` pixels.
    pub fn draw(&self, width: u32, height: u32) -> RgbaImage {
        let mut rgb = vec![255u8; (width * height * 3) as usize];
        let _ = self.draw_into(&mut rgb, (width, height));
        to_rgba(&rgb, width, height)
    }

    fn draw_into<'a>(&self, rgb: &'a mut [u8], size: (u32, u32)) -> DrawResult<'a> {
        let text = register_font();
        let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
        root.fill(&WHITE)?;
        let d = self.keys.len().max(1);
        let top = self
            .st
            .0
            .iter()
            .zip(self.st.1)
            .chain(self.s1.0.iter().zip(self.s1.1))
            .map(|(v, c)| v + c)
            .filter(|v| v.is_finite())
            .fold(1.0f64, f64::max)
            * 1.08;
        let bottom = self
            .s1
            .0
            .iter()
            .zip(self.s1.1)
            .map(|(v, c)| v - c)
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::min)
            .max(-0.5);
        let mut builder = ChartBuilder::on(&root);
        builder
            .margin(14)
            .x_label_area_size(if text { 40 } else { 8 })
            .y_label_area_size(56);
        if text {
            builder.caption(self.title, ("sans-serif", 18));
        }
        let mut chart = builder.build_cartesian_2d(-0.5..d as f64 - 0.5, bottom..top)?;
        let keys = self.keys;
        // Whole keys where they fit under their bars (about 7 px a character at 13 px type),
        // else without their table (`flap.counterweight_mass_kg` → `counterweight_mass_kg`).
        let room = f64::from(size.0) * 0.9 / d as f64;
        let longest = keys.iter().map(|k| k.chars().count()).max().unwrap_or(0);
        let whole = (longest as f64) * 7.0 <= room;
        let key_label = |x: &f64| {
            let j = x.round();
            if (x - j).abs() < 1e-6 && j >= 0.0 && (j as usize) < keys.len() {
                let k = &keys[j as usize];
                if whole {
                    k.clone()
                } else {
                    k.split_once('.')
                        .map_or(k.as_str(), |(_, rest)| rest)
                        .to_string()
                }
            } else {
                String::new()
            }
        };
        let mut mesh = chart.configure_mesh();
        mesh.disable_x_mesh()
            .x_labels(4 * d + 1)
            .x_label_formatter(&key_label)
            .y_desc("share of the variance")
            .light_line_style(RGBColor(235, 235, 235));
        if !text {
            mesh.disable_x_axis().disable_y_axis();
        }
        mesh.draw()?;
        let colours = [RGBColor(31, 119, 180), RGBColor(255, 127, 14)];
        let width = 0.36;
        for (series, ((values, half), colour)) in [self.s1, self.st].iter().zip(colours).enumerate()
        {
            let offset = if series == 0 {
                -width / 2.0
            } else {
                width / 2.0
            };
            let bars = values.iter().enumerate().map(|(j, v)| {
                let x = j as f64 + offset;
                let v = if v.is_finite() { *v } else { 0.0 };
                Rectangle::new(
                    [(x - width / 2.0, 0.0), (x + width / 2.0, v)],
                    colour.filled(),
                )
            });
            let drawn = chart.draw_series(bars)?;
            if text {
                drawn
                    .label(if series == 0 {
                        "S1 (first order)"
                    } else {
                        "ST (total)"
                    })
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 5), (x + 14, y + 5)], colour.filled())
                    });
            }
            chart.draw_series(
                values
                    .iter()
                    .zip(half.iter())
                    .enumerate()
                    .filter(|(_, (v, c))| v.is_finite() && c.is_finite())
                    .map(|(j, (v, c))| {
                        let x = j as f64 + offset;
                        PathElement::new(vec![(x, v - c), (x, v + c)], BLACK.stroke_width(2))
                    }),
            )?;
        }
        if text {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(200, 200, 200))
                .draw()?;
        }
        root.present()?;
        Ok(())
    }
}

/// A fit: the measured samples, the start and the fitted model over time, and the residuals
/// (fitted − measured) below. `curves`: (t s, measured °, fitted °, start °) per sample.
pub fn fit_chart(curves: &[(f64, f64, f64, f64)], width: u32, height: u32) -> RgbaImage {
    fit_chart_titled(
        curves,
        "measured, start and fitted flap angle",
        width,
        height,
    )
}

/// [`fit_chart`] with its own caption (one panel per recording of a joint fit).
pub fn fit_chart_titled(
    curves: &[(f64, f64, f64, f64)],
    title: &str,
    width: u32,
    height: u32,
) -> RgbaImage {
    let mut rgb = vec![255u8; (width * height * 3) as usize];
    let _ = draw_fit(&mut rgb, (width, height), curves, title);
    to_rgba(&rgb, width, height)
}

/// Panels one above the other, in one image as wide as the widest.
pub fn stack_vertically(panels: &[RgbaImage]) -> RgbaImage {
    let width = panels.iter().map(RgbaImage::width).max().unwrap_or(1);
    let height = panels.iter().map(RgbaImage::height).sum::<u32>().max(1);
    let mut out = RgbaImage::from_pixel(width, height, image::Rgba([255, 255, 255, 255]));
    let mut y = 0;
    for p in panels {
        image::imageops::replace(&mut out, p, 0, i64::from(y));
        y += p.height();
    }
    out
}

fn draw_fit<'a>(
    rgb: &'a mut [u8],
    size: (u32, u32),
    c: &[(f64, f64, f64, f64)],
    title: &str,
) -> DrawResult<'a> {
    let text = register_font();
    let root = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(size.1 * 2 / 3);
    let (t0, t1) = range(c.iter().map(|p| p.0));
    let (y0, y1) = range(c.iter().flat_map(|p| [p.1, p.2, p.3]));
    let mut builder = ChartBuilder::on(&top);
    builder
        .margin(12)
        .x_label_area_size(30)
        .y_label_area_size(60);
    if text {
        builder.caption(title, ("sans-serif", 18));
    }
    let mut chart = builder.build_cartesian_2d(t0..t1, y0..y1)?;
    let mut mesh = chart.configure_mesh();
    mesh.y_desc("flap angle, °")
        .light_line_style(RGBColor(235, 235, 235));
    if !text {
        mesh.disable_x_axis().disable_y_axis();
    }
    mesh.draw()?;
    let grey = RGBColor(120, 120, 120);
    let start = RGBColor(230, 140, 30);
    let fitted = RGBColor(31, 119, 180);
    let measured =
        chart.draw_series(c.iter().map(|p| Circle::new((p.0, p.1), 1, grey.filled())))?;
    if text {
        measured
            .label("measured")
            .legend(move |(x, y)| Circle::new((x + 10, y), 3, grey.filled()));
    }
    let start_line = chart.draw_series(LineSeries::new(
        c.iter().map(|p| (p.0, p.3)),
        start.stroke_width(1),
    ))?;
    if text {
        start_line
            .label("model at the start values")
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], start.stroke_width(2)));
    }
    let fitted_line = chart.draw_series(LineSeries::new(
        c.iter().map(|p| (p.0, p.2)),
        fitted.stroke_width(2),
    ))?;
    if text {
        fitted_line
            .label("fitted model")
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], fitted.stroke_width(3)));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(200, 200, 200))
            .label_font(("sans-serif", 13))
            .draw()?;
    }
    let (r0, r1) = range(c.iter().map(|p| p.2 - p.1));
    let mut rb = ChartBuilder::on(&bottom);
    rb.margin(12).x_label_area_size(36).y_label_area_size(60);
    let mut res = rb.build_cartesian_2d(t0..t1, r0..r1)?;
    let mut rmesh = res.configure_mesh();
    rmesh
        .x_desc("recording time, s")
        .y_desc("residual, °")
        .light_line_style(RGBColor(235, 235, 235));
    if !text {
        rmesh.disable_x_axis().disable_y_axis();
    }
    rmesh.draw()?;
    res.draw_series(
        c.iter()
            .map(|p| Circle::new((p.0, p.2 - p.1), 1, fitted.filled())),
    )?;
    root.present()?;
    Ok(())
}
