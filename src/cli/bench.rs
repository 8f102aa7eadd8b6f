//! `acmlab bench`: speed and accuracy of the multibody model — wall time and real-time factor
//! of the 30 s experiment (10 cycles at 0.5 Hz, then decay) for both cell models, and the
//! flap-angle error against a run at a tenth of the time step, for several time steps and
//! integration schemes. Prints a Markdown table (the README's).

use std::time::Instant;

use acmlab::model::Override;
use acmlab::model::{CellFidelity, Preset};
use acmlab::sim::options::DEFAULT_DT_FULL_S;
use acmlab::sim::{SimOptions, Simulation};

use super::common::{PresetArgs, check_range, load_preset};

#[derive(clap::Args, Debug)]
pub struct BenchArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// Simulated time of the experiment, s.
    #[arg(long, value_name = "S", default_value_t = 30.0)]
    duration: f64,
    /// Skip the full-cell model (its dt/10 reference takes about a minute).
    #[arg(long)]
    condensed_only: bool,
    /// Instead: frames per second of the frame-sequence path (1280×720, MSAA 4, HUD).
    #[arg(long)]
    render: bool,
    /// Instead: the study's targets (study vs one simulate per point, --jobs 2 vs 1, overhead).
    #[arg(long)]
    study: bool,
    /// Instead: acmlab's whole process and stepping against the MuJoCo peer, side by side.
    #[arg(long)]
    peer: bool,
    /// The peer's run_peer.py (default: ../shared/peers/mujoco/run_peer.py beside the crate).
    #[arg(long, value_name = "FILE")]
    peer_script: Option<std::path::PathBuf>,
    /// Time steps to test, s.
    #[arg(long, value_name = "S,...", value_delimiter = ',', default_values_t = [4e-3, 2e-3, 1e-3, 5e-4])]
    dts: Vec<f64>,
}

struct Run {
    flap_deg: Vec<f64>,
    wall_s: f64,
}

fn run_once(
    preset: &Preset,
    options: SimOptions,
    duration: f64,
    sample_s: f64,
) -> anyhow::Result<Run> {
    let mut sim = Simulation::with_options(preset, options)?;
    let started = Instant::now();
    let mut flap_deg = Vec::new();
    // Sampled at k·sample_s exactly, interpolated linearly between the steps around it: the
    // first step at or after a sample time lies up to dt after it, which for a dt that does
    // not divide the sample interval (4 or 7 ms against 10 ms) put up to 0.4° of mere timing
    // into the "error" against the dt/10 reference.
    let mut prev = (sim.time_s(), sim.flap_angle_rad().to_degrees());
    let mut k = 0u64;
    let mut push_until = |t: f64, phi: f64, prev: (f64, f64), out: &mut Vec<f64>| {
        while (k as f64) * sample_s <= t + 1e-12 {
            let at = k as f64 * sample_s;
            let w = if t > prev.0 {
                (at - prev.0) / (t - prev.0)
            } else {
                1.0
            };
            out.push(prev.1 + w.clamp(0.0, 1.0) * (phi - prev.1));
            k += 1;
        }
    };
    push_until(prev.0, prev.1, prev, &mut flap_deg);
    while sim.time_s() < duration - 1e-9 {
        sim.step()?;
        let now = (sim.time_s(), sim.flap_angle_rad().to_degrees());
        push_until(now.0, now.1, prev, &mut flap_deg);
        prev = now;
    }
    Ok(Run {
        flap_deg,
        wall_s: started.elapsed().as_secs_f64(),
    })
}

fn errors(a: &[f64], reference: &[f64]) -> (f64, f64) {
    let n = a.len().min(reference.len());
    let (mut max, mut sq) = (0.0f64, 0.0);
    for i in 0..n {
        let e = (a[i] - reference[i]).abs();
        max = max.max(e);
        sq += e * e;
    }
    (max, (sq / n.max(1) as f64).sqrt())
}

