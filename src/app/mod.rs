//! The interactive lab window (eframe + wgpu + egui): only wiring of the simulation worker,
//! the renderer and the panels.

mod central;
pub mod compare;
pub mod damping_meter;
pub mod export;
pub mod file_dialog;
pub mod fit_panel;
pub mod frame_budget;
mod frame_io;
pub mod frame_rate;
pub mod hysteresis_panel;
pub mod launch;
pub mod lessons_panel;
pub mod modes_panel;
pub mod panels;
pub mod plot_style;
pub mod plots;
pub mod recorder;
pub mod run_view;
pub mod scene_panel;
pub mod screenshot;
pub mod state;
mod status;
pub mod sweep_panel;
pub mod theme;
mod view_blit;
pub mod viewport;
pub mod worker;

use std::time::Instant;

use egui::Color32;

use self::frame_budget::FrameBudget;
pub use self::launch::{display_available, run};
use self::state::LabState;
use self::viewport::Viewport;
use self::worker::SNAPSHOT_INTERVAL_S;
use crate::model::Preset;
use crate::render::{Camera, CameraPreset};
use crate::sim::layout::Layout;
use crate::view::LayerColoring;

/// Options of the window.
#[derive(Clone, Debug, Default)]
pub struct GuiOptions {
    /// Close the window after this many seconds (for scripted checks).
    pub quit_after_s: Option<f64>,
    /// Print the mean frames/s and the frame budget on exit.
    pub report_fps: bool,
    /// Start paused.
    pub paused: bool,
    /// Playback time at the start, s.
    pub start_time_s: f64,
    /// Save the window to this PNG just before exiting.
    pub screenshot: Option<std::path::PathBuf>,
    /// Sections open at start (response, modes, hysteresis, measured, view, advanced, performance).
    pub open_panels: Vec<String>,
    /// Animate this mode (1-based) from the start.
    pub show_mode: Option<usize>,
    /// Open this lesson (1-based) at the start.
    pub lesson: Option<usize>,
    /// Ask for a prediction before each lesson's run.
    pub predict: bool,
    /// A scene's lesson step: shown with the scene's preset as it is (not set up again).
    pub scene_lesson: Option<usize>,
    /// A scene's perspective camera.
    pub perspective: bool,
    /// Record the 3D view to this clip (.mp4 or .gif) from the start until the window closes.
    pub record: Option<std::path::PathBuf>,
    /// Clips show the whole window instead of the 3D view.
    pub record_window: bool,
    /// The projector look (high contrast, larger type) for this session.
    pub projector: bool,
}

impl GuiOptions {
    fn opens(&self, panel: &str) -> bool {
        self.open_panels.iter().any(|p| p == panel)
    }
}

/// What the main (central) area shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MainView {
    /// The mechanism in 3D.
    #[default]
    Mechanism,
    /// The frequency response: sweep, analytic and linear curves, the regimes.
    FrequencyResponse,
}

/// A picture of the whole window and the playback times (s) it stands for in a clip.
type WindowFrame = (Vec<f64>, std::sync::Arc<egui::ColorImage>);

/// Progress of the screenshot taken before exiting.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum ExitScreenshot {
    #[default]
    NotYet,
    Requested,
    Saved,
}

/// The eframe application.
pub struct LabApp {
    state: LabState,
    viewport: Option<Viewport>,
    overlay: plots::AnalyticOverlay,
    layout: Layout,
    /// The preset `layout` was derived from (rebuilt only when the preset changes).
    layout_preset: Preset,
    last_frame: Instant,
    frame_rate: frame_rate::FrameRate,
    started: Instant,
    options: GuiOptions,
    budget: FrameBudget,
    closing: bool,
    /// The --time asked for, until the worker has simulated that far.
    pending_time_s: Option<f64>,
    exit_screenshot: ExitScreenshot,
    sweep: sweep_panel::SweepPanel,
    lessons: lessons_panel::LessonsPanel,
    main_view: MainView,
    modes: modes_panel::ModesPanel,
    damping_meter: damping_meter::DampingMeter,
    /// The run pinned as B and the A/B summary.
    compare: compare::AbCompare,
    /// "Fit…" of the measured-data section.
    fit: fit_panel::FitPanel,
    /// The clip being recorded.
    recorder: Option<recorder::Recorder>,
    /// Where the next clip goes (typed in View; empty: a new name each time).
    clip_path: String,
    /// The look and the zoom, kept across restarts in `settings_path`.
    settings: theme::WindowSettings,
    settings_path: Option<std::path::PathBuf>,
    /// Whether the zoom of the settings has taken effect.
    zoom_applied: bool,
    /// What the next clip shows: the 3D view or the whole window (chosen in View).
    clip_source: recorder::ClipSource,
    /// The window's size, px (what a whole-window clip is sized by).
    window_px: (u32, u32),
    /// Whole-window frames on their way: the playback times each picture stands for.
    window_frames: (
        std::sync::mpsc::Sender<WindowFrame>,
        std::sync::mpsc::Receiver<WindowFrame>,
    ),
    /// How "export CSV" writes the run (plain, or for an English or German spreadsheet).
    csv_style: crate::io::Spreadsheet,
    /// "Scene (share as text)".
    scene: scene_panel::ScenePanel,
    screenshots: (
        std::sync::mpsc::Sender<std::sync::Arc<egui::ColorImage>>,
        std::sync::mpsc::Receiver<std::sync::Arc<egui::ColorImage>>,
    ),
}

