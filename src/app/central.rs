//! The main area: the 3D view (the run with the ghost of a pinned run, or an animated mode)
//! or the frequency-response tab; and the Record button with the frames it takes.

use egui::{Color32, RichText};

use super::recorder::{ClipFormat, ClipSource, Recorder};
use super::run_view::{RunView, nearest_snapshot};
use super::worker::PlotRow;
use super::{LabApp, MainView};
use crate::i18n::{num, signed_num, tr, tr_args};
use crate::render::Scene;
use crate::sim::Snapshot;
use crate::view::{Overlays, build_scene, ghost};

/// Rows of the flap trace drawn behind the flap.
const TRACE_ROWS: usize = 200;

impl LabApp {
    /// The scene of the run at playback time `t_s`: `snap` of the current run with the flap
    /// trace from `rows`, and the pinned run B at the same time as a ghost.
    fn run_scene(&self, snap: &Snapshot, rows: &[PlotRow], t_s: f64) -> Scene {
        // The rows up to the playback time (found by time: their spacing follows the time step).
        let i = rows.partition_point(|r| r.t <= t_s).saturating_sub(1);
        let trace: Vec<f64> = rows
            [i.saturating_sub(TRACE_ROWS).min(rows.len())..(i + 1).min(rows.len())]
            .iter()
            .map(|r| r.flap_deg.to_radians())
            .collect();
        let mut scene = build_scene(
            &self.state.preset,
            &self.layout,
            snap,
            &trace,
            &self.state.overlays,
        );
        if let Some(b) = &self.compare.pinned
            && let Some(b_snap) = b.snapshot_at(t_s)
        {
            let plain = Overlays {
                trace: false,
                springs: false,
                ..self.state.overlays
            };
            let b_scene = build_scene(&b.preset, &b.layout, b_snap, &[], &plain);
            scene.hud.push(tr_args(
                "hud-ghost",
                &[
                    ("run", b.label()),
                    ("angle", signed_num(b_snap.flap_angle_rad.to_degrees(), 2)),
                ],
            ));
            scene.instances.extend(ghost(b_scene));
        }
        scene
    }

    /// The central panel with its tab row. `mode_animation`: a mode being animated (its
    /// snapshot and the line that states its exaggeration), shown instead of the run.
    pub(super) fn central_ui(
        &mut self,
        ui: &mut egui::Ui,
        run: &RunView,
        mode_animation: Option<&(Snapshot, String)>,
        narrow: bool,
    ) {
        if !narrow && self.main_view == MainView::Plots {
            self.main_view = MainView::Mechanism;
        }
        egui::CentralPanel::default()
            .frame(egui::Frame::central_panel(ui.style()).fill(Color32::TRANSPARENT))
            .show(ui, |ui| {
                super::side_panels::name_pane(ui, &tr("region-main-view"));
                ui.horizontal_wrapped(|ui| {
                    ui.selectable_value(
                        &mut self.main_view,
                        MainView::Mechanism,
                        tr("tab-3d-view"),
                    );
                    if narrow {
                        ui.selectable_value(&mut self.main_view, MainView::Plots, tr("tab-plots"));
                    }
                    ui.selectable_value(
                        &mut self.main_view,
                        MainView::FrequencyResponse,
                        tr("tab-frequency-response"),
                    );
                    ui.separator();
                    self.record_button(ui);
                });
                if self.main_view == MainView::Plots {
                    self.plots_ui(ui, run);
                    return;
                }
                if self.main_view == MainView::FrequencyResponse {
                    let f0 = self
                        .state
                        .analogue
                        .as_ref()
                        .map_or(f64::NAN, |a| a.natural_frequency_hz);
                    let current = self.state.preset.excitation.frequency_hz;
                    let height = ((ui.available_height() - 120.0) / 1.6).max(120.0);
                    if let Some(f) = self.sweep.ui(ui, &self.state.preset, f0, current, height) {
                        self.state.set_frequency(f);
                    }
                    return;
                }
                let scene = match (mode_animation, &run.snapshot) {
                    (Some((mode_snap, text)), _) => {
                        ui.label(RichText::new(text).strong());
                        Some(build_scene(
                            &self.state.preset,
                            &self.layout,
                            mode_snap,
                            &[],
                            &self.state.overlays,
                        ))
                    }
                    (None, Some(snap)) => {
                        Some(self.run_scene(snap, &run.rows, self.state.playback.time_s))
                    }
                    (None, None) => None,
                };
                match (&mut self.viewport, scene) {
                    (Some(v), Some(scene)) => {
                        v.ui(ui, &scene, &mut self.state.camera, &mut self.state.framing);
                    }
                    (None, _) => {
                        ui.label(tr("no-renderer"));
                    }
                    (_, None) => {
                        ui.label(
                            run.error
                                .clone()
                                .unwrap_or_else(|| tr("starting-simulation")),
                        );
                    }
                }
            });
    }

