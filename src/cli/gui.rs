//! `acmlab` / `acmlab gui`: the lab window.

use acmlab::app::{self, GuiOptions};
use anyhow::anyhow;

use super::InputError;
use super::common::{PresetArgs, check_range, load_preset};

#[derive(clap::Args, Debug, Default)]
pub struct GuiArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// Quit cleanly after this many seconds (scripted checks; --quit-after is the old name).
    #[arg(long, value_name = "S", alias = "quit-after")]
    exit_after: Option<f64>,
    /// First draw nothing for 2 s (the empty window's frames/s, this machine's floor), then on exit
    /// print `frames/s: X` (the lab's mean), the floor and the ratio, and the frame budget.
    #[arg(long)]
    report_fps: bool,
    /// Start with playback paused.
    #[arg(long)]
    paused: bool,
    /// Start playback at this simulated time, s (with --paused: show that instant).
    #[arg(long, value_name = "S")]
    time: Option<f64>,
    /// Save a PNG of the window just before exiting (with --exit-after).
    #[arg(long, value_name = "FILE")]
    screenshot: Option<std::path::PathBuf>,
    /// Open these side panels at start (comma-separated: lessons, control, compare, response, modes, hysteresis, measured, view, advanced, performance, scene, study).
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    open: Vec<String>,
    /// Animate mode N (1 = lowest) in the 3D view from the start.
    #[arg(long, value_name = "N")]
    show_mode: Option<usize>,
    /// Open lesson N (1…6) at the start: it sets up its run, asks for a prediction and
    /// explains the run.
    #[arg(long, value_name = "N")]
    lesson: Option<usize>,
    /// Lessons without the prediction step: each run plays at once (a demo).
    #[arg(long)]
    no_predict: bool,
    /// Record the 3D view from the start to this clip (.mp4 needs ffmpeg, or .gif), until the
    /// window closes (Record / Ctrl+R in the window does the same).
    #[arg(long, value_name = "FILE")]
    record: Option<std::path::PathBuf>,
    /// Clips (--record, Record, Ctrl+R) show the whole window — panels, plots and the 3D view —
    /// instead of the 3D view with its HUD line (also a choice in View).
    #[arg(long)]
    record_window: bool,
    /// The projector look for this session: high contrast, type 1.3 × larger, lines twice as
    /// thick (also in View, where the choice is kept with the zoom for the next start).
    #[arg(long)]
    projector: bool,
    /// The window's language: en, de (German, decimal comma) or pseudo (every text doubled, to
    /// see where a longer language is cut); default: the system locale (LC_ALL, LC_MESSAGES,
    /// LANG), English unless it is German.
    #[arg(long, value_name = "LANG")]
    lang: Option<String>,
    /// Open this study's table (CSV or Parquet, as `acmlab study --out` wrote it) in the
    /// "Design study" section: its outcomes and, for a Saltelli study, its Sobol indices.
    #[arg(long, value_name = "FILE")]
    study: Option<std::path::PathBuf>,
    /// Overlay this measured flap curve (CSV of t_s and angle_deg, as *Measured data*'s Import
    /// reads it) from the start, with the section open (its Fit… calibrates to it).
    #[arg(long, value_name = "FILE")]
    measured: Option<std::path::PathBuf>,
}

pub fn run(args: GuiArgs) -> anyhow::Result<()> {
    let language = match &args.lang {
        Some(code) => acmlab::i18n::Language::parse(code).map_err(|e| InputError(e.into()))?,
        None => acmlab::i18n::Language::from_environment(),
    };
    acmlab::i18n::set_process_language(language);
    let preset = load_preset(&args.preset, &[])?;
    let scene = args.preset.scene()?;
    if let Some(s) = args.exit_after {
        check_range("--exit-after", s, 0.1, 86_400.0, "s")?;
    }
    if let Some(t) = args.time {
        check_range("--time", t, 0.0, 600.0, "s")?;
    }
    if let Some(n) = args.lesson
        && !(1..=acmlab::lessons::LESSON_COUNT).contains(&n)
    {
        return Err(InputError(anyhow!(
            "--lesson {n}: allowed 1 … {}",
            acmlab::lessons::LESSON_COUNT
        ))
        .into());
    }
    if args.screenshot.is_some() && args.exit_after.is_none() {
        return Err(InputError(anyhow!(
            "--screenshot needs --exit-after (it is taken just before the window closes)"
        ))
        .into());
    }
    // Fail before opening the window when the screenshot cannot be written.
    if let Some(path) = &args.screenshot {
        acmlab::io::AtomicFile::check_writable(path)?;
    }
    if let Some(path) = &args.record {
        acmlab::app::recorder::ClipFormat::of(path)
            .map_err(|e| InputError(anyhow!("--record {e}")))?;
        acmlab::io::AtomicFile::check_writable(path)?;
    }
    if let Some(path) = &args.study
        && !path.is_file()
    {
        return Err(InputError(anyhow!(
            "--study {}: no such file (a study's table, as acmlab study --out wrote it)",
            path.display()
        ))
        .into());
    }
    if let Some(path) = &args.measured {
        acmlab::analysis::measured::load_measured(path)
            .map_err(|e| InputError(anyhow!("--measured: {e}")))?;
    }
    let mut open = args.open.clone();
    if args.study.is_some() && !open.iter().any(|p| p == "study") {
        open.push("study".into());
    }
    if args.measured.is_some() && !open.iter().any(|p| p == "measured") {
        open.push("measured".into());
    }
    const PANELS: [&str; 12] = [
        "lessons",
        "control",
        "compare",
        "response",
        "modes",
        "hysteresis",
        "measured",
        "view",
        "advanced",
        "performance",
        "scene",
        "study",
    ];
    if let Some(bad) = open.iter().find(|p| !PANELS.contains(&p.as_str())) {
        return Err(InputError(anyhow!("--open {bad}: allowed {}", PANELS.join(", "))).into());
    }
    if !app::display_available() {
        return Err(InputError(anyhow!(
            "no display (DISPLAY is not set): the window needs X11; run headless with `acmlab simulate`, `acmlab render`, `acmlab analytic` or `acmlab sweep` (see acmlab --help)"
        ))
        .into());
    }
    app::run(
        preset,
        GuiOptions {
            quit_after_s: args.exit_after,
            report_fps: args.report_fps,
            paused: args.paused,
            start_time_s: args.time.unwrap_or(0.0),
            screenshot: args.screenshot,
            open_panels: open,
            show_mode: args.show_mode,
            lesson: args.lesson,
            scene_lesson: scene.as_ref().and_then(|s| s.lesson),
            perspective: scene
                .as_ref()
                .is_some_and(|s| s.camera.as_deref() == Some("perspective")),
            predict: !args.no_predict,
            record: args.record,
            record_window: args.record_window,
            projector: args.projector,
            settings_file: None,
            study: args.study,
            measured: args.measured,
        },
    )
    .map_err(|e| anyhow!("the window failed: {e}"))
}