impl LabApp {
    /// Writes the look and the zoom for the next start (the status bar says if it cannot).
    fn save_settings(&mut self) {
        if let Some(path) = &self.settings_path
            && let Err(e) = self.settings.save(path)
        {
            self.state.message = Some((format!("the window's settings: {e}"), true));
        }
    }

    fn request_screenshot(&self, ctx: &egui::Context) {
        let tx = self.screenshots.0.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            let _ = tx.send(image);
            repaint.request_repaint();
        });
    }

    pub(crate) fn new(
        cc: &eframe::CreationContext<'_>,
        preset: Preset,
        options: GuiOptions,
    ) -> Self {
        let viewport = cc.wgpu_render_state.as_ref().map(Viewport::new);
        if let Some(v) = &viewport {
            log::info!("window renders on {}", v.adapter_name());
        }
        let clip_source = if options.record_window {
            recorder::ClipSource::Window
        } else {
            recorder::ClipSource::View
        };
        let layout = Layout::new(&preset);
        // One theme for the panels, the plots and the 3D view, whose background is light; the
        // look and the zoom as the last session left them (`--projector` for this session).
        cc.egui_ctx.set_theme(egui::Theme::Light);
        let settings_path = theme::WindowSettings::default_path();
        let mut settings = settings_path
            .as_deref()
            .map(theme::WindowSettings::load)
            .unwrap_or_default();
        if options.projector {
            settings.look = theme::Look::Projector;
        }
        theme::apply(&cc.egui_ctx, settings.look);
        cc.egui_ctx.set_zoom_factor(settings.zoom);
        // On a software rasteriser anti-aliased (feathered) edges cost a third of the frame.
        if cc
            .wgpu_render_state
            .as_ref()
            .is_some_and(|rs| rs.adapter.get_info().device_type == wgpu::DeviceType::Cpu)
        {
            cc.egui_ctx
                .tessellation_options_mut(|o| o.feathering = false);
        }
        let mut state = LabState::new(preset.clone(), true);
        state.playback.playing = !options.paused;
        state.advanced_open = options.opens("advanced");
        let pending_time_s = (options.start_time_s > 0.0).then_some(options.start_time_s);
        let mut lessons = lessons_panel::LessonsPanel::default();
        lessons.ask = options.predict;
        if options.perspective {
            state.camera = Camera::preset(CameraPreset::Perspective);
        }
        if let (Some(n), None) = (options.scene_lesson, options.lesson) {
            lessons.show(n, &mut state);
        }
        if let Some(n) = options.lesson {
            lessons.open(n, &mut state);
            // Paused for the prediction unless there is none (or --paused).
            state.playback.playing = !options.paused && !options.predict;
        }
        let main_view = if options.opens("response") {
            MainView::FrequencyResponse
        } else {
            MainView::Mechanism
        };
        Self {
            state,
            viewport,
            overlay: plots::AnalyticOverlay::default(),
            layout,
            layout_preset: preset,
            last_frame: Instant::now(),
            frame_rate: frame_rate::FrameRate::new(options.report_fps),
            started: Instant::now(),
            budget: FrameBudget::default(),
            pending_time_s,
            closing: false,
            exit_screenshot: ExitScreenshot::default(),
            modes: modes_panel::ModesPanel::showing(
                options.show_mode.and_then(|n| n.checked_sub(1)),
            ),
            options,
            sweep: sweep_panel::SweepPanel::default(),
            lessons,
            main_view,
            damping_meter: damping_meter::DampingMeter::default(),
            compare: compare::AbCompare::default(),
            fit: fit_panel::FitPanel::default(),
            recorder: None,
            clip_path: String::new(),
            clip_source,
            settings,
            settings_path,
            zoom_applied: false,
            window_px: (1280, 800),
            window_frames: std::sync::mpsc::channel(),
            csv_style: crate::io::Spreadsheet::Plain,
            scene: scene_panel::ScenePanel::default(),
            screenshots: std::sync::mpsc::channel(),
        }
    }

    fn view_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.label("Look");
            let before = self.settings.look;
            ui.selectable_value(&mut self.settings.look, theme::Look::Standard, "standard");
            ui.selectable_value(&mut self.settings.look, theme::Look::Projector, "projector")
                .on_hover_text("high contrast, larger type, thicker lines: for a projector");
            if self.settings.look != before {
                theme::apply(ui.ctx(), self.settings.look);
                self.save_settings();
            }
            ui.label(format!(
                "zoom {:.0} % (Ctrl +/−/0)",
                100.0 * self.settings.zoom
            ));
        });
        ui.horizontal(|ui| {
            if ui.button("front").clicked() {
                self.state.camera = Camera::preset(CameraPreset::Front);
                self.state.framing.request();
            }
            if ui.button("perspective").clicked() {
                self.state.camera = Camera::preset(CameraPreset::Perspective);
                self.state.framing.request();
            }
        });
        ui.horizontal(|ui| {
            ui.label("Record");
            ui.selectable_value(
                &mut self.clip_source,
                recorder::ClipSource::View,
                "3D view + HUD",
            )
            .on_hover_text("the 3D view with its HUD line, rendered for the clip");
            ui.selectable_value(
                &mut self.clip_source,
                recorder::ClipSource::Window,
                "whole window",
            )
            .on_hover_text("the window as drawn: panels, plots and the 3D view");
        });
        ui.horizontal(|ui| {
            ui.label("clip file");
            ui.add(
                egui::TextEdit::singleline(&mut self.clip_path)
                    .hint_text("acmlab-clip-….mp4 / .gif")
                    .desired_width(180.0),
            );
        });
        let o = &mut self.state.overlays;
        ui.checkbox(&mut o.springs, "springs (coloured by load)");
        ui.checkbox(&mut o.trace, "flap trace");
        ui.horizontal(|ui| {
            ui.label("MFC colour");
            ui.selectable_value(&mut o.layer_coloring, LayerColoring::Material, "material");
            ui.selectable_value(&mut o.layer_coloring, LayerColoring::Voltage, "voltage");
            ui.selectable_value(&mut o.layer_coloring, LayerColoring::Strain, "strain");
        });
        ui.add(
            egui::Slider::new(&mut o.exaggeration, 1.0..=2000.0)
                .logarithmic(true)
                .text("x4 exaggeration"),
        );
        ui.add(
            egui::Slider::new(&mut self.state.analytic_damping_share, 0.0..=1.0)
                .text("analytic: damping share σ"),
        );
    }
}

