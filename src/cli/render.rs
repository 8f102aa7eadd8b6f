//! `acmlab render`: frame sequences (PNG, GIF, MP4) and stills of a simulated run.
//! The simulation runs once and records a snapshot per video frame; frames are rendered on
//! the GPU (software rasteriser on GPU-less machines) and encoded on worker threads.

use std::path::{Path, PathBuf};
use std::time::Instant;

use acmlab::io::AtomicFile;
use acmlab::render::{Camera, CameraPreset};
use acmlab::run::{RunRequest, steps_for};
use acmlab::still::{StillError, StillView, render_still};
use acmlab::view::{FrameRenderer, LayerColoring, Overlays};

use acmlab::view::frame_sinks::{FrameSinks, which_ffmpeg, write_png};
use anyhow::anyhow;

use super::InputError;
use super::common::{ExcitationArgs, PresetArgs, check_range};
use super::simulate::{LateProgress, NumericsArgs};

/// Colouring of the MFC layers on the command line.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Coloring {
    /// Copper/amber.
    #[default]
    Material,
    /// By voltage.
    Voltage,
    /// By strain.
    Strain,
}

/// Drawing options shared by rendering subcommands.
#[derive(clap::Args, Debug, Clone)]
pub struct ViewArgs {
    /// Frame width, px.
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    /// Frame height, px.
    #[arg(long, default_value_t = 720)]
    pub height: u32,
    /// Camera: front (orthographic side view, the paper's Fig. 1; the default, or a --scene's)
    /// or perspective.
    #[arg(long)]
    pub camera: Option<CameraPreset>,
    /// Multisampling (1, 2, 4; capped by the adapter).
    #[arg(long, default_value_t = 4)]
    pub msaa: u32,
    /// Draw the spring-dampers, coloured by their load.
    #[arg(long)]
    pub springs: bool,
    /// Colour the MFC layers.
    #[arg(long, value_enum, default_value_t = Coloring::Material)]
    pub coloring: Coloring,
    /// Draw the path of the flap tip.
    #[arg(long)]
    pub trace: bool,
    /// Display exaggeration of the MFC extension (1 = true scale).
    #[arg(long, default_value_t = 1.0)]
    pub exaggeration: f32,
    /// Leave out the HUD band.
    #[arg(long)]
    pub no_hud: bool,
}

impl ViewArgs {
    /// Checks sizes and factors; the overlays they ask for.
    pub fn overlays(&self) -> anyhow::Result<Overlays> {
        Ok(self.still_view()?.overlays)
    }

    /// The still's settings, checked.
    pub fn still_view(&self) -> anyhow::Result<StillView> {
        let view = StillView {
            width: self.width,
            height: self.height,
            camera: self.camera.unwrap_or_default(),
            msaa: self.msaa,
            overlays: Overlays {
                springs: self.springs,
                layer_coloring: match self.coloring {
                    Coloring::Material => LayerColoring::Material,
                    Coloring::Voltage => LayerColoring::Voltage,
                    Coloring::Strain => LayerColoring::Strain,
                },
                trace: self.trace,
                exaggeration: self.exaggeration,
            },
            hud: !self.no_hud,
        };
        view.check(["--width", "--height", "--msaa", "--exaggeration"])
            .map_err(|e| InputError(anyhow!("{e}")))?;
        Ok(view)
    }
}

#[derive(clap::Args, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    excitation: ExcitationArgs,
    #[command(flatten)]
    preset: PresetArgs,
    #[command(flatten)]
    numerics: NumericsArgs,
    #[command(flatten)]
    view: ViewArgs,
    /// Simulated time, s (default: the burst plus 6 s of free decay).
    #[arg(long, value_name = "S")]
    duration: Option<f64>,
    /// Video frames per second of simulated time.
    #[arg(long, default_value_t = 30.0)]
    fps: f64,
    /// Render one frame at this time, s (then --out is the PNG file).
    #[arg(long, value_name = "T")]
    still: Option<f64>,
    /// Output: a folder for frame_00000.png … (created if missing), or the PNG of --still.
    #[arg(long, value_name = "PATH")]
    out: Option<PathBuf>,
    /// Also write an animated GIF.
    #[arg(long, value_name = "FILE")]
    gif: Option<PathBuf>,
    /// Also write an MP4 (needs ffmpeg on PATH).
    #[arg(long, value_name = "FILE")]
    mp4: Option<PathBuf>,
    /// Animate mode N of the linearised mechanism (1 = lowest; see `acmlab modes`) instead of
    /// simulating a run.
    #[arg(long, value_name = "N")]
    mode: Option<usize>,
    /// Operating point of --mode: voltage held on both MFCs, V.
    #[arg(
        long,
        value_name = "V",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    held_voltage: f64,
    /// Display amplitude of --mode: the largest joint (or the flap) swings ± this, °.
    #[arg(long, value_name = "DEG", default_value_t = 5.0)]
    mode_amplitude: f64,
    /// Displayed duration of one period of --mode, s (the mode is slowed or sped up to it).
    #[arg(long, value_name = "S", default_value_t = 2.0)]
    mode_period: f64,
}

