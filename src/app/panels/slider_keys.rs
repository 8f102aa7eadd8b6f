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

/// Adds a slider for `value` over `range` (a logarithmic rail if `logarithmic`), set up
/// further by `configure` (suffix, text, …), whose arrow keys move it by [`ARROW_STEP`] of
/// the rail, or [`FINE_ARROW_STEP`] with Shift. Its response says `changed` for those too.
pub fn keyed_slider<N: Numeric>(
    ui: &mut Ui,
    value: &mut N,
    range: RangeInclusive<N>,
    logarithmic: bool,
    configure: impl for<'a> FnOnce(Slider<'a>) -> Slider<'a>,
) -> Response {
    let before = value.to_f64();
    let rail = range.start().to_f64()..=range.end().to_f64();
    let mut response = ui.add(configure(
        Slider::new(value, range).logarithmic(logarithmic),
    ));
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