/// A side panel's frame without its fill: the clear colour is the background.
fn clear_frame(style: &egui::Style) -> egui::Frame {
    egui::Frame::side_top_panel(style).fill(Color32::TRANSPARENT)
}

impl eframe::App for LabApp {
    fn on_exit(&mut self) {
        // A clip still recording when the window closes is finished, not lost.
        self.report_recording();
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        // The panels draw no background of their own (a filled full-window rectangle costs a
        // software rasteriser ~10 ms a frame): the clear colour is their background.
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let now = Instant::now();
        let frame_dt = now.duration_since(self.last_frame).as_secs_f64();
        let real_dt = frame_dt.min(0.1);
        self.last_frame = now;
        if self.frame_rate.tick() {
            // The empty-window phase of --report-fps: the floor of this machine's renderer.
            ctx.request_repaint();
            return;
        }
        self.budget.frame_ms = FrameBudget::blend(self.budget.frame_ms, frame_dt * 1e3);
        if let Some(cpu_s) = frame.info().cpu_usage {
            self.budget.cpu_ms = FrameBudget::blend(self.budget.cpu_ms, f64::from(cpu_s) * 1e3);
        }

        self.handle_input(&ctx);
        // Ctrl +/−/0 (egui's own shortcuts) changed the zoom: kept for the next start (once
        // the zoom the window started with has taken effect, a pass after it was set).
        let zoom = ctx.zoom_factor();
        if !self.zoom_applied {
            self.zoom_applied = (zoom - self.settings.zoom).abs() <= 1e-4;
        } else if (zoom - self.settings.zoom).abs() > 1e-4 {
            self.settings.zoom = zoom;
            self.save_settings();
        }
        let window = ctx.content_rect().size() * ctx.pixels_per_point();
        self.window_px = (window.x.round() as u32, window.y.round() as u32);

        let t_read = Instant::now();
        // What the worker has produced.
        let run = run_view::RunView::read(&self.state);
        let (available, duration, done) = (run.available_s, run.duration_s, run.done);
        self.budget.simulation_ms = FrameBudget::blend(
            self.budget.simulation_ms,
            t_read.elapsed().as_secs_f64() * 1e3,
        );
        if let Some(t) = self.pending_time_s {
            self.state.playback.time_s = t.min(available);
            if available >= t || (done && available > 0.0) {
                self.pending_time_s = None;
            }
        }
        self.state.advance(real_dt, available, duration);
        panels::transport_keys(&ctx, &mut self.state, available, SNAPSHOT_INTERVAL_S);
        if self.layout_preset != self.state.preset {
            let layout = Layout::new(&self.state.preset);
            if layout != self.layout {
                // Unless the user has moved the camera since.
                self.state.framing.pending |= self.state.framing.auto;
            }
            self.layout = layout;
            self.layout_preset = self.state.preset.clone();
        }

        self.status_bar(ui, &ctx, &run);
        egui::Panel::bottom("transport")
            .frame(clear_frame(ui.style()))
            .show(ui, |ui| {
                panels::transport_ui(
                    ui,
                    &mut self.state,
                    available,
                    duration,
                    SNAPSHOT_INTERVAL_S,
                );
            });
        let t_panels = Instant::now();
        self.controls_panel(ui, &ctx, &run);
        self.budget.panels_ms = FrameBudget::blend(
            self.budget.panels_ms,
            t_panels.elapsed().as_secs_f64() * 1e3,
        );
        let t_plots = Instant::now();
        self.plots_panel(ui, &run);
        self.budget.plots_ms =
            FrameBudget::blend(self.budget.plots_ms, t_plots.elapsed().as_secs_f64() * 1e3);
        let t_view = Instant::now();
        let mode_animation = self.modes.animation(&self.state.preset);
        self.central_ui(ui, &run, mode_animation.as_ref());
        if let Some(path) = self.options.record.clone()
            && self
                .viewport
                .as_ref()
                .is_some_and(|v| v.view_px().is_some())
        {
            self.options.record = None;
            self.start_recording(&path);
        }
        self.record_due_frames(&ctx, &run);

        self.budget.view_ms =
            FrameBudget::blend(self.budget.view_ms, t_view.elapsed().as_secs_f64() * 1e3);
        self.exit_when_due(&ctx);
        if self.state.playback.playing || !done || mode_animation.is_some() {
            ctx.request_repaint();
        }
    }
}