/// Checks that `dir` exists (creating it if its parent does) and can be written into.
fn prepare_dir(dir: &Path) -> anyhow::Result<()> {
    if dir.exists() && !dir.is_dir() {
        return Err(InputError(anyhow!(
            "--out {}: exists and is not a folder",
            dir.display()
        ))
        .into());
    }
    if !dir.exists() {
        std::fs::create_dir(dir).map_err(|e| {
            InputError(anyhow!(
                "--out {}: cannot create the folder: {e}",
                dir.display()
            ))
        })?;
    }
    tempfile::Builder::new()
        .prefix(".acmlab-probe")
        .tempfile_in(dir)
        .map_err(|e| {
            InputError(anyhow!(
                "--out {}: folder is not writable: {e}",
                dir.display()
            ))
        })?;
    Ok(())
}

pub fn run(args: RenderArgs) -> anyhow::Result<()> {
    let (preset, options) = args.numerics.load(&args.preset, &args.excitation)?;
    let overlays = args.view.overlays()?;
    // A scene's camera, unless --camera names one.
    let mut args = args;
    if args.view.camera.is_none()
        && let Some(c) = args.preset.scene()?.and_then(|s| s.camera)
    {
        args.view.camera = Some(c.parse().map_err(|e: String| anyhow!("--scene: {e}"))?);
    }
    let camera = Camera::preset(args.view.camera.unwrap_or_default());
    if let Some(n) = args.mode {
        return render_mode(&args, &preset, n, &camera, &overlays);
    }
    let excitation = acmlab::excitation::Excitation::from_params(&preset.excitation);
    let duration = args
        .duration
        .unwrap_or(excitation.end_time_s().unwrap_or(4.0) + 6.0);
    check_range("--duration", duration, 1e-3, 3600.0, "s")?;
    check_range("--fps", args.fps, 1.0, 240.0, "frames/s")?;
    let Some(out) = args.out.clone() else {
        return Err(InputError(anyhow!(
            "--out is required: a folder for the frames, or the PNG file of --still"
        ))
        .into());
    };

    if let Some(t) = args.still {
        check_range("--still", t, 0.0, 3600.0, "s")?;
        let file = AtomicFile::create(&out)?; // fail early on an unwritable path
        drop(file);
        let still = render_still(&preset, options, t, &args.view.still_view()?, None).map_err(
            |e| match e {
                StillError::Run(e) => super::common::run_error(e),
                other => anyhow::Error::new(other),
            },
        )?;
        eprintln!("rendered on {} ({}× MSAA)", still.adapter, still.msaa);
        let img = still.image;
        write_png(&out, &img)?;
        println!(
            "wrote {} ({}×{}, t = {t} s, φ = {:.2}°)",
            out.display(),
            img.width(),
            img.height(),
            still.flap_deg
        );
        return Ok(());
    }

    // One frame per 1/fps of simulated time, starting at t = 0: duration × fps frames.
    let frame_count = ((duration * args.fps) - 1e-9).ceil().max(1.0) as usize;
    if frame_count > 100_000 {
        return Err(InputError(anyhow!(
            "{frame_count} frames (--duration × --fps) is more than 100000"
        ))
        .into());
    }
    prepare_dir(&out)?;
    let gif_file = args.gif.as_deref().map(AtomicFile::create).transpose()?;
    check_mp4(&args)?;
    let mp4_probe = args.mp4.as_deref().map(AtomicFile::create).transpose()?;
    drop(mp4_probe);

    // 1. Simulate once, recording a snapshot per video frame.
    let started = Instant::now();
    let times: Vec<f64> = (0..frame_count).map(|i| i as f64 / args.fps).collect();
    let last = times.last().copied().unwrap_or(0.0);
    let mut bar = LateProgress::new(steps_for(last, options.time_step_s), "simulating");
    let mut progress = |done: u64, _total: u64| bar.set(done);
    let run = RunRequest::new(&preset, options, last)
        .preset_tolerance()
        .snapshots_at(times)
        .progress(&mut progress)
        .run()
        .map_err(super::common::run_error)?;
    bar.finish();
    let snaps = run.snapshots;
    let sim_s = started.elapsed().as_secs_f64();

    // 2. Render on this thread; PNG, GIF and MP4 encoders stream behind bounded queues.
    let mut frames = FrameRenderer::new(args.view.width, args.view.height, args.view.msaa)?;
    eprintln!(
        "rendering on {} ({}× MSAA)",
        frames.gpu.adapter_name(),
        frames.sample_count()
    );
    let mut sinks = FrameSinks::open(
        Some(out.clone()),
        gif_file,
        args.mp4.clone(),
        (args.view.width, args.view.height),
        args.fps,
    );
    let render_started = Instant::now();
    let mut progress = LateProgress::new(frame_count as u64, "rendering");
    let trace_len = (2.0 * args.fps) as usize;
    for (i, snap) in snaps.iter().enumerate() {
        let from = i.saturating_sub(trace_len);
        let trace: Vec<f64> = snaps[from..=i].iter().map(|s| s.flap_angle_rad).collect();
        let image = frames.frame(
            &preset,
            &run.layout,
            snap,
            &trace,
            &camera,
            &overlays,
            !args.view.no_hud,
        )?;
        if let Err(e) = sinks.push(i, image) {
            sinks.finish()?;
            return Err(e.into());
        }
        progress.set(i as u64 + 1);
    }
    sinks.finish()?;
    progress.finish();
    let render_s = render_started.elapsed().as_secs_f64();
    println!(
        "wrote {frame_count} frames {}×{} to {} ({:.1} frames/s including encoding; simulation {sim_s:.2} s)",
        args.view.width,
        args.view.height,
        out.display(),
        frame_count as f64 / render_s
    );
    for f in [&args.gif, &args.mp4].into_iter().flatten() {
        println!("wrote {}", f.display());
    }
    Ok(())
}

