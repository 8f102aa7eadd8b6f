//! `acmlab sweep`: frequency response of the multibody model beside the analytic 1-DOF curve.

use std::path::PathBuf;

use acmlab::io::AtomicFile;
use acmlab::model::Override;
use acmlab::sim::{LinearModel, SimOptions};
use acmlab::sweep::{linear_response, log_frequencies, sweep, to_table};
use acmlab::view::sweep_chart::{Series, SweepChart};
use anyhow::anyhow;

use super::InputError;
use super::common::{PresetArgs, check_range, load_preset};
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
    let meter = acmlab::sim::numerical_damping::measure(&preset, SimOptions::from_preset(&preset))?;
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
    println!(
        "numerical damping of the flap mode at dt = {} s: ζ(dt) − ζ(reference) = {:+.2e} vs ζ = {:.4}{}",
        meter.time_step_s,
        meter.numerical(),
        meter.zeta_reference,
        if meter.share().abs() > 0.1 {
            "  WARNING: more than 10 % of ζ"
        } else {
            ""
        }
    );
    println!(
        "{} frequencies in {:.1} s on {threads} threads",
        points.len(),
        started.elapsed().as_secs_f64()
    );
    if let Some(file) = csv_file {
        let path = file.path().display().to_string();
        to_table(&points).save_csv(file)?;
        println!("wrote {path}");
    }
    if let Some(file) = plot_file {
        let path = file.path().display().to_string();
        let top = points
            .iter()
            .flat_map(|p| [p.amplitude_deg, p.mean_deg, p.analytic_amplitude_deg])
            .filter(|v| v.is_finite())
            .fold(5.0f64, f64::max);
        // Bode curves of the linear model on a fine grid: at the operating point (the mean
        // voltage held) and at the start (0 V); their gap at high voltage is the softening.
        let fine = log_frequencies(args.from, args.to, 300);
        let half = 0.5 * args.voltage;
        let bode = |held: f64| -> anyhow::Result<Vec<(f64, f64, f64)>> {
            let lin = LinearModel::condensed(&preset, held)?;
            Ok(fine
                .iter()
                .map(|&f| {
                    let (a, lag) = linear_response(&lin, f, half);
                    (f, a, lag)
                })
                .collect())
        };
        let op = bode(analogue.operating.held_voltage_v)?;
        let start = bode(0.0)?;
        let op_name = format!(
            "linear model, {:.0} V held (f0 {:.3} Hz)",
            analogue.operating.held_voltage_v, analogue.operating.natural_frequency_hz
        );
        let start_name = format!(
            "linear model, 0 V (f0 {:.3} Hz)",
            analogue.start.natural_frequency_hz
        );
        let top = op
            .iter()
            .chain(&start)
            .map(|p| p.1)
            .filter(|v| v.is_finite())
            .fold(top, f64::max)
            .min(3.0 * top);
        let chart = SweepChart {
            title: format!(
                "frequency response, {} V pulsating, {} cycles (rapier3d multibody)",
                args.voltage, args.cycles
            ),
            series: vec![
                Series {
                    name: "forced amplitude ±°",
                    points: points
                        .iter()
                        .map(|p| (p.frequency_hz, p.amplitude_deg))
                        .collect(),
                    color: [200, 60, 40],
                    markers: false,
                },
                Series {
                    name: "analytic 1-DOF amplitude",
                    points: points
                        .iter()
                        .map(|p| (p.frequency_hz, p.analytic_amplitude_deg))
                        .collect(),
                    color: [40, 90, 200],
                    markers: false,
                },
                Series {
                    name: &op_name,
                    points: op.iter().map(|p| (p.0, p.1)).collect(),
                    color: [230, 140, 20],
                    markers: false,
                },
                Series {
                    name: &start_name,
                    points: start.iter().map(|p| (p.0, p.1)).collect(),
                    color: [150, 110, 200],
                    markers: false,
                },
                Series {
                    name: "mean opening °",
                    points: points
                        .iter()
                        .map(|p| (p.frequency_hz, p.mean_deg))
                        .collect(),
                    color: [40, 150, 70],
                    markers: false,
                },
                Series {
                    name: "paper Sec. 7: sim ±4° at 1 Hz, ±1.5° at 2 Hz",
                    points: vec![(1.0, 4.0), (2.0, 1.5)],
                    color: [0, 0, 0],
                    markers: true,
                },
                Series {
                    name: "paper Sec. 7: exp ±2° at 1 Hz, ±0.5° at 2 Hz",
                    points: vec![(1.0, 2.0), (2.0, 0.5)],
                    color: [150, 150, 150],
                    markers: true,
                },
            ],
            f0_hz: osc.natural_frequency_hz(),
            x_range: (args.from, args.to),
            y_range: (0.0, (top * 1.1).ceil()),
        };
        let phase = SweepChart {
            title: "phase lag behind the input's harmonic, °".into(),
            series: vec![
                Series {
                    name: "simulated lag °",
                    points: points
                        .iter()
                        .map(|p| (p.frequency_hz, p.phase_lag_deg))
                        .collect(),
                    color: [200, 60, 40],
                    markers: true,
                },
                Series {
                    name: "analytic 1-DOF lag °",
                    points: points
                        .iter()
                        .map(|p| (p.frequency_hz, p.analytic_phase_lag_deg))
                        .collect(),
                    color: [40, 90, 200],
                    markers: false,
                },
                Series {
                    name: &op_name,
                    points: op.iter().map(|p| (p.0, p.2)).collect(),
                    color: [230, 140, 20],
                    markers: false,
                },
                Series {
                    name: &start_name,
                    points: start.iter().map(|p| (p.0, p.2)).collect(),
                    color: [150, 110, 200],
                    markers: false,
                },
            ],
            f0_hz: osc.natural_frequency_hz(),
            x_range: (args.from, args.to),
            y_range: (0.0, 200.0),
        };
        let upper = chart.draw(1000, 600);
        let lower = phase.draw(1000, 360);
        let mut img = image::RgbaImage::new(1000, 960);
        image::imageops::replace(&mut img, &upper, 0, 0);
        image::imageops::replace(&mut img, &lower, 0, 600);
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
