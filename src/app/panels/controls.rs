//! The left column's sections in order.
use egui::Ui;

use super::super::state::LabState;
use super::{excitation_ui, mechanism_ui, presets_ui};
use crate::i18n::tr;

/// Excitation, mechanism and presets as collapsible sections (the left panel's content).
pub fn controls_ui(ui: &mut Ui, s: &mut LabState) {
    egui::CollapsingHeader::new(tr("section-excitation"))
        .default_open(true)
        .show(ui, |ui| excitation_ui(ui, s));
    egui::CollapsingHeader::new(tr("section-mechanism"))
        .default_open(true)
        .show(ui, |ui| mechanism_ui(ui, s));
    egui::CollapsingHeader::new(tr("section-presets"))
        .default_open(true)
        .show(ui, |ui| presets_ui(ui, s));
}
