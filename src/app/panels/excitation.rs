//! The excitation panel: voltage, frequency, cycles and signal shape, with the regime.
use egui::{RichText, Ui};

use super::super::state::LabState;
use super::slider_keys::keyed_slider;
use super::widgets::{number_field, report};
use crate::model::Waveform;

/// Voltage, frequency, cycles and signal shape.
pub fn excitation_ui(ui: &mut Ui, s: &mut LabState) {
    let e = s.preset.excitation.clone();
    let (lo, hi) = match e.waveform {
        Waveform::Sine => (0.0, e.voltage_max_v.min(-e.voltage_min_v)),
        _ => (e.voltage_min_v, e.voltage_max_v),
    };
    let mut u = e.voltage_amplitude_v;
    if keyed_slider(ui, &mut u, lo..=hi, false, |s| {
        s.suffix(" V").step_by(1.0).text("voltage amplitude")
    })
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
            "voltage, typed (V)",
            u,
            |p, v| p.excitation.voltage_amplitude_v = v,
        );
    });
    ui.label(
        RichText::new(format!(
            "MFC allows {lo} … {hi} V ({})",
            if e.waveform == Waveform::Sine {
                "bipolar sine"
            } else {
                "pulsating 0…U"
            }
        ))
        .small()
        .weak(),
    );
    let mut f = e.frequency_hz;
    if keyed_slider(ui, &mut f, 0.05..=50.0, true, |s| {
        s.suffix(" Hz").text("frequency")
    })
    .changed()
    {
        let r = s.apply(|p| p.excitation.frequency_hz = f);
        report(s, r);
    }
    ui.horizontal(|ui| {
        number_field(
            ui,
            s,
            "excitation.frequency_hz",
            "frequency, typed (Hz)",
            f,
            |p, v| p.excitation.frequency_hz = v,
        );
    });
    let mut n = e.cycles;
    ui.horizontal(|ui| {
        let l = ui.label("cycles");
        if ui
            .add(egui::DragValue::new(&mut n).range(1..=1000))
            .labelled_by(l.id)
            .changed()
        {
            let r = s.apply(|p| p.excitation.cycles = n);
            report(s, r);
        }
        let mut w = e.waveform;
        egui::ComboBox::from_label("shape")
            .selected_text(w.name())
            .show_ui(ui, |ui| {
                for option in [Waveform::Pulsating, Waveform::Step, Waveform::Sine] {
                    ui.selectable_value(&mut w, option, option.name());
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
            ui.label(RichText::new("(the regime is told after your prediction)").weak());
        }
        Ok(a) => {
            let excitation = crate::excitation::Excitation::from_params(&s.preset.excitation);
            ui.label(RichText::new(a.input_sentence(&excitation)).italics());
            ui.label(
                RichText::new(format!("the analytic overlay uses the {}", a.source_text())).small(),
            );
        }
        Err(e) => {
            ui.label(RichText::new(format!("no flap mode: {e}")).color(egui::Color32::YELLOW));
        }
    }
}
