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

/// Grid steps in a 1-2-5 sequence, in data units: the finest is the first of 1, 2 or 5 × 10^k
/// at least `base_step_size` (the 32-px minimum), the other two coarser multiples of it. With
/// egui_plot's powers of ten alone, a 32-px minimum leaves a ±60° axis with a line and label
/// at 0 only (10° is 17 px there, the next power 170 px).
pub fn one_two_five_steps(base_step_size: f64) -> [f64; 3] {
    let base = base_step_size.abs().max(f64::MIN_POSITIVE);
    let decade = 10f64.powf(base.log10().floor());
    let m = base / decade;
    let steps = if m <= 1.0 {
        [1.0, 5.0, 10.0]
    } else if m <= 2.0 {
        [2.0, 10.0, 20.0]
    } else if m <= 5.0 {
        [5.0, 10.0, 50.0]
    } else {
        [10.0, 50.0, 100.0]
    };
    steps.map(|k| k * decade)
}

/// A plot with the window's look, `height` points tall.
pub fn lab_plot(id: &str, height: f32) -> Plot<'static> {
    let spacer =
        || egui_plot::uniform_grid_spacer(|input| one_two_five_steps(input.base_step_size));
    Plot::new(id.to_string())
        .height(height)
        .show_background(false)
        .grid_spacing(egui::Rangef::new(MIN_GRID_SPACING_PX, 300.0))
        .x_grid_spacer(spacer())
        .y_grid_spacer(spacer())
        .x_axis_formatter(|mark, _| tick_label(mark.value, mark.step_size))
        .y_axis_formatter(|mark, _| tick_label(mark.value, mark.step_size))
}

/// A tick's label with as many decimals as its grid step needs (0.5-steps read 9.5, 10.0,
/// 10.5, not 10, 10, 10), in the language's decimal mark.
pub fn tick_label(value: f64, step: f64) -> String {
    // 1 → 0 decimals, 0.5 and 0.1 → 1, 0.05 → 2.
    let decimals = if step > 0.0 && step.is_finite() {
        (-step.log10() - 1e-9).ceil().clamp(0.0, 6.0) as usize
    } else {
        0
    };
    crate::i18n::num(value, decimals)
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

#[cfg(test)]
mod tests {
    use super::one_two_five_steps;

    #[test]
    fn grid_steps_are_the_next_one_two_five_step_and_its_multiples() {
        let close =
            |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x / y - 1.0).abs() < 1e-12);
        // A ±60° axis 200 px tall: 32 px are 19.2°.
        assert!(close(one_two_five_steps(19.2), [20.0, 100.0, 200.0]));
        assert!(close(one_two_five_steps(0.6), [1.0, 5.0, 10.0]));
        assert!(close(one_two_five_steps(3.0), [5.0, 10.0, 50.0]));
        assert!(close(one_two_five_steps(1e-4), [1e-4, 5e-4, 1e-3]));
        for base in [1e-6, 0.0123, 0.7, 1.5, 42.0, 7.7e5] {
            let s = one_two_five_steps(base);
            assert!(
                s[0] >= base * (1.0 - 1e-12) && s[0] <= 2.5 * base,
                "{base}: {s:?}"
            );
            for k in [s[1] / s[0], s[2] / s[0]] {
                assert!((k - k.round()).abs() < 1e-9, "{base}: {s:?} not multiples");
            }
        }
    }
}
