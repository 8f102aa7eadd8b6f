//! The presets panel: the paper's five cases and loading/saving a preset file.
use egui::{RichText, Ui};

use super::super::file_dialog::{DialogPurpose, UNAVAILABLE, native_dialog_available};
use super::super::state::{LabState, PAPER_FREQUENCIES_HZ};

/// A button that opens a native file dialog: disabled, saying why, where none can appear or
/// while one is open.
pub fn dialog_button(ui: &mut Ui, s: &LabState, text: &str) -> egui::Response {
    let available = native_dialog_available();
    let button = ui.add_enabled(available && !s.dialogs.is_open(), egui::Button::new(text));
    if available {
        button.on_hover_text("native file dialog")
    } else {
        button.on_disabled_hover_text(UNAVAILABLE)
    }
}

/// The paper's five cases, and loading/saving preset files.
pub fn presets_ui(ui: &mut Ui, s: &mut LabState) {
    ui.label("The paper's cases (750 V, 5 cycles):");
    ui.horizontal_wrapped(|ui| {
        for f in PAPER_FREQUENCIES_HZ {
            if ui.button(format!("{f} Hz")).clicked() {
                s.paper_case(f);
            }
        }
    });
    ui.horizontal(|ui| {
        let l = ui.label("file");
        ui.add(egui::TextEdit::singleline(&mut s.preset_path).desired_width(150.0))
            .labelled_by(l.id);
        if ui.button("Load").clicked() {
            let path = std::path::PathBuf::from(s.preset_path.trim());
            s.load_preset(&path);
        }
        if ui.button("Save").clicked() {
            let path = std::path::PathBuf::from(s.preset_path.trim());
            s.save_preset(&path);
        }
    });
    ui.horizontal(|ui| {
        let start = std::path::PathBuf::from(s.preset_path.trim());
        if dialog_button(ui, s, "Open…").clicked() {
            s.dialogs
                .open(DialogPurpose::LoadPreset, &start, ui.ctx().clone());
        }
        if dialog_button(ui, s, "Save as…").clicked() {
            s.dialogs
                .open(DialogPurpose::SavePreset, &start, ui.ctx().clone());
        }
    });
    ui.label(
        RichText::new("or drop a .toml preset onto the window")
            .small()
            .weak(),
    );
}