fn bench_render(preset: &Preset) -> anyhow::Result<()> {
    use acmlab::render::{Camera, CameraPreset};
    use acmlab::view::{FrameRenderer, Overlays};
    let mut sim = Simulation::new(preset)?;
    let mut snaps = Vec::new();
    for i in 0..120 {
        sim.run_until(i as f64 / 30.0)?;
        snaps.push(sim.snapshot());
    }
    let mut frames = FrameRenderer::new(1280, 720, 4)?;
    let camera = Camera::preset(CameraPreset::Front);
    let overlays = Overlays::default();
    println!(
        "frame-sequence path, 1280×720, {}× MSAA, HUD, on {}",
        frames.sample_count(),
        frames.gpu.adapter_name()
    );
    // Warm-up (pipeline compilation).
    frames.frame(
        preset,
        sim.layout(),
        &snaps[0],
        &[],
        &camera,
        &overlays,
        true,
    )?;
    let t = Instant::now();
    for s in &snaps {
        frames.frame(preset, sim.layout(), s, &[], &camera, &overlays, true)?;
    }
    let render_only = snaps.len() as f64 / t.elapsed().as_secs_f64();
    let dir = tempfile::tempdir()?;
    let (tx, rx) = std::sync::mpsc::sync_channel::<(usize, image::RgbaImage)>(4);
    let rx = std::sync::Arc::new(std::sync::Mutex::new(rx));
    let t = Instant::now();
    let workers: Vec<_> = (0..2)
        .map(|_| {
            let rx = rx.clone();
            let dir = dir.path().to_path_buf();
            std::thread::spawn(move || {
                loop {
                    let job = rx
                        .lock()
                        .map_err(|_| ())
                        .and_then(|g| g.recv().map_err(|_| ()));
                    let Ok((i, img)) = job else { return };
                    let _ = img.save(dir.join(format!("f{i}.png")));
                }
            })
        })
        .collect();
    for (i, s) in snaps.iter().enumerate() {
        let img = frames.frame(preset, sim.layout(), s, &[], &camera, &overlays, true)?;
        tx.send((i, img))?;
    }
    drop(tx);
    for w in workers {
        let _ = w.join();
    }
    let with_png = snaps.len() as f64 / t.elapsed().as_secs_f64();
    println!(
        "| path | frames/s |\n|---|---|\n| render + HUD + readback | {render_only:.1} |\n| … + PNG encoding on 2 worker threads | {with_png:.1} |"
    );
    Ok(())
}

pub fn run(args: BenchArgs) -> anyhow::Result<()> {
    check_range("--duration", args.duration, 0.1, 3600.0, "s")?;
    for &dt in &args.dts {
        check_range("--dts", dt, 1e-5, 1e-2, "s")?;
    }
    if args.peer {
        let script = args
            .peer_script
            .clone()
            .unwrap_or_else(super::bench_peer::default_peer_script);
        return super::bench_peer::run(&script);
    }
    if args.study {
        return super::bench_study::run();
    }
    if args.render {
        return bench_render(&load_preset(&args.preset, &[])?);
    }
    let overrides = [
        Override::float("excitation.frequency_hz", 0.5),
        Override::integer("excitation.cycles", 10),
        Override::float("excitation.voltage_amplitude_v", 750.0),
    ];
    let preset = load_preset(&args.preset, &overrides)?;
    let sample = 0.01;
    println!(
        "experiment: 750 V pulsating, 10 cycles at 0.5 Hz, then decay; {} s simulated",
        args.duration
    );
    println!("error = flap angle against the same scheme at dt/10, sampled every {sample} s\n");
    println!(
        "| cells | dt (ms) | scheme (β, γ) | wall (s) | real-time factor | max error (°) | RMS error (°) |"
    );
    println!("|---|---|---|---|---|---|---|");
    let fidelities: &[CellFidelity] = if args.condensed_only {
        &[CellFidelity::Condensed]
    } else {
        &[CellFidelity::Condensed, CellFidelity::Full]
    };
    for &fidelity in fidelities {
        let schemes: &[(f64, f64)] = match fidelity {
            CellFidelity::Condensed => &[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)],
            CellFidelity::Full => &[(1.0, 1.0)],
        };
        let dts: Vec<f64> = match fidelity {
            CellFidelity::Condensed => args.dts.clone(),
            CellFidelity::Full => vec![DEFAULT_DT_FULL_S],
        };
        for &(beta, gamma) in schemes {
            for &dt in &dts {
                let base = SimOptions {
                    fidelity,
                    time_step_s: dt,
                    damping_compensation: beta,
                    damping_centering: gamma,
                    ..SimOptions::from_preset(&preset)
                };
                let run = run_once(&preset, base, args.duration, sample)?;
                let reference = run_once(
                    &preset,
                    SimOptions {
                        time_step_s: dt / 10.0,
                        ..base
                    },
                    args.duration,
                    sample,
                )?;
                let (max, rms) = errors(&run.flap_deg, &reference.flap_deg);
                println!(
                    "| {fidelity} | {} | ({beta}, {gamma}) | {:.3} | {:.1}× | {max:.4} | {rms:.4} |",
                    dt * 1e3,
                    run.wall_s,
                    args.duration / run.wall_s
                );
            }
        }
    }
    Ok(())
}
