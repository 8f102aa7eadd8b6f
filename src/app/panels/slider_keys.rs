//! Sliders driven from the keyboard as PhET's are: an arrow key moves the handle a fiftieth of
//! the rail, with Shift held a five-hundredth. (egui's own arrow step is one point of the rail,
//! so it depends on the slider's width, and it has no fine step.)

use std::ops::RangeInclusive;

use egui::emath::Numeric;
use egui::{Key, Response, Slider, Ui};

/// The share of the rail an arrow key moves the handle.
pub const ARROW_STEP: f64 = 0.02;
/// The share of the rail an arrow key moves the handle with Shift held.
pub const FINE_ARROW_STEP: f64 = 0.002;

/// Adds a slider for `value` over `range` (a logarithmic rail if `logarithmic`) named `text`,
/// its number followed by `suffix`, set up further by `configure` (a step, …); its arrow keys
/// move it by [`ARROW_STEP`] of the rail, or [`FINE_ARROW_STEP`] with Shift, and its response
/// says `changed` for those too. The rail gives way (down to [`MIN_RAIL_PT`]) so that rail,
/// number and name fit the width there is: a longer language or a larger type is not cut.
pub fn keyed_slider<N: Numeric>(
    ui: &mut Ui,
    value: &mut N,
    range: RangeInclusive<N>,
    logarithmic: bool,
    text: impl Into<String>,
    suffix: &str,
    configure: impl for<'a> FnOnce(Slider<'a>) -> Slider<'a>,
) -> Response {
    let text: String = text.into();
    let before = value.to_f64();
    let rail = range.start().to_f64()..=range.end().to_f64();
    let slider = localized(
        Slider::new(value, range)
            .logarithmic(logarithmic)
            .suffix(suffix)
            .text(text.as_str()),
    );
    let rail_pt = rail_width(ui, before, &text, suffix);
    let mut response = ui
        .scope(|ui| {
            ui.spacing_mut().slider_width = rail_pt;
            ui.add(configure(slider))
        })
        .inner;
    if response.has_focus() {
        let (presses, fine) = ui.input(|i| {
            (
                i.num_presses(Key::ArrowRight) as f64 - i.num_presses(Key::ArrowLeft) as f64,
                i.modifiers.shift,
            )
        });
        if presses != 0.0 {
            let share = presses * if fine { FINE_ARROW_STEP } else { ARROW_STEP };
            *value = N::from_f64(along_rail(before, &rail, logarithmic, share));
            response.mark_changed();
        }
    }
    response
}

/// `slider` showing and taking its number with the language's decimal mark.
pub fn localized(slider: Slider<'_>) -> Slider<'_> {
    if !crate::i18n::language().decimal_comma() {
        return slider;
    }
    slider
        .custom_formatter(comma_format)
        .custom_parser(comma_parse)
}

/// A number field showing and taking its number with the language's decimal mark.
pub fn localized_drag(drag: egui::DragValue<'_>) -> egui::DragValue<'_> {
    if !crate::i18n::language().decimal_comma() {
        return drag;
    }
    drag.custom_formatter(comma_format)
        .custom_parser(comma_parse)
}

/// A number as egui writes it, with a decimal comma.
fn comma_format(v: f64, decimals: RangeInclusive<usize>) -> String {
    egui::emath::format_with_decimals_in_range(v, decimals).replace('.', ",")
}

/// A typed number with a decimal comma (or point).
fn comma_parse(text: &str) -> Option<f64> {
    crate::i18n::parse_number(text).ok()
}

/// The narrowest rail a slider keeps, points.
pub const MIN_RAIL_PT: f32 = 40.0;

/// The rail's width, points: the style's, or less so that the number (`value` with `suffix`,
/// as wide as three decimals make it) and the name `text` fit beside it.
fn rail_width(ui: &Ui, value: f64, text: &str, suffix: &str) -> f32 {
    let width_of = |t: String| {
        egui::WidgetText::from(t)
            .into_galley(
                ui,
                Some(egui::TextWrapMode::Extend),
                f32::INFINITY,
                egui::TextStyle::Body,
            )
            .size()
            .x
    };
    let spacing = ui.spacing();
    let number = width_of(format!("{value:.3}{suffix}")) + 2.0 * spacing.button_padding.x;
    let name = width_of(text.to_string());
    let rest = number.max(spacing.interact_size.x) + name + 2.0 * spacing.item_spacing.x;
    (ui.available_width() - rest).clamp(MIN_RAIL_PT, spacing.slider_width.max(MIN_RAIL_PT))
}

/// `value` moved by `share` of the rail `range` (of its logarithm on a logarithmic rail of
/// positive bounds), kept on the rail.
pub fn along_rail(value: f64, range: &RangeInclusive<f64>, logarithmic: bool, share: f64) -> f64 {
    let (lo, hi) = (*range.start(), *range.end());
    let log = logarithmic && lo > 0.0;
    let to = |x: f64| if log { x.ln() } else { x };
    let from = |p: f64| if log { p.exp() } else { p };
    let p = to(value.clamp(lo, hi)) + share * (to(hi) - to(lo));
    from(p).clamp(lo, hi)
}

#[cfg(test)]
mod tests {
    use super::along_rail;

    #[test]
    fn a_step_is_a_share_of_the_rail_or_of_its_logarithm() {
        assert_eq!(along_rail(750.0, &(0.0..=1500.0), false, 0.02), 780.0);
        assert_eq!(along_rail(1490.0, &(0.0..=1500.0), false, 0.02), 1500.0);
        let f = along_rail(1.0, &(0.05..=50.0), true, 0.002);
        assert!((f - 1000f64.powf(0.002)).abs() < 1e-12, "{f}");
    }
}
