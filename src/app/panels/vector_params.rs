//! The vector parameters in "Advanced": the actuator's element lengths, which elements carry
//! an MFC layer, and the two clamp positions — validated with the whole preset like the
//! scalars, the reason shown beside the field when a value is refused.

use crate::i18n::{tr, tr_args};
use egui::{Color32, RichText, Ui};

use super::super::state::LabState;
use super::widgets::{fmt, number_field};

/// Preset key of the element lengths (also the key of its typed entry).
pub const LENGTHS_KEY: &str = "actuator.element_lengths_m";
/// Preset key of the active-element flags.
pub const ACTIVE_KEY: &str = "actuator.element_active";

/// Parses a typed list of lengths in millimetres ("12, 30.5 8" or "12; 30,5; 8" with decimal
/// commas) into metres.
pub fn parse_lengths_mm(text: &str) -> Result<Vec<f64>, String> {
    let separators: &[char] = if text.contains(';') {
        &[';']
    } else {
        &[',', ' ']
    };
    let mut out = Vec::new();
    for part in text
        .split(separators)
        .map(str::trim)
        .filter(|p| !p.is_empty())
    {
        let v: f64 = part
            .replace(',', ".")
            .parse()
            .map_err(|_| tr_args("not-a-number", &[("text", part.to_string())]))?;
        out.push(v * 1e-3);
    }
    if out.is_empty() {
        return Err(tr("vector-no-length"));
    }
    Ok(out)
}

fn lengths_text(lengths_m: &[f64]) -> String {
    lengths_m
        .iter()
        .map(|l| fmt(l * 1e3))
        .collect::<Vec<_>>()
        .join(", ")
}

fn error_label(ui: &mut Ui, s: &LabState, key: &str) {
    if let Some((_, Some(err))) = s.entries.get(key) {
        ui.label(
            RichText::new(err)
                .color(Color32::from_rgb(230, 80, 70))
                .small(),
        );
    }
}

/// A clamp coordinate: (preset key, message ID of its label, value m, setter taking mm).
type ClampField = (
    &'static str,
    &'static str,
    f64,
    fn(&mut crate::model::Preset, f64),
);

/// The element lengths (mm, a list), the active flags (one checkbox per element) and the clamps.
pub fn vector_params_ui(ui: &mut Ui, s: &mut LabState) {
    ui.label(RichText::new(tr("vector-elements")).strong());
    let lengths = s.preset.actuator.element_lengths_m.clone();
    ui.horizontal(|ui| {
        let label = ui.label(tr("vector-lengths"));
        let id = ui.scope_id().with(LENGTHS_KEY);
        let entry = s
            .entries
            .entry(LENGTHS_KEY.to_string())
            .or_insert_with(|| (lengths_text(&lengths), None));
        if entry.1.is_none() && !ui.memory(|m| m.has_focus(id)) {
            entry.0 = lengths_text(&lengths);
        }
        let response = ui
            .add(
                egui::TextEdit::singleline(&mut entry.0)
                    .id(id)
                    .desired_width(200.0),
            )
            .labelled_by(label.id);
        let commit = response.lost_focus()
            || (response.has_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)));
        if commit {
            let text = entry.0.clone();
            let outcome = parse_lengths_mm(&text).and_then(|new| {
                s.apply(|p| {
                    // A changed count keeps the flags of the elements that remain; new ones are passive.
                    p.actuator.element_active.resize(new.len(), false);
                    p.actuator.element_lengths_m = new;
                })
            });
            s.entries.entry(LENGTHS_KEY.to_string()).or_default().1 = outcome.err();
        }
    });
    error_label(ui, s, LENGTHS_KEY);
    ui.horizontal_wrapped(|ui| {
        ui.label(tr("vector-mfc-on"));
        let active = s.preset.actuator.element_active.clone();
        for (j, &on) in active.iter().enumerate() {
            let mut flag = on;
            if ui.checkbox(&mut flag, format!("{}", j + 1)).changed() {
                let outcome = s.apply(|p| p.actuator.element_active[j] = flag);
                s.entries.entry(ACTIVE_KEY.to_string()).or_default().1 = outcome.err();
            }
        }
    });
    error_label(ui, s, ACTIVE_KEY);
    ui.label(RichText::new(tr("vector-clamps")).strong());
    egui::Grid::new("clamps").num_columns(2).show(ui, |ui| {
        let g = s.preset.geometry.clone();
        let fields: [ClampField; 4] = [
            (
                "geometry.frame_clamp_m[0]",
                "vector-a0-x",
                g.frame_clamp_m[0],
                |p, v| p.geometry.frame_clamp_m[0] = v * 1e-3,
            ),
            (
                "geometry.frame_clamp_m[1]",
                "vector-a0-y",
                g.frame_clamp_m[1],
                |p, v| p.geometry.frame_clamp_m[1] = v * 1e-3,
            ),
            (
                "geometry.flap_clamp_m[0]",
                "vector-b-x",
                g.flap_clamp_m[0],
                |p, v| p.geometry.flap_clamp_m[0] = v * 1e-3,
            ),
            (
                "geometry.flap_clamp_m[1]",
                "vector-b-y",
                g.flap_clamp_m[1],
                |p, v| p.geometry.flap_clamp_m[1] = v * 1e-3,
            ),
        ];
        for (key, label, value_m, set) in fields {
            let label = tr(label);
            ui.horizontal(|ui| number_field(ui, s, key, &label, value_m * 1e3, set));
            ui.end_row();
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_are_read_in_millimetres_with_commas_spaces_or_semicolons() {
        assert_eq!(
            parse_lengths_mm("10, 20 30").unwrap(),
            vec![0.01, 0.02, 0.03]
        );
        assert_eq!(parse_lengths_mm("1,5; 2").unwrap(), vec![0.0015, 0.002]);
        assert!(
            parse_lengths_mm("10, x")
                .unwrap_err()
                .contains("'x' is not a number")
        );
        assert!(parse_lengths_mm("  ").is_err());
    }
}
