//! Reusable widgets of the panels: a typed number field validated against the preset, the
//! number format, and reporting a refused change.

use egui::{Color32, RichText, Ui};

use super::super::state::LabState;
use crate::i18n::tr_args;
use crate::model::Preset;

/// `v` as a typed field shows it: shortest, an exponent outside 1e-3 … 1e6, the language's
/// decimal mark.
pub fn fmt(v: f64) -> String {
    let text = if v != 0.0 && (v.abs() < 1e-3 || v.abs() >= 1e6) {
        format!("{v:e}")
    } else {
        format!("{v}")
    };
    crate::i18n::decimal_mark(text)
}

/// A typed-in number for `key`: applied when Enter is pressed or the field loses focus, if the
/// whole preset stays valid; otherwise the reason is shown beside it.
pub fn number_field(
    ui: &mut Ui,
    s: &mut LabState,
    key: &str,
    label: &str,
    value: f64,
    set: fn(&mut Preset, f64),
) {
    let label = ui.label(label);
    let entry = s
        .entries
        .entry(key.to_string())
        .or_insert_with(|| (fmt(value), None));
    if entry.1.is_none() && !ui.memory(|m| m.has_focus(ui.scope_id().with(key))) {
        entry.0 = fmt(value);
    }
    let response = ui
        .add(
            egui::TextEdit::singleline(&mut entry.0)
                .id(ui.scope_id().with(key))
                .desired_width(96.0),
        )
        .labelled_by(label.id);
    let commit = response.lost_focus()
        || (response.has_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)));
    if commit {
        let text = entry.0.trim().replace(',', ".");
        let outcome = match text.parse::<f64>() {
            Err(_) => Err(tr_args(
                "not-a-number",
                &[("text", entry.0.trim().to_string())],
            )),
            Ok(v) => s.apply(|p| set(p, v)),
        };
        let entry = s.entries.entry(key.to_string()).or_default();
        entry.1 = outcome.err();
        if entry.1.is_none()
            && let Ok(v) = text.parse::<f64>()
        {
            entry.0 = fmt(v);
        }
    }
    if let Some((_, Some(err))) = s.entries.get(key) {
        ui.label(
            RichText::new(err)
                .color(Color32::from_rgb(230, 80, 70))
                .small(),
        );
    }
}

pub fn report(s: &mut LabState, result: Result<(), String>) {
    if let Err(e) = result {
        s.message = Some((e, true));
    }
}
