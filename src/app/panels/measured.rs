//! Measured data: import a flap-angle CSV, shift it in time, overlay it and show the RMS difference.
use egui::Ui;

use super::super::state::LabState;
use super::slider_keys::keyed_slider;

/// Import of a measured flap-angle CSV, its time offset and the RMS difference to the run.
pub fn measured_ui(ui: &mut Ui, s: &mut LabState, sim_t: &[f64], sim_deg: &[f64]) {
    ui.horizontal(|ui| {
        let l = ui.label("measured CSV");
        ui.add(egui::TextEdit::singleline(&mut s.measured_path).desired_width(150.0))
            .labelled_by(l.id);
        if ui.button("Import").clicked() {
            let path = std::path::PathBuf::from(s.measured_path.trim());
            s.load_measured(&path);
        }
        if super::presets::dialog_button(ui, s, "Open…").clicked() {
            let start = std::path::PathBuf::from(s.measured_path.trim());
            s.dialogs.open(
                super::super::file_dialog::DialogPurpose::ImportMeasured,
                &start,
                ui.ctx().clone(),
            );
        }
        if s.measured.is_some() && ui.button("Clear").clicked() {
            s.measured = None;
        }
    });
    if let Some((name, m)) = &s.measured {
        keyed_slider(
            ui,
            &mut s.measured_offset_s,
            -2.0..=2.0,
            false,
            "time offset",
            " s",
            |s| s,
        );
        let estimate = ui
            .button("estimate offset")
            .on_hover_text("the time shift within ±2 s with the smallest RMS difference")
            .clicked();
        if estimate {
            match crate::analysis::measured::best_offset(m, sim_t, sim_deg, (-2.0, 2.0)) {
                Some((offset, _)) => s.measured_offset_s = offset,
                None => s.message = Some(("the measurement does not overlap the run".into(), true)),
            }
        }
        ui.label(format!(
            "offset {:+.3} s (measured t + offset = simulated t)",
            s.measured_offset_s
        ));
        let rms = crate::analysis::measured::rms_difference(m, s.measured_offset_s, sim_t, sim_deg);
        ui.label(match rms {
            Some(r) => format!("{name}: RMS difference to the simulation {r:.3}°"),
            None => format!("{name}: no overlap with the simulated time"),
        });
    }
}
