//! The presets panel: the paper's five cases and loading/saving a preset file.
use egui::{RichText, Ui};

use super::super::file_dialog::{DialogPurpose, native_dialog_available, unavailable};
use super::super::state::{LabState, PAPER_FREQUENCIES_HZ};
use crate::i18n::{shortest, tr};

/// A button that opens a native file dialog: disabled, saying why, where none can appear or
/// while one is open.
pub fn dialog_button(ui: &mut Ui, s: &LabState, text: &str) -> egui::Response {
    let available = native_dialog_available();
    let button = ui.add_enabled(available && !s.dialogs.is_open(), egui::Button::new(text));
    if available {
        button.on_hover_text(tr("presets-native-dialog"))
    } else {
        button.on_disabled_hover_text(unavailable())
    }
}

/// The paper's five cases, and loading/saving preset files.
pub fn presets_ui(ui: &mut Ui, s: &mut LabState) {
    ui.label(tr("presets-paper-cases"));
    ui.horizontal_wrapped(|ui| {
        for f in PAPER_FREQUENCIES_HZ {
            if ui.button(format!("{} Hz", shortest(f))).clicked() {
                s.paper_case(f);
            }
        }
    });
    ui.horizontal_wrapped(|ui| {
        let l = ui.label(tr("presets-file"));
        ui.add(egui::TextEdit::singleline(&mut s.preset_path).desired_width(150.0))
            .labelled_by(l.id);
        if ui.button(tr("presets-load")).clicked() {
            let path = std::path::PathBuf::from(s.preset_path.trim());
            s.load_preset(&path);
        }
        if ui.button(tr("presets-save")).clicked() {
            let path = std::path::PathBuf::from(s.preset_path.trim());
            s.save_preset(&path);
        }
    });
    ui.horizontal_wrapped(|ui| {
        let start = std::path::PathBuf::from(s.preset_path.trim());
        if dialog_button(ui, s, &tr("presets-open")).clicked() {
            s.dialogs
                .open(DialogPurpose::LoadPreset, &start, ui.ctx().clone());
        }
        if dialog_button(ui, s, &tr("presets-save-as")).clicked() {
            s.dialogs
                .open(DialogPurpose::SavePreset, &start, ui.ctx().clone());
        }
    });
    ui.label(RichText::new(tr("presets-drop")).small().weak());
}
