//! The "Lessons" section: six guided steps (see [`crate::lessons`]), Back/Next; each step
//! first asks a prediction (the run waits, paused, for a choice; "Skip" plays it at once),
//! then says which answer the run bears out, with its own numbers; a sentence that follows the
//! user's changes; and the teacher's guide written for the current mechanism.

use crate::i18n::{tr, tr_args};
use std::sync::mpsc::{Receiver, TryRecvError};

use egui::{RichText, Ui};

use super::state::LabState;
use super::worker::PlotRow;
use crate::lessons::{self, LESSON_COUNT, LessonRun, predict};
use crate::model::Preset;

/// Which lesson is open, the prediction asked, and the analysis of its last run.
pub struct LessonsPanel {
    /// The open lesson, 1-based.
    pub current: Option<usize>,
    /// Ask for a prediction before each step's run plays.
    pub ask: bool,
    /// The step's prediction: None until answered, Some(None) when skipped.
    pub picked: Option<Option<usize>>,
    /// The preset whose run was analysed, the lesson, and the analysis.
    explained: Option<(Preset, usize, Result<LessonRun, String>)>,
    /// Where the teacher's guide is written.
    pub guide_path: String,
    /// The guide being written, and what came of the last one.
    guide: Option<Receiver<Result<String, String>>>,
    guide_message: Option<Result<String, String>>,
}

impl Default for LessonsPanel {
    fn default() -> Self {
        Self {
            current: None,
            ask: true,
            picked: None,
            explained: None,
            guide_path: "guide.md".into(),
            guide: None,
            guide_message: None,
        }
    }
}

impl LessonsPanel {
    /// Opens lesson `n` (1-based): sets up its run in `s`.
    pub fn open(&mut self, n: usize, s: &mut LabState) {
        let n = n.clamp(1, LESSON_COUNT);
        self.current = Some(n);
        self.explained = None;
        self.picked = if self.ask { None } else { Some(None) };
        match lessons::setup(n, &s.preset) {
            Ok(p) => {
                if let Err(e) = s.apply(|q| *q = p) {
                    s.message = Some((e, true));
                }
                s.entries.clear();
                s.decompose = lessons::focus(n) == lessons::Focus::Decomposition;
                s.playback.time_s = 0.0;
                // The run plays once the prediction is made.
                s.playback.playing = !self.ask;
            }
            Err(e) => s.message = Some((e.to_string(), true)),
        }
    }

    /// Shows lesson `n` with the preset as it is (a pasted scene): no set-up, the prediction
    /// asked as on opening.
    pub fn show(&mut self, n: usize, s: &mut LabState) {
        self.current = Some(n.clamp(1, LESSON_COUNT));
        self.explained = None;
        self.picked = if self.ask { None } else { Some(None) };
        s.decompose = lessons::focus(n) == lessons::Focus::Decomposition;
        s.playback.time_s = 0.0;
        s.playback.playing = !self.ask;
    }

    /// Whether a lesson is open whose prediction has not been made yet (the plots wait).
    pub fn awaiting_prediction(&self) -> bool {
        self.current.is_some() && self.ask && self.picked.is_none()
    }

    /// The analysis of the lesson's run in `rows` (once `done`), computed once per preset.
    fn analysis(
        &mut self,
        s: &LabState,
        rows: &[PlotRow],
        done: bool,
    ) -> Option<Result<LessonRun, String>> {
        let n = self.current?;
        if let Some((p, m, run)) = &self.explained
            && p == &s.preset
            && *m == n
        {
            return Some(run.clone());
        }
        if !done || rows.len() < 10 {
            return None;
        }
        let t: Vec<f64> = rows.iter().map(|r| r.t).collect();
        let y: Vec<f64> = rows.iter().map(|r| r.flap_deg).collect();
        let run = LessonRun::analyse(&s.preset, &t, &y).map_err(|e| e.to_string());
        self.explained = Some((s.preset.clone(), n, run.clone()));
        Some(run)
    }

    /// The lesson's text for the run in `rows` (once `done` and the prediction is made): the
    /// verdict on the prediction, then the explanation, with the run's numbers.
    pub fn text(
        &mut self,
        s: &LabState,
        rows: &[PlotRow],
        done: bool,
    ) -> Option<Result<String, String>> {
        let n = self.current?;
        let picked = self.picked?;
        let run = self.analysis(s, rows, done)?;
        Some(run.map(|run| {
            if self.ask {
                predict::verdict(n, &s.preset, &run, picked)
            } else {
                lessons::explain(n, &s.preset, &run)
            }
        }))
    }

