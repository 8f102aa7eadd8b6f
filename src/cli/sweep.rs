//! `acmlab sweep`: frequency response of the multibody model beside the analytic 1-DOF curve.

use std::path::PathBuf;

use acmlab::io::AtomicFile;
use acmlab::model::Override;
use acmlab::sim::SimOptions;
use acmlab::sweep::{log_frequencies, response_figure, sweep, to_table};
use anyhow::anyhow;

use super::InputError;
use super::common::{PresetArgs, check_range, load_preset, step_text};
use super::simulate::{LateProgress, NumericsArgs};

#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    preset: PresetArgs,
    #[command(flatten)]
    numerics: NumericsArgs,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.1)]
    from: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 20.0)]
    to: f64,
    /// Number of frequencies (log-spaced).
    #[arg(long, default_value_t = 40)]
    points: usize,
    /// Voltage amplitude, V.
    #[arg(long, default_value_t = 750.0, allow_negative_numbers = true)]
    voltage: f64,
    /// Cycles per burst.
    #[arg(long, default_value_t = 10)]
    cycles: i64,
    /// Free decay simulated after each burst, s.
    #[arg(long, default_value_t = 4.0)]
    decay: f64,
    /// Write frequency_hz,mean_deg,amplitude_deg,phase_lag_deg,analytic_amplitude_deg,… as CSV.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Draw the response as a PNG chart.
    #[arg(long, value_name = "FILE.png")]
    plot: Option<PathBuf>,
    /// Write --csv for a spreadsheet: `de` (`;` and decimal commas) or `en`, with a first
    /// line naming the scene; `plain` (the default) as programs read it.
    #[arg(long, value_name = "STYLE", default_value = "plain", value_parser = acmlab::io::Spreadsheet::parse)]
    spreadsheet: acmlab::io::Spreadsheet,
}

pub fn run(args: SweepArgs) -> anyhow::Result<()> {
    check_range("--from", args.from, 1e-3, 200.0, "Hz")?;
    check_range("--to", args.to, args.from, 200.0, "Hz")?;
    check_range("--decay", args.decay, 0.0, 60.0, "s")?;
    if !(1..=500).contains(&args.points) {
        return Err(InputError(anyhow!(
            "--points = {}: must be within 1 … 500",
            args.points
        ))
        .into());
    }
    let mut overrides = vec![
        Override::float("excitation.voltage_amplitude_v", args.voltage),
        Override::integer("excitation.cycles", args.cycles),
        Override::float("excitation.frequency_hz", args.to),
    ];
    overrides.extend(args.numerics.overrides());
    let preset = load_preset(&args.preset, &overrides)?;
    let csv_file = args.csv.as_deref().map(AtomicFile::create).transpose()?;
    let plot_file = args.plot.as_deref().map(AtomicFile::create).transpose()?;
    let frequencies = log_frequencies(args.from, args.to, args.points);
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    let progress = std::sync::Mutex::new(LateProgress::new(frequencies.len() as u64, "sweeping"));
    let started = std::time::Instant::now();
    let points = sweep(&preset, &frequencies, args.decay, threads, &|done| {
        if let Ok(mut p) = progress.lock() {
            p.set(done as u64);
        }
    })?;
    if let Ok(p) = progress.into_inner() {
        p.finish();
    }
    let analogue = acmlab::sim::FlapAnalogue::of(&preset)?;
    let osc = analogue.oscillator();
    let meter = acmlab::sim::numerical_damping::measure(&preset, SimOptions::from_preset(&preset));
    println!(
        "{:>10} {:>10} {:>12} {:>10} {:>12}",
        "f Hz", "mean °", "amplitude °", "lag °", "analytic °"
    );
    for p in &points {
        println!(
            "{:>10.3} {:>10.3} {:>12.3} {:>10.1} {:>12.3}",
            p.frequency_hz, p.mean_deg, p.amplitude_deg, p.phase_lag_deg, p.analytic_amplitude_deg
        );
    }
    let peak = points
        .iter()
        .filter(|p| p.amplitude_deg.is_finite())
        .max_by(|a, b| a.amplitude_deg.total_cmp(&b.amplitude_deg));
    if let Some(p) = peak {
        println!(
            "largest forced amplitude ±{:.2}° at {:.3} Hz (f0 of the 1-DOF analogue {:.3} Hz)",
            p.amplitude_deg,
            p.frequency_hz,
            osc.natural_frequency_hz()
        );
    }
    match meter {
        Ok(meter) => println!(
            "numerical damping of the flap mode at dt = {} s: ζ(dt) − ζ(reference) = {:+.2e} vs ζ = {:.4}{}",
            step_text(meter.time_step_s),
            meter.numerical(),
            meter.zeta_reference,
            if meter.share().abs() > 0.1 {
                "  WARNING: more than 10 % of ζ"
            } else {
                ""
            }
        ),
        Err(acmlab::sim::SimError::OutsideOneStepMap(what)) => {
            println!(
                "numerical damping of the flap mode: not measured (the one-step map holds viscous dampers only, not {what})"
            )
        }
        Err(e) => return Err(e.into()),
    }
    println!(
        "{} frequencies in {:.1} s on {threads} threads",
        points.len(),
        started.elapsed().as_secs_f64()
    );
    if let Some(file) = csv_file {
        let path = file.path().display().to_string();
        let title = super::common::scene_title(&preset, "frequency response");
        to_table(&points).save_csv_for(file, args.spreadsheet, &title)?;
        println!("wrote {path}");
    }
    if let Some(file) = plot_file {
        let path = file.path().display().to_string();
        let img = response_figure(
            &preset,
            &points,
            &analogue,
            (args.from, args.to),
            args.voltage,
            args.cycles,
        )?;
        let mut bytes = Vec::new();
        img.write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(|e| anyhow!("cannot encode {path}: {e}"))?;
        file.write_all_and_commit(&bytes)?;
        println!("wrote {path}");
    }
    Ok(())
}
