//! `acmlab render`: frame sequences (PNG, GIF, MP4) and stills of a simulated run.
//! The simulation runs once and records a snapshot per video frame; frames are rendered on
//! the GPU (software rasteriser on GPU-less machines) and encoded on worker threads.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Instant;

use acmlab::io::AtomicFile;
use acmlab::render::{Camera, CameraPreset, offscreen::MAX_SIDE};
use acmlab::sim::{Simulation, Snapshot};
use acmlab::view::{FrameRenderer, LayerColoring, Overlays};
use anyhow::{Context, anyhow};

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
    /// Camera: front (orthographic side view, the paper's Fig. 1) or perspective.
    #[arg(long, default_value = "front")]
    pub camera: CameraPreset,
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
        for (flag, v) in [("--width", self.width), ("--height", self.height)] {
            if !(16..=MAX_SIDE).contains(&v) {
                return Err(
                    InputError(anyhow!("{flag} = {v}: must be within 16 … {MAX_SIDE} px")).into(),
                );
            }
        }
        if u64::from(self.width) * u64::from(self.height) > 4096 * 4096 {
            return Err(InputError(anyhow!(
                "{}×{} px is more than 4096×4096 px",
                self.width,
                self.height
            ))
            .into());
        }
        check_range("--exaggeration", f64::from(self.exaggeration), 1.0, 1e5, "")?;
        if !matches!(self.msaa, 1 | 2 | 4 | 8) {
            return Err(InputError(anyhow!("--msaa = {}: allowed 1, 2, 4, 8", self.msaa)).into());
        }
        Ok(Overlays {
            springs: self.springs,
            layer_coloring: match self.coloring {
                Coloring::Material => LayerColoring::Material,
                Coloring::Voltage => LayerColoring::Voltage,
                Coloring::Strain => LayerColoring::Strain,
            },
            trace: self.trace,
            exaggeration: self.exaggeration,
        })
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

/// A frame to encode.
struct Job {
    index: usize,
    image: image::RgbaImage,
}

fn write_png(path: &Path, img: &image::RgbaImage) -> anyhow::Result<()> {
    let mut file = AtomicFile::create(path)?;
    let encoder = image::codecs::png::PngEncoder::new_with_quality(
        &mut file,
        image::codecs::png::CompressionType::Fast,
        image::codecs::png::FilterType::Adaptive,
    );
    image::ImageEncoder::write_image(
        encoder,
        img.as_raw(),
        img.width(),
        img.height(),
        image::ExtendedColorType::Rgba8,
    )
    .with_context(|| format!("cannot encode {}", path.display()))?;
    file.commit()?;
    Ok(())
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
    let camera = Camera::preset(args.view.camera);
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
        let mut sim =
            Simulation::with_options(&preset, options).context("cannot start the simulation")?;
        let mut trace = Vec::new();
        while sim.time_s() + 0.5 * sim.time_step_s() < t {
            sim.step()?;
            trace.push(sim.flap_angle_rad());
        }
        let keep = trace.len().saturating_sub(2000);
        let trace: Vec<f64> = trace[keep..].iter().step_by(20).copied().collect();
        let mut frames = FrameRenderer::new(args.view.width, args.view.height, args.view.msaa)?;
        eprintln!(
            "rendering on {} ({}× MSAA)",
            frames.gpu.adapter_name(),
            frames.sample_count()
        );
        let img = frames.frame(
            &preset,
            sim.layout(),
            &sim.snapshot(),
            &trace,
            &camera,
            &overlays,
            !args.view.no_hud,
        )?;
        write_png(&out, &img)?;
        println!(
            "wrote {} ({}×{}, t = {t} s, φ = {:.2}°)",
            out.display(),
            img.width(),
            img.height(),
            sim.flap_angle_rad().to_degrees()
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
    if args.mp4.is_some() && which_ffmpeg().is_none() {
        return Err(InputError(anyhow!(
            "--mp4 needs ffmpeg on PATH (apt-get install ffmpeg), or leave it out"
        ))
        .into());
    }
    let mp4_probe = args.mp4.as_deref().map(AtomicFile::create).transpose()?;
    drop(mp4_probe);

    // 1. Simulate once, recording a snapshot per video frame.
    let started = Instant::now();
    let mut sim =
        Simulation::with_options(&preset, options).context("cannot start the simulation")?;
    let mut snaps: Vec<Snapshot> = Vec::with_capacity(frame_count);
    let mut progress = LateProgress::new(frame_count as u64, "simulating");
    for i in 0..frame_count {
        sim.run_until(i as f64 / args.fps)?;
        snaps.push(sim.snapshot());
        progress.set(i as u64 + 1);
    }
    progress.finish();
    let sim_s = started.elapsed().as_secs_f64();

    // 2. Render on this thread, encode on workers.
    let mut frames = FrameRenderer::new(args.view.width, args.view.height, args.view.msaa)?;
    eprintln!(
        "rendering on {} ({}× MSAA)",
        frames.gpu.adapter_name(),
        frames.sample_count()
    );
    let (tx, rx) = mpsc::sync_channel::<Job>(4);
    let rx = std::sync::Arc::new(std::sync::Mutex::new(rx));
    let want_gif = gif_file.is_some();
    let (gif_tx, gif_rx) = mpsc::channel::<Job>();
    let workers: Vec<_> = (0..2)
        .map(|_| {
            let rx = rx.clone();
            let dir = out.clone();
            let gif_tx = gif_tx.clone();
            std::thread::spawn(move || -> anyhow::Result<()> {
                loop {
                    let job = match rx.lock() {
                        Ok(guard) => guard.recv(),
                        Err(_) => return Err(anyhow!("encoder queue poisoned")),
                    };
                    let Ok(job) = job else { return Ok(()) };
                    write_png(&dir.join(format!("frame_{:05}.png", job.index)), &job.image)?;
                    if want_gif {
                        let _ = gif_tx.send(job);
                    }
                }
            })
        })
        .collect();
    drop(gif_tx);
    let render_started = Instant::now();
    let mut progress = LateProgress::new(frame_count as u64, "rendering");
    let trace_len = (2.0 * args.fps) as usize;
    for (i, snap) in snaps.iter().enumerate() {
        let from = i.saturating_sub(trace_len);
        let trace: Vec<f64> = snaps[from..=i].iter().map(|s| s.flap_angle_rad).collect();
        let image = frames.frame(
            &preset,
            sim.layout(),
            snap,
            &trace,
            &camera,
            &overlays,
            !args.view.no_hud,
        )?;
        if tx.send(Job { index: i, image }).is_err() {
            break;
        }
        progress.set(i as u64 + 1);
    }
    drop(tx);
    for w in workers {
        w.join()
            .map_err(|_| anyhow!("an encoder thread panicked"))??;
    }
    progress.finish();
    let render_s = render_started.elapsed().as_secs_f64();
    println!(
        "wrote {frame_count} frames {}×{} to {} ({:.1} frames/s including PNG encoding; simulation {sim_s:.2} s)",
        args.view.width,
        args.view.height,
        out.display(),
        frame_count as f64 / render_s
    );
    if let Some(file) = gif_file {
        let path = file.path().display().to_string();
        let mut jobs: Vec<Job> = gif_rx.iter().collect();
        jobs.sort_by_key(|j| j.index);
        write_gif(file, &jobs, args.fps)?;
        println!("wrote {path}");
    }
    if let Some(mp4) = &args.mp4 {
        encode_mp4(&out, mp4, args.fps)?;
        println!("wrote {}", mp4.display());
    }
    Ok(())
}

fn write_gif(mut file: AtomicFile, jobs: &[Job], fps: f64) -> anyhow::Result<()> {
    let Some(first) = jobs.first() else {
        return Ok(());
    };
    let (w, h) = (first.image.width() as u16, first.image.height() as u16);
    {
        let mut encoder = gif::Encoder::new(&mut file, w, h, &[]).context("gif")?;
        encoder.set_repeat(gif::Repeat::Infinite).context("gif")?;
        let delay = (100.0 / fps).round().max(1.0) as u16;
        for job in jobs {
            let mut rgba = job.image.as_raw().clone();
            let mut frame = gif::Frame::from_rgba_speed(w, h, &mut rgba, 20);
            frame.delay = delay;
            encoder.write_frame(&frame).context("gif frame")?;
        }
    }
    file.commit()?;
    Ok(())
}

fn which_ffmpeg() -> Option<PathBuf> {
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|p| p.join("ffmpeg"))
            .find(|p| p.is_file())
    })
}

