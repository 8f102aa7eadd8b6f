//! The "Lessons" section: five guided steps (see [`crate::lessons`]), Back/Next, the text of
//! the current run with its own numbers, and a sentence that follows the user's changes.

use egui::{RichText, Ui};

use super::state::LabState;
use super::worker::PlotRow;
use crate::lessons::{self, LESSON_COUNT, LessonRun};
use crate::model::Preset;

/// Which lesson is open and the explanation of its last analysed run.
#[derive(Default)]
pub struct LessonsPanel {
    /// The open lesson, 1-based.
    pub current: Option<usize>,
    /// The preset whose run was explained, the lesson, and the text.
    explained: Option<(Preset, usize, Result<String, String>)>,
}

impl LessonsPanel {
    /// Opens lesson `n` (1-based): sets up its run in `s`.
    pub fn open(&mut self, n: usize, s: &mut LabState) {
        let n = n.clamp(1, LESSON_COUNT);
        self.current = Some(n);
        self.explained = None;
        match lessons::setup(n, &s.preset) {
            Ok(p) => {
                if let Err(e) = s.apply(|q| *q = p) {
                    s.message = Some((e, true));
                }
                s.entries.clear();
                s.decompose = lessons::focus(n) == lessons::Focus::Decomposition;
                s.playback.time_s = 0.0;
                s.playback.playing = true;
            }
            Err(e) => s.message = Some((e.to_string(), true)),
        }
    }

    /// The lesson's text for the run in `rows` (once `done`), computed once per preset.
    pub fn text(
        &mut self,
        s: &LabState,
        rows: &[PlotRow],
        done: bool,
    ) -> Option<Result<String, String>> {
        let n = self.current?;
        if let Some((p, m, text)) = &self.explained
            && p == &s.preset
            && *m == n
        {
            return Some(text.clone());
        }
        if !done || rows.len() < 10 {
            return None;
        }
        let t: Vec<f64> = rows.iter().map(|r| r.t).collect();
        let y: Vec<f64> = rows.iter().map(|r| r.flap_deg).collect();
        let text = LessonRun::analyse(&s.preset, &t, &y)
            .map(|run| lessons::explain(n, &s.preset, &run))
            .map_err(|e| e.to_string());
        self.explained = Some((s.preset.clone(), n, text.clone()));
        Some(text)
    }

    /// The section: lesson buttons, Back/Next, title, text and the live ratio sentence.
    pub fn ui(&mut self, ui: &mut Ui, s: &mut LabState, rows: &[PlotRow], done: bool) {
        let before = s.preset.clone();
        ui.horizontal_wrapped(|ui| {
            for n in 1..=LESSON_COUNT {
                if ui
                    .selectable_label(self.current == Some(n), format!("{n}"))
                    .on_hover_text(lessons::title(n))
                    .clicked()
                {
                    self.open(n, s);
                }
            }
            let current = self.current.unwrap_or(0);
            if ui
                .add_enabled(current > 1, egui::Button::new("Back"))
                .clicked()
            {
                self.open(current - 1, s);
            }
            if ui
                .add_enabled(current < LESSON_COUNT, egui::Button::new("Next"))
                .clicked()
            {
                self.open(current + 1, s);
            }
        });
        let Some(n) = self.current else {
            ui.label(
                RichText::new(
                    "Five steps through under- and over-critical excitation: pick 1 to start.",
                )
                .weak(),
            );
            return;
        };
        ui.label(RichText::new(lessons::title(n)).strong());
        // A lesson opened just now: `rows` are still the previous run's.
        let done = done && s.preset == before;
        match self.text(s, rows, done) {
            None => {
                ui.label(RichText::new("simulating the lesson's run…").weak());
            }
            Some(Ok(text)) => {
                ui.label(text);
            }
            Some(Err(e)) => {
                ui.label(RichText::new(e).color(egui::Color32::from_rgb(230, 80, 70)));
            }
        }
        if let Ok(a) = &s.analogue
            && s.preset.excitation.waveform != crate::model::Waveform::Step
        {
            ui.label(
                RichText::new(lessons::ratio_sentence(a, s.preset.excitation.frequency_hz))
                    .italics(),
            );
        }
        if lessons::focus(n) == lessons::Focus::Decomposition {
            ui.label(
                RichText::new("Look at the flap plot, with the analytic decomposition drawn.")
                    .small(),
            );
        } else {
            ui.label(RichText::new("Look at the flap plot (top right).").small());
        }
    }
}
