//! Playback: play/pause, step, reset, speed, scrub, loop, and their keys.
use egui::Ui;

use super::super::state::LabState;
use crate::i18n::{num, tr, tr_args};

/// Play/pause, step, reset, speed, time slider, loop.
pub fn transport_ui(
    ui: &mut Ui,
    s: &mut LabState,
    available_s: f64,
    duration_s: f64,
    snapshot_dt: f64,
) {
    ui.horizontal(|ui| {
        let label = tr(if s.playback.playing { "pause" } else { "play" });
        if ui.button(label).on_hover_text("Space").clicked() {
            s.playback.playing = !s.playback.playing;
        }
        if ui
            .button(tr("step"))
            .on_hover_text("the right arrow key")
            .clicked()
        {
            s.playback.playing = false;
            s.playback.time_s = (s.playback.time_s + snapshot_dt).min(available_s);
        }
        if ui.button(tr("reset")).on_hover_text("Backspace").clicked() {
            s.restart();
        }
        egui::ComboBox::from_label(tr("speed"))
            .selected_text(speed_label(s.playback.speed))
            .show_ui(ui, |ui| {
                for sp in [1.0 / 16.0, 1.0 / 8.0, 0.25, 0.5, 1.0, 2.0, 4.0] {
                    ui.selectable_value(&mut s.playback.speed, sp, speed_label(sp));
                }
            });
        ui.checkbox(&mut s.playback.looping, tr("loop"));
        let mut t = s.playback.time_s;
        let max = available_s.max(1e-3);
        if ui
            .add(super::slider_keys::localized(
                egui::Slider::new(&mut t, 0.0..=max)
                    .suffix(" s")
                    .max_decimals(3)
                    .text(tr("time")),
            ))
            .changed()
        {
            s.playback.time_s = t.clamp(0.0, available_s);
        }
        ui.label(tr_args("time-of", &[("duration", num(duration_s, 2))]));
    });
}

fn speed_label(speed: f64) -> String {
    if speed >= 1.0 {
        format!("{speed}×")
    } else {
        format!("1/{}×", (1.0 / speed).round())
    }
}

/// Keyboard shortcuts of the transport.
pub fn transport_keys(ctx: &egui::Context, s: &mut LabState, available_s: f64, snapshot_dt: f64) {
    if ctx.memory(|m| m.focused().is_some()) {
        return; // typing into a field
    }
    let (space, right, back) = ctx.input(|i| {
        (
            i.key_pressed(egui::Key::Space),
            i.key_pressed(egui::Key::ArrowRight),
            i.key_pressed(egui::Key::Backspace),
        )
    });
    if space {
        s.playback.playing = !s.playback.playing;
    }
    if right {
        s.playback.playing = false;
        s.playback.time_s = (s.playback.time_s + snapshot_dt).min(available_s);
    }
    if back {
        s.restart();
    }
}