fn encode_mp4(dir: &Path, mp4: &Path, fps: f64) -> anyhow::Result<()> {
    let parent = mp4
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let temp = tempfile::Builder::new()
        .prefix(".acmlab-")
        .suffix(".mp4")
        .tempfile_in(parent)?;
    let status = std::process::Command::new("ffmpeg")
        .args([
            "-loglevel",
            "error",
            "-y",
            "-framerate",
            &fps.to_string(),
            "-i",
        ])
        .arg(dir.join("frame_%05d.png"))
        .args([
            "-pix_fmt",
            "yuv420p",
            "-vf",
            "pad=ceil(iw/2)*2:ceil(ih/2)*2",
        ])
        .arg(temp.path())
        .status()
        .context("cannot run ffmpeg")?;
    if !status.success() {
        return Err(anyhow!("ffmpeg failed ({status})"));
    }
    temp.persist(mp4)
        .map_err(|e| anyhow!("cannot write {}: {}", mp4.display(), e.error))?;
    acmlab::io::make_readable(mp4);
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
    let mut frames = FrameRenderer::new(args.view.width, args.view.height, args.view.msaa)?;
    let mut jobs = Vec::new();
    for i in 0..frame_count {
        let phase = std::f64::consts::TAU * i as f64 / frames_per_period as f64;
        let config = modal.animated(n - 1, args.mode_amplitude.to_radians(), phase);
        let snap = modal.snapshot(&config);
        let img =
            frames.frame_labelled(preset, &modal.linear.layout, &snap, camera, overlays, &hud)?;
        write_png(&out.join(format!("frame_{i:05}.png")), &img)?;
        if gif_file.is_some() {
            jobs.push(Job {
                index: i,
                image: img,
            });
        }
    }
    println!(
        "wrote {frame_count} frames of mode {n} ({:.4} Hz) to {}",
        mode.natural_frequency_hz,
        out.display()
    );
    if let Some(file) = gif_file {
        let path = file.path().display().to_string();
        write_gif(file, &jobs, args.fps)?;
        println!("wrote {path}");
    }
    if let Some(mp4) = &args.mp4 {
        encode_mp4(&out, mp4, args.fps)?;
        println!("wrote {}", mp4.display());
    }
    Ok(())
}