impl LabApp {
    /// The left column: controls and the analysis sections.
    fn controls_panel(&mut self, ui: &mut egui::Ui, ctx: &egui::Context, run: &run_view::RunView) {
        egui::Panel::left("controls")
            .frame(clear_frame(ui.style()))
            .default_size(330.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.heading("acmlab");
                    egui::CollapsingHeader::new("Lessons")
                        .default_open(
                            self.options.lesson.is_some() || self.options.opens("lessons"),
                        )
                        .show(ui, |ui| {
                            let done = run.complete_for(&self.state.preset);
                            self.lessons.ui(ui, &mut self.state, &run.rows, done);
                        });
                    self.state.hide_answers = self.lessons.awaiting_prediction();
                    egui::CollapsingHeader::new("Scene (share as text)")
                        .default_open(self.options.opens("scene"))
                        .show(ui, |ui| {
                            self.scene.ui(ui, &mut self.state, &mut self.lessons)
                        });
                    panels::controls_ui(ui, &mut self.state);
                    egui::CollapsingHeader::new("Compare A/B")
                        .default_open(self.options.opens("compare"))
                        .show(ui, |ui| {
                            let done = run.complete_for(&self.state.preset);
                            self.compare.ui(ui, &mut self.state, &run.rows, done);
                        });
                    ui.horizontal(|ui| {
                        ui.label("Frequency response:");
                        if ui
                            .selectable_label(
                                self.main_view == MainView::FrequencyResponse,
                                "show in the main area",
                            )
                            .clicked()
                        {
                            self.main_view = MainView::FrequencyResponse;
                        }
                    });
                    egui::CollapsingHeader::new("Piezo hysteresis")
                        .default_open(self.options.opens("hysteresis"))
                        .show(ui, |ui| {
                            let t = self.state.playback.time_s;
                            hysteresis_panel::hysteresis_ui(ui, &mut self.state, &run.rows, t);
                        });
                    egui::CollapsingHeader::new("Modes")
                        .default_open(self.options.opens("modes"))
                        .show(ui, |ui| self.modes.ui(ui, &self.state.preset));
                    egui::CollapsingHeader::new("Measured data")
                        .default_open(self.options.opens("measured"))
                        .show(ui, |ui| {
                            let t: Vec<f64> = run.rows.iter().map(|r| r.t).collect();
                            let y: Vec<f64> = run.rows.iter().map(|r| r.flap_deg).collect();
                            panels::measured_ui(ui, &mut self.state, &t, &y);
                            if self.state.measured.is_some() {
                                ui.separator();
                                self.fit.ui(ui, &mut self.state);
                            }
                        });
                    egui::CollapsingHeader::new("View")
                        .default_open(self.options.opens("view"))
                        .show(ui, |ui| self.view_ui(ui));
                    egui::CollapsingHeader::new("Performance")
                        .default_open(self.options.opens("performance"))
                        .show(ui, |ui| self.performance_ui(ui));
                    ui.horizontal(|ui| {
                        export::csv_ui(
                            ui,
                            &mut self.csv_style,
                            &mut self.state,
                            self.lessons.current,
                            run,
                        );
                        if ui.button("screenshot").on_hover_text("Ctrl+P").clicked() {
                            self.request_screenshot(ctx);
                        }
                    });
                });
            });
    }

    /// The right column: the linked plots with the analytic overlay and a measurement.
    fn plots_panel(&mut self, ui: &mut egui::Ui, run: &run_view::RunView) {
        egui::Panel::right("plots")
            .frame(clear_frame(ui.style()))
            .default_size(420.0)
            .show(ui, |ui| {
                let analytic = self
                    .overlay
                    .points(
                        &self.state.preset,
                        self.state.analogue.as_ref().ok(),
                        self.state.analytic_damping_share,
                        run.duration_s.max(1.0),
                        run.equilibrium_deg,
                    )
                    .to_vec();
                ui.checkbox(
                    &mut self.state.decompose,
                    "decompose analytic: step + harmonic + free (Eq. 16–17)",
                );
                // While a lesson waits for its prediction the curves would give the answer away.
                if self.lessons.awaiting_prediction() {
                    ui.label(
                        egui::RichText::new(
                            "The plots appear once you have made your prediction (Lessons, left).",
                        )
                        .weak(),
                    );
                    return;
                }
                let h = ((ui.available_height() - 30.0) / 3.0).max(80.0);
                let parts = self.state.decompose.then(|| self.overlay.parts());
                let measured: Option<Vec<[f64; 2]>> = self.state.measured.as_ref().map(|(_, m)| {
                    m.t_s
                        .iter()
                        .zip(&m.angle_deg)
                        .map(|(t, a)| [t + self.state.measured_offset_s, *a])
                        .collect()
                });
                let pinned = self.compare.pinned.as_ref();
                if let Some(b) = pinned {
                    ui.label(
                        egui::RichText::new(format!("dashed: B = {}", b.label()))
                            .color(plot_style::GHOST_COLOR),
                    );
                }
                plots::plots_ui(
                    ui,
                    &run.rows,
                    pinned.map(|b| b.rows.as_slice()),
                    &analytic,
                    parts,
                    measured.as_deref(),
                    self.state.playback.time_s,
                    h,
                    crate::model::Derived::new(&self.state.preset)
                        .first_active()
                        .map_or(f64::NAN, |e| e.stroke_per_volt_m_per_v * 1e6),
                );
            });
    }
}
