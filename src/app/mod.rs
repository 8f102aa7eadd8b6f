//! The interactive lab window (eframe + wgpu + egui): only wiring of the simulation worker,
//! the renderer and the panels.

mod central;
pub mod compare;
pub mod control_panel;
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
pub mod loop_panel;
pub mod modes_panel;
pub mod panels;
pub mod plot_style;
pub mod plots;
pub mod recorder;
pub mod run_view;
pub mod scene_panel;
pub mod screenshot;
mod side_panels;
pub mod state;
mod status;
pub mod study_panel;
pub mod sweep_panel;
pub mod theme;
mod view_blit;
mod view_section;
pub mod viewport;
pub mod worker;

use std::time::Instant;

use self::frame_budget::FrameBudget;
pub use self::launch::{display_available, run};
use self::side_panels::clear_frame;
use self::state::LabState;
use self::viewport::Viewport;
use self::worker::SNAPSHOT_INTERVAL_S;
use crate::model::Preset;
use crate::render::{Camera, CameraPreset};
use crate::sim::layout::Layout;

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
    /// Where the look and the zoom are kept (None: the user's configuration folder,
    /// `WindowSettings::default_path`).
    pub settings_file: Option<std::path::PathBuf>,
    /// A study's table to open in the "Design study" section at start.
    pub study: Option<std::path::PathBuf>,
    /// A measured record (t_s, angle_deg) to overlay from the start, as *Measured data*'s Import.
    pub measured: Option<std::path::PathBuf>,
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
    /// The linked plots (a tab of their own only in a narrow window; else in their column).
    Plots,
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
    /// The input shaper and a step's start voltage.
    control: control_panel::ControlPanel,
    /// The closed loop.
    control_loop: loop_panel::LoopPanel,
    damping_meter: damping_meter::DampingMeter,
    /// The run pinned as B and the A/B summary.
    compare: compare::AbCompare,
    /// "Fit…" of the measured-data section.
    fit: fit_panel::FitPanel,
    study: study_panel::StudyPanel,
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
    /// What the window runs and shows: the preset, the excitation, playback.
    pub fn state(&self) -> &LabState {
        &self.state
    }

    /// Where the frequency response's simulated points were last drawn (screen points) and
    /// their frequencies, Hz: what a click on the plot is matched against.
    pub fn response_points(&self) -> &[(egui::Pos2, f64)] {
        self.sweep.drawn_points()
    }

    /// Whether the frequency-response sweep is still running (its progress row shown).
    pub fn sweep_running(&self) -> bool {
        self.sweep.is_running()
    }

    fn request_screenshot(&self, ctx: &egui::Context) {
        let tx = self.screenshots.0.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            let _ = tx.send(image);
            repaint.request_repaint();
        });
    }

    fn new(cc: &eframe::CreationContext<'_>, preset: Preset, options: GuiOptions) -> Self {
        Self::with_context(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), preset, options)
    }

    /// The window's content on an egui context of its own (eframe's, or a test harness's):
    /// without `render_state` the central area says there is no 3D view, everything else works.
    pub fn with_context(
        ctx: &egui::Context,
        render_state: Option<&eframe::egui_wgpu::RenderState>,
        preset: Preset,
        options: GuiOptions,
    ) -> Self {
        let study_table = options.study.clone();
        let viewport = render_state.map(Viewport::new);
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
        ctx.set_theme(egui::Theme::Light);
        let settings_path = options
            .settings_file
            .clone()
            .or_else(theme::WindowSettings::default_path);
        let mut settings = settings_path
            .as_deref()
            .map(theme::WindowSettings::load)
            .unwrap_or_default();
        if options.projector {
            settings.look = theme::Look::Projector;
        }
        theme::apply(ctx, settings.look);
        ctx.set_zoom_factor(settings.zoom);
        // On a software rasteriser anti-aliased (feathered) edges cost a third of the frame.
        if render_state.is_some_and(|rs| rs.adapter.get_info().device_type == wgpu::DeviceType::Cpu)
        {
            ctx.tessellation_options_mut(|o| o.feathering = false);
        }
        let mut state = LabState::new(preset.clone(), true);
        if let Some(path) = &options.measured {
            state.measured_path = path.display().to_string();
            state.load_measured(path);
        }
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
            control: control_panel::ControlPanel::default(),
            control_loop: loop_panel::LoopPanel::default(),
            compare: compare::AbCompare::default(),
            fit: fit_panel::FitPanel::default(),
            study: {
                let mut panel = study_panel::StudyPanel::default();
                if let Some(path) = &study_table {
                    panel.open(path);
                }
                panel
            },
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
        self.window_ui(ui, frame.info().cpu_usage);
    }
}

impl LabApp {
    /// One frame of the whole window into `ui`. `cpu_usage_s`: the CPU time eframe measured
    /// for the last frame, s (None outside eframe).
    pub fn window_ui(&mut self, ui: &mut egui::Ui, cpu_usage_s: Option<f32>) {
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
        if let Some(cpu_s) = cpu_usage_s {
            self.budget.cpu_ms = FrameBudget::blend(self.budget.cpu_ms, f64::from(cpu_s) * 1e3);
        }

        self.handle_input(&ctx);
        self.keep_zoom(&ctx);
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
                side_panels::name_pane(ui, &crate::i18n::tr("region-transport"));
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
        let narrow = ctx.content_rect().width() < side_panels::NARROW_WINDOW_PT;
        if !narrow {
            self.plots_panel(ui, &run);
        }
        self.budget.plots_ms =
            FrameBudget::blend(self.budget.plots_ms, t_plots.elapsed().as_secs_f64() * 1e3);
        let t_view = Instant::now();
        let mode_animation = self.modes.animation(&self.state.preset);
        self.central_ui(ui, &run, mode_animation.as_ref(), narrow);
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
