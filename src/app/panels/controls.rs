//! The left column's sections in order.
use egui::Ui;

use super::super::state::LabState;
use super::{excitation_ui, mechanism_ui, presets_ui};

/// Excitation, mechanism and presets as collapsible sections (the left panel's content).
pub fn controls_ui(ui: &mut Ui, s: &mut LabState) {
    egui::CollapsingHeader::new("Excitation")
        .default_open(true)
        .show(ui, |ui| excitation_ui(ui, s));
    egui::CollapsingHeader::new("Mechanism")
        .default_open(true)
        .show(ui, |ui| mechanism_ui(ui, s));
    egui::CollapsingHeader::new("Presets")
        .default_open(true)
        .show(ui, |ui| presets_ui(ui, s));
}
