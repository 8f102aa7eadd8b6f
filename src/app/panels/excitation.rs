//! The excitation panel: voltage, frequency, cycles and signal shape, with the regime.
use egui::{RichText, Ui};

use super::super::state::LabState;
use super::slider_keys::keyed_slider;
use super::widgets::{number_field, report};
use crate::i18n::{tr, tr_args};
use crate::model::Waveform;

/// Voltage, frequency, cycles and signal shape.
pub fn excitation_ui(ui: &mut Ui, s: &mut LabState) {
    let e = s.preset.excitation.clone();
    let (lo, hi) = match e.waveform {
        Waveform::Sine => (0.0, e.voltage_max_v.min(-e.voltage_min_v)),
        _ => (e.voltage_min_v, e.voltage_max_v),
    };
    let mut u = e.voltage_amplitude_v;
    if keyed_slider(
        ui,
        &mut u,
        lo..=hi,
        false,
        tr("voltage-amplitude"),
        " V",
        |s| s.step_by(1.0),
    )
    .changed()
    {
        let r = s.apply(|p| p.excitation.voltage_amplitude_v = u);
        report(s, r);
    }
    ui.horizontal(|ui| {
        number_field(
            ui,
            s,
            "excitation.voltage_amplitude_v",
            &tr("voltage-typed"),
            u,
            |p, v| p.excitation.voltage_amplitude_v = v,
        );
    });
    ui.label(
        RichText::new(tr_args(
            "voltage-allowed",
            &[
                ("low", format!("{lo}")),
                ("high", format!("{hi}")),
                (
                    "kind",
                    tr(if e.waveform == Waveform::Sine {
                        "voltage-bipolar"
                    } else {
                        "voltage-pulsating"
                    }),
                ),
            ],
        ))
        .small()
        .weak(),
    );
    let mut f = e.frequency_hz;
    if keyed_slider(ui, &mut f, 0.05..=50.0, true, tr("frequency"), " Hz", |s| s).changed() {
        let r = s.apply(|p| p.excitation.frequency_hz = f);
        report(s, r);
    }
    ui.horizontal(|ui| {
        number_field(
            ui,
            s,
            "excitation.frequency_hz",
            &tr("frequency-typed"),
            f,
            |p, v| p.excitation.frequency_hz = v,
        );
    });
    let mut n = e.cycles;
    ui.horizontal(|ui| {
        let l = ui.label(tr("cycles"));
        if ui
            .add(egui::DragValue::new(&mut n).range(1..=1000))
            .labelled_by(l.id)
            .changed()
        {
            let r = s.apply(|p| p.excitation.cycles = n);
            report(s, r);
        }
        let mut w = e.waveform;
        egui::ComboBox::from_label(tr("shape"))
            .selected_text(waveform_label(w))
            .show_ui(ui, |ui| {
                for option in [Waveform::Pulsating, Waveform::Step, Waveform::Sine] {
                    ui.selectable_value(&mut w, option, waveform_label(option));
                }
            });
        if w != e.waveform {
            let r = s.apply(|p| {
                p.excitation.waveform = w;
                if w == Waveform::Sine {
                    p.excitation.voltage_amplitude_v = p
                        .excitation
                        .voltage_amplitude_v
                        .min(-p.excitation.voltage_min_v);
                }
            });
            report(s, r);
        }
    });
    match &s.analogue {
        Ok(_) if s.hide_answers => {
            ui.label(RichText::new(tr("regime-after-prediction")).weak());
        }
        Ok(a) => {
            let excitation = crate::excitation::Excitation::from_params(&s.preset.excitation);
            ui.label(RichText::new(a.input_sentence(&excitation)).italics());
            ui.label(
                RichText::new(tr_args("overlay-uses", &[("source", a.source_text())])).small(),
            );
        }
        Err(e) => {
            ui.label(
                RichText::new(tr_args("no-flap-mode", &[("reason", e.to_string())]))
                    .color(egui::Color32::YELLOW),
            );
        }
    }
}

/// A signal shape's name in the current language.
fn waveform_label(w: Waveform) -> String {
    tr(&format!("waveform-{}", w.name()))
}
