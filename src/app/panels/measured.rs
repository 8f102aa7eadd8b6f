//! Measured data: import a flap-angle CSV, shift it in time, overlay it and show the RMS difference.
use crate::i18n::{num, tr, tr_args};
use egui::Ui;

use super::super::state::LabState;
use super::slider_keys::keyed_slider;

/// Import of a measured flap-angle CSV, its time offset and the RMS difference to the run.
pub fn measured_ui(ui: &mut Ui, s: &mut LabState, sim_t: &[f64], sim_deg: &[f64]) {
    ui.horizontal(|ui| {
        let l = ui.label(tr("measured-csv"));
        ui.add(egui::TextEdit::singleline(&mut s.measured_path).desired_width(150.0))
            .labelled_by(l.id);
        if ui.button(tr("measured-import")).clicked() {
            let path = std::path::PathBuf::from(s.measured_path.trim());
            s.load_measured(&path);
        }
        if super::presets::dialog_button(ui, s, &tr("presets-open")).clicked() {
            let start = std::path::PathBuf::from(s.measured_path.trim());
            s.dialogs.open(
                super::super::file_dialog::DialogPurpose::ImportMeasured,
                &start,
                ui.ctx().clone(),
            );
        }
        if s.measured.is_some() && ui.button(tr("measured-clear")).clicked() {
            s.measured = None;
        }
    });
    if let Some((name, m)) = &s.measured {
        keyed_slider(
            ui,
            &mut s.measured_offset_s,
            -2.0..=2.0,
            false,
            tr("measured-offset"),
            " s",
            |s| s,
        );
        let estimate = ui
            .button(tr("measured-estimate"))
            .on_hover_text(tr("measured-estimate-hover"))
            .clicked();
        if estimate {
            match crate::analysis::measured::best_offset(m, sim_t, sim_deg, (-2.0, 2.0)) {
                Some((offset, _)) => s.measured_offset_s = offset,
                None => s.message = Some((tr("measured-not-overlapping"), true)),
            }
        }
        ui.label(tr_args(
            "measured-offset-line",
            &[("offset", crate::i18n::signed_num(s.measured_offset_s, 3))],
        ));
        let rms = crate::analysis::measured::rms_difference(m, s.measured_offset_s, sim_t, sim_deg);
        ui.label(match rms {
            Some(r) => tr_args(
                "measured-rms",
                &[("name", name.clone()), ("rms", num(r, 3))],
            ),
            None => tr_args("measured-no-overlap", &[("name", name.clone())]),
        });
    }
}