/// `--mp4` needs ffmpeg: refused before any work when it is missing.
fn check_mp4(args: &RenderArgs) -> anyhow::Result<()> {
    if args.mp4.is_some() && which_ffmpeg().is_none() {
        return Err(InputError(anyhow!(
            "--mp4 needs ffmpeg on PATH (apt-get install ffmpeg), or leave it out"
        ))
        .into());
    }
    Ok(())
}

/// `render --mode N`: one animated mode of the linearised mechanism, two displayed periods.
fn render_mode(
    args: &RenderArgs,
    preset: &acmlab::model::Preset,
    n: usize,
    camera: &Camera,
    overlays: &Overlays,
) -> anyhow::Result<()> {
    check_range(
        "--held-voltage",
        args.held_voltage,
        preset.excitation.voltage_min_v,
        preset.excitation.voltage_max_v,
        "V",
    )?;
    check_range("--mode-amplitude", args.mode_amplitude, 0.01, 30.0, "°")?;
    check_range("--mode-period", args.mode_period, 0.2, 60.0, "s")?;
    check_range("--fps", args.fps, 1.0, 240.0, "frames/s")?;
    let Some(out) = args.out.clone() else {
        return Err(InputError(anyhow!("--out is required: a folder for the frames")).into());
    };
    let modal = acmlab::sim::ModalAnalysis::at_voltage(preset, args.held_voltage)?;
    let count = modal.modes.len();
    let Some(mode) = n.checked_sub(1).and_then(|i| modal.modes.get(i)) else {
        return Err(InputError(anyhow!("--mode = {n}: must be within 1 … {count}")).into());
    };
    prepare_dir(&out)?;
    let gif_file = args.gif.as_deref().map(AtomicFile::create).transpose()?;
    let frames_per_period = (args.fps * args.mode_period).round().max(4.0) as usize;
    let frame_count = 2 * frames_per_period;
    let slow = args.mode_period * mode.natural_frequency_hz;
    let mut hud = vec![
        format!(
            "mode {n} of {count} at {} V held: f_n = {:.4} Hz, {}, ζ = {:.3}, flap share {:.3}",
            args.held_voltage,
            mode.natural_frequency_hz,
            if mode.damped_frequency_hz > 0.0 {
                format!("f_d = {:.4} Hz", mode.damped_frequency_hz)
            } else {
                "over-damped".to_string()
            },
            mode.damping_ratio,
            mode.flap_participation
        ),
        format!(
            "shown: largest joint ±{}° (exaggerated), undamped, time slowed {}:1 (one period in {} s)",
            args.mode_amplitude,
            if slow < 10.0 {
                format!("{slow:.1}")
            } else {
                format!("{slow:.0}")
            },
            args.mode_period
        ),
    ];
    if slow < 1.0 {
        hud[1] = format!(
            "shown: largest joint ±{}° (exaggerated), undamped, time sped up {:.1}:1 (one period in {} s)",
            args.mode_amplitude,
            1.0 / slow,
            args.mode_period
        );
    }
    check_mp4(args)?;
    let mut frames = FrameRenderer::new(args.view.width, args.view.height, args.view.msaa)?;
    let mut sinks = FrameSinks::open(
        Some(out.clone()),
        gif_file,
        args.mp4.clone(),
        (args.view.width, args.view.height),
        args.fps,
    );
    for i in 0..frame_count {
        let phase = std::f64::consts::TAU * i as f64 / frames_per_period as f64;
        let config = modal.animated(n - 1, args.mode_amplitude.to_radians(), phase);
        let snap = modal.snapshot(&config);
        let img =
            frames.frame_labelled(preset, &modal.linear.layout, &snap, camera, overlays, &hud)?;
        if let Err(e) = sinks.push(i, img) {
            sinks.finish()?;
            return Err(e.into());
        }
    }
    sinks.finish()?;
    println!(
        "wrote {frame_count} frames of mode {n} ({:.4} Hz) to {}",
        mode.natural_frequency_hz,
        out.display()
    );
    for f in [&args.gif, &args.mp4].into_iter().flatten() {
        println!("wrote {}", f.display());
    }
    Ok(())
}
