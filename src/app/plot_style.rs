//! One look for every plot of the window, chosen for what a software rasteriser charges: no
//! filled plot background (the panel's clear colour shows through), grid lines no closer than
//! 32 px (egui_plot's default fades a full-width line in every 8 px), and lines reduced to what
//! the screen can show — the visible part, a min/max pair per pixel column. (Simplifying
//! further, to long segments, was tried: without feathering egui draws long steep segments as
//! dotted slivers.) On a GPU these cost nothing either way; on lavapipe they are most of the
//! frame.

use egui_plot::{Line, Plot, PlotPoints, PlotUi};

use crate::view::decimate::min_max_per_column;

/// The colour of the text that names the pinned run B (its lines keep their series' colours).
pub const GHOST_COLOR: egui::Color32 = egui::Color32::from_rgb(40, 90, 220);

/// The colour of series `i` of a plot: egui_plot's own sequence (golden-ratio hues), fixed so
/// that a pinned run's dashed line has the colour of the current run's line it is compared with.
pub fn series_color(i: usize) -> egui::Color32 {
    let golden_ratio = (5.0_f32.sqrt() - 1.0) / 2.0;
    let h = i as f32 * golden_ratio;
    egui::epaint::Hsva::new(h, 0.85, 0.5, 1.0).into()
}

/// Closest grid spacing, px.
pub const MIN_GRID_SPACING_PX: f32 = 32.0;

/// A plot with the window's look, `height` points tall.
pub fn lab_plot(id: &str, height: f32) -> Plot<'static> {
    Plot::new(id.to_string())
        .height(height)
        .show_background(false)
        .grid_spacing(egui::Rangef::new(MIN_GRID_SPACING_PX, 300.0))
}

/// The points of `points` (x ascending) worth drawing in the plot as it was last shown: the
/// visible x range with one point beyond each side (all of it while the plot fits its x range
/// to the data), and a min/max pair per pixel column.
pub fn screen_points(plot: &PlotUi<'_>, points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let t = plot.transform();
    // While the plot fits its x range to the data, all of it is visible: cutting to the last
    // frame's range would keep the plot from ever growing to the whole record.
    let visible = if plot.auto_bounds().x {
        points
    } else {
        let bounds = t.bounds();
        let (x0, x1) = (bounds.min()[0], bounds.max()[0]);
        let from = points.partition_point(|p| p[0] < x0).saturating_sub(1);
        let to = (points.partition_point(|p| p[0] <= x1) + 1).min(points.len());
        &points[from.min(to)..to]
    };
    let ppp = f64::from(plot.ctx().pixels_per_point());
    let columns = (f64::from(t.frame().width()) * ppp).max(16.0) as usize;
    min_max_per_column(visible, columns)
}

/// A named line of `points` (x ascending), reduced to what `plot` can show.
pub fn screen_line(plot: &PlotUi<'_>, name: &str, points: &[[f64; 2]]) -> Line<'static> {
    Line::new(
        name.to_string(),
        PlotPoints::from(screen_points(plot, points)),
    )
}