    /// The prediction step: the question and its choices; a choice (or Skip) plays the run.
    fn ask_ui(&mut self, ui: &mut Ui, s: &mut LabState, n: usize) {
        let q = predict::question(n, &s.preset);
        ui.label(
            RichText::new(tr_args(
                "lesson-predict-first",
                &[("question", q.text.clone())],
            ))
            .strong(),
        );
        for (i, choice) in q.choices.iter().enumerate() {
            let label = format!("{}. {choice}", char::from(b'A' + i as u8));
            if ui.button(label).clicked() {
                self.picked = Some(Some(i));
                s.playback.time_s = 0.0;
                s.playback.playing = true;
            }
        }
        if ui
            .button(tr("lesson-skip"))
            .on_hover_text(tr("lesson-skip-hover"))
            .clicked()
        {
            self.picked = Some(None);
            s.playback.playing = true;
        }
    }

    /// The guide's row: a path and a button; the guide is written on a thread of its own.
    fn guide_ui(&mut self, ui: &mut Ui, s: &LabState) {
        if let Some(rx) = &self.guide {
            match rx.try_recv() {
                Ok(r) => {
                    self.guide_message = Some(r);
                    self.guide = None;
                }
                Err(TryRecvError::Empty) => {}
                Err(TryRecvError::Disconnected) => {
                    self.guide_message = Some(Err("the guide's thread ended".into()));
                    self.guide = None;
                }
            }
        }
        ui.horizontal_wrapped(|ui| {
            let l = ui.label(tr("lesson-guide"));
            ui.add(egui::TextEdit::singleline(&mut self.guide_path).desired_width(120.0))
                .labelled_by(l.id);
            let busy = self.guide.is_some();
            let button = ui
                .add_enabled(!busy, egui::Button::new(tr("lesson-write-guide")))
                .on_hover_text(tr("lesson-write-guide-hover"));
            if button.clicked() {
                let (tx, rx) = std::sync::mpsc::channel();
                let base = s.preset.clone();
                let path = std::path::PathBuf::from(self.guide_path.trim());
                let repaint = ui.ctx().clone();
                std::thread::spawn(move || {
                    let result = crate::io::AtomicFile::create(&path)
                        .map_err(|e| e.to_string())
                        .and_then(|file| {
                            let text = lessons::guide::guide_markdown(&base, &mut |_, _| {})
                                .map_err(|e| e.to_string())?;
                            file.write_all_and_commit(text.as_bytes())
                                .map_err(|e| e.to_string())?;
                            Ok(tr_args(
                                "guide-wrote",
                                &[("path", path.display().to_string())],
                            ))
                        });
                    let _ = tx.send(result);
                    repaint.request_repaint();
                });
                self.guide = Some(rx);
            }
            if busy {
                ui.spinner();
            }
        });
        match &self.guide_message {
            Some(Ok(m)) => {
                ui.label(RichText::new(m).small());
            }
            Some(Err(e)) => {
                ui.label(
                    RichText::new(e)
                        .small()
                        .color(egui::Color32::from_rgb(230, 80, 70)),
                );
            }
            None => {}
        }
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
                .add_enabled(current > 1, egui::Button::new(tr("lesson-back")))
                .clicked()
            {
                self.open(current - 1, s);
            }
            if ui
                .add_enabled(current < LESSON_COUNT, egui::Button::new(tr("lesson-next")))
                .clicked()
            {
                self.open(current + 1, s);
            }
        });
        ui.checkbox(&mut self.ask, tr("lesson-ask"));
        self.guide_ui(ui, s);
        let Some(n) = self.current else {
            ui.label(RichText::new(tr("lesson-pick")).weak());
            return;
        };
        ui.label(RichText::new(lessons::title(n)).strong());
        if self.picked.is_none() {
            if self.ask {
                self.ask_ui(ui, s, n);
                return;
            }
            self.picked = Some(None);
            s.playback.playing = true;
        }
        // A lesson opened just now: `rows` are still the previous run's.
        let done = done && s.preset == before;
        match self.text(s, rows, done) {
            None => {
                ui.label(RichText::new(tr("lesson-playing")).weak());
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
            ui.label(RichText::new(tr("lesson-look-decomposition")).small());
        } else {
            ui.label(RichText::new(tr("lesson-look")).small());
        }
    }
}