    /// "Record" / "Stop recording" (Ctrl+R).
    fn record_button(&mut self, ui: &mut egui::Ui) {
        let recording = self
            .recorder
            .as_ref()
            .map(|r| (r.frame_count(), r.duration_s()));
        let text = match recording {
            Some((n, s)) => RichText::new(tr_args(
                "record-stop",
                &[("frames", n.to_string()), ("seconds", num(s, 1))],
            ))
            .color(Color32::from_rgb(200, 40, 40)),
            None => RichText::new(tr("record")),
        };
        if ui
            .add_enabled(self.viewport.is_some(), egui::Button::new(text))
            .on_hover_text(tr("record-hover"))
            .on_disabled_hover_text(tr("no-renderer"))
            .clicked()
        {
            self.toggle_recording();
        }
    }

    /// Starts a clip, or stops the one being recorded.
    pub(super) fn toggle_recording(&mut self) {
        if let Some(rec) = self.recorder.take() {
            let summary = rec.summary_text();
            self.state.message = Some(match rec.finish() {
                Ok(_) => (summary, false),
                Err(e) => (e, true),
            });
            return;
        }
        let path = if self.clip_path.trim().is_empty() {
            ClipFormat::default_path()
        } else {
            self.clip_path.trim().into()
        };
        self.start_recording(&path);
    }

    /// Starts recording the 3D view (or the whole window, as *View* chooses) to `path`; the
    /// status bar says why not, if it cannot.
    pub(super) fn start_recording(&mut self, path: &std::path::Path) {
        let Some(v) = &self.viewport else {
            self.state.message = Some((tr("record-no-renderer"), true));
            return;
        };
        let px = match self.clip_source {
            ClipSource::View => v.view_px().unwrap_or((960, 720)),
            ClipSource::Window => self.window_px,
        };
        let t = self.state.playback.time_s;
        match Recorder::start_of(self.clip_source, v.shared_gpu(), path, px, t) {
            Ok(rec) => {
                self.state.message = Some((
                    tr_args("recording-to", &[("path", path.display().to_string())]),
                    false,
                ));
                self.recorder = Some(rec);
            }
            Err(e) => self.state.message = Some((e, true)),
        }
    }

    /// Records the frames due since the last one: the run at each due playback time.
    pub(super) fn record_due_frames(&mut self, ctx: &egui::Context, run: &RunView) {
        let Some(mut rec) = self.recorder.take() else {
            return;
        };
        let due = rec.due(self.state.playback.time_s, self.state.playback.speed);
        if rec.source() == ClipSource::Window {
            // The window as drawn this frame, for every frame due now (a window that draws
            // slower than the clip's rate repeats its picture; the clip keeps its timing).
            for (times, shot) in self.window_frames.1.try_iter() {
                let [w, h] = shot.size;
                let rgba: Vec<u8> = shot.pixels.iter().flat_map(|c| c.to_array()).collect();
                let Some(img) = image::RgbaImage::from_raw(w as u32, h as u32, rgba) else {
                    continue;
                };
                for t in times {
                    if let Err(e) = rec.push_image(t, img.clone()) {
                        self.state.message = Some((e, true));
                        return;
                    }
                }
            }
            if !due.is_empty() {
                let tx = self.window_frames.0.clone();
                ctx.request_screenshot(move |image| {
                    let _ = tx.send((due, image));
                });
            }
            self.recorder = Some(rec);
            return;
        }
        let snapshots: Vec<Snapshot> = match &self.state.worker {
            Some(w) if !due.is_empty() => {
                let r = w.record.lock().unwrap_or_else(|p| p.into_inner());
                if r.preset.as_deref() == Some(&self.state.preset) {
                    due.iter()
                        .filter_map(|t| nearest_snapshot(&r.snapshots, *t).cloned())
                        .collect()
                } else {
                    Vec::new()
                }
            }
            _ => Vec::new(),
        };
        for (t, snap) in due.iter().zip(&snapshots) {
            let scene = self.run_scene(snap, &run.rows, *t);
            if let Err(e) = rec.push(*t, &scene, &self.state.camera) {
                self.state.message = Some((e, true));
                return; // the clip is dropped: its temporary file never becomes the target
            }
        }
        self.recorder = Some(rec);
    }

    /// Finishes the clip being recorded, if any (on exit); returns what was written.
    pub(super) fn finish_recording(&mut self) -> Option<Result<String, String>> {
        self.recorder.take().map(|r| r.finish())
    }
}
