//! The presets panel: the paper's five cases and loading/saving a preset file.
use egui::{RichText, Ui};

use super::super::state::{LabState, PAPER_FREQUENCIES_HZ};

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
    ui.label(
        RichText::new("or drop a .toml preset onto the window")
            .small()
            .weak(),
    );
}
