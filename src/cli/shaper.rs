//! `acmlab shaper KIND`: an input shaper's impulses at their exact times, its duration and
//! sensitivity curve (residual vibration over the frequency ratio at ζ, 0.5·ζ and 1.5·ζ; CSV
//! and PNG); `--measure` runs the rapier model shaped and unshaped and prints the residual.

use std::path::PathBuf;

use acmlab::control::shaping::{insensitivity_width, residual_vibration, sensitivity_curve};
use acmlab::io::AtomicFile;
use acmlab::model::{Override, ShaperKind};
use acmlab::run::shaping::{measure_residual, shaped_command};
use acmlab::view::line_chart::{LineChart, Marker};
use acmlab::view::sweep_chart::Series;

use super::common::{ExcitationArgs, PresetArgs, check_range, load_preset, shaping_lines};

#[derive(clap::Args, Debug)]
pub struct ShaperCommandArgs {
    /// The shaper: zv, mzv, zvd, zvdd, ei, ei2, ei3 or si.
    #[arg(value_name = "KIND")]
    kind: ShaperKind,
    #[command(flatten)]
    excitation: ExcitationArgs,
    #[command(flatten)]
    preset: PresetArgs,
    /// Write the sensitivity curve (frequency_ratio, residual, residual_half_zeta,
    /// residual_one_and_half_zeta) as CSV.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Plot the sensitivity curve (PNG).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// Highest frequency ratio of the curve (from 0).
    #[arg(long, value_name = "RATIO", default_value_t = 2.0)]
    up_to: f64,
    /// Run the rapier model with the preset's excitation shaped and unshaped and print the
    /// measured residual (peak-to-peak of the flap after each command ends).
    #[arg(long)]
    measure: bool,
    /// With --measure: simulated time, s (default: burst, shaper and 6 s).
    #[arg(long, value_name = "S", requires = "measure")]
    duration: Option<f64>,
    /// With --measure: plot both flap curves over time (PNG).
    #[arg(long, value_name = "FILE", requires = "measure")]
    measure_plot: Option<PathBuf>,
}

pub fn run(args: ShaperCommandArgs) -> anyhow::Result<()> {
    if args.kind == ShaperKind::None {
        return Err(super::InputError(anyhow::anyhow!(
            "KIND = none: name a shaper (zv, mzv, zvd, zvdd, ei, ei2, ei3, si)"
        ))
        .into());
    }
    if args
        .excitation
        .shaper
        .shaper
        .is_some_and(|k| k != args.kind)
    {
        return Err(super::InputError(anyhow::anyhow!(
            "--shaper differs from KIND = {}: give the kind once",
            args.kind
        ))
        .into());
    }
    check_range("--up-to", args.up_to, 1.1, 10.0, "")?;
    if let Some(d) = args.duration {
        check_range("--duration", d, 0.1, 3600.0, "s")?;
    }
    let mut overrides = args.excitation.overrides();
    overrides.push(Override::text("shaper.kind", args.kind.name()));
    let preset = load_preset(&args.preset, &overrides)?;
    let csv_file = args.csv.as_deref().map(AtomicFile::create).transpose()?;
    for p in [&args.plot, &args.measure_plot].into_iter().flatten() {
        AtomicFile::check_writable(p)?;
    }
    let command = shaped_command(&preset)
        .map_err(|e| super::InputError(anyhow::anyhow!("{e}")))?
        .ok_or_else(|| anyhow::anyhow!("no shaper"))?;
    let report = acmlab::run::ShapingReport {
        command: command.clone(),
        grid_s: 0.0,
        splits: Vec::new(),
        applied: command.train.clone(),
        clipped_steps: 0,
    };
    // The design line only: the grid belongs to a run.
    if let Some(first) = shaping_lines(&report).first() {
        println!("{first}");
    }
    println!("{:>4} {:>16} {:>16}", "#", "time, s", "amplitude");
    for (i, imp) in command.train.impulses().iter().enumerate() {
        println!("{:>4} {:>16.9} {:>16.12}", i + 1, imp.time_s, imp.amplitude);
    }
    println!("duration {:.9} s", command.train.duration_s());
    let mode = command.modes[0];
    let (f, zeta) = (mode.natural_frequency_hz, mode.damping_ratio);
    let impulses = command.train.impulses();
    println!(
        "residual at the design frequency {:.3e} (share of the unshaped); {:.0} % insensitivity: {:.4} of the design frequency ({:.4} Hz wide)",
        residual_vibration(impulses, f, zeta),
        100.0 * 0.05,
        insensitivity_width(impulses, f, zeta, 0.05),
        insensitivity_width(impulses, f, zeta, 0.05) * f,
    );
    let curve = sensitivity_curve(impulses, f, zeta, (0.0, args.up_to), 401);
    if let Some(file) = csv_file {
        let path = file.path().display().to_string();
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record([
            "frequency_ratio",
            "residual",
            "residual_half_zeta",
            "residual_one_and_half_zeta",
        ])?;
        for p in &curve {
            w.write_record(
                [
                    p.frequency_ratio,
                    p.residual,
                    p.residual_half_zeta,
                    p.residual_one_and_half_zeta,
                ]
                .map(|x| format!("{x:.9e}")),
            )?;
        }
        file.write_all_and_commit(&w.into_inner()?)?;
        println!("wrote {path}");
    }
    if let Some(p) = &args.plot {
        let pick = |g: fn(&acmlab::control::shaping::SensitivityPoint) -> f64| {
            curve
                .iter()
                .map(|c| (c.frequency_ratio, 100.0 * g(c)))
                .collect()
        };
        let names = [
            format!("ζ = {zeta:.4} (designed)"),
            format!("ζ = {:.4}", 0.5 * zeta),
            format!("ζ = {:.4}", 1.5 * zeta),
        ];
        let chart = LineChart {
            title: format!(
                "{} shaper for {f:.4} Hz, ζ = {zeta:.4}: residual vibration",
                args.kind
            ),
            x_label: "mode frequency / design frequency".into(),
            y_label: "residual, % of unshaped".into(),
            series: vec![
                Series {
                    name: &names[0],
                    points: pick(|c| c.residual),
                    color: [31, 119, 180],
                    markers: false,
                },
                Series {
                    name: &names[1],
                    points: pick(|c| c.residual_half_zeta),
                    color: [255, 127, 14],
                    markers: false,
                },
                Series {
                    name: &names[2],
                    points: pick(|c| c.residual_one_and_half_zeta),
                    color: [44, 160, 44],
                    markers: false,
                },
            ],
            x_range: (0.0, args.up_to),
            y_range: (0.0, 105.0),
            horizontal: vec![Marker {
                at: 5.0,
                label: "5 %".into(),
            }],
            vertical: vec![Marker {
                at: 1.0,
                label: "design".into(),
            }],
        };
        acmlab::view::frame_sinks::write_png(p, &chart.draw(900, 560))?;
        println!("plot → {}", p.display());
    }
    if args.measure {
        let (m, shaped, unshaped) =
            measure_residual(&preset, args.duration).map_err(super::common::run_error)?;
        println!(
            "measured on the rapier model at the preset's tolerance, the flap less its running mean over one damped period ({:.3} s), over {:.3} s from half a period after each command's end:",
            m.period_s, m.window_s
        );
        println!(
            "  unshaped: {:.4}° peak-to-peak after t = {:.6} s, final {:.4}°",
            m.unshaped.peak_to_peak_deg, m.unshaped.command_end_s, m.unshaped.final_deg
        );
        println!(
            "  shaped:   {:.4}° peak-to-peak after t = {:.6} s, final {:.4}°",
            m.shaped.peak_to_peak_deg, m.shaped.command_end_s, m.shaped.final_deg
        );
        println!("  residual shaped / unshaped = {:.2} %", 100.0 * m.ratio);
        if let Some(report) = &shaped.shaping
            && report.clipped_steps > 0
        {
            println!(
                "  WARNING: the shaped command was clipped at {} steps",
                report.clipped_steps
            );
        }
        if let Some(p) = &args.measure_plot {
            let curve = |run: &acmlab::run::RunOutput| {
                let (t, y) = run.flap_curve();
                t.into_iter().zip(y).collect::<Vec<_>>()
            };
            let (s, u) = (curve(&shaped), curve(&unshaped));
            let all = s.iter().chain(&u).map(|p| p.1);
            let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
                (a.min(y), b.max(y))
            });
            let pad = 0.08 * (hi - lo).max(0.1);
            let end = s.last().map_or(1.0, |p| p.0);
            let name = format!("{} shaped", args.kind);
            let chart = LineChart {
                title: format!(
                    "flap angle, {} shaped against unshaped (residual {:.1} %)",
                    args.kind,
                    100.0 * m.ratio
                ),
                x_label: "time, s".into(),
                y_label: "flap angle, °".into(),
                series: vec![
                    Series {
                        name: "unshaped",
                        points: u,
                        color: [200, 80, 60],
                        markers: false,
                    },
                    Series {
                        name: &name,
                        points: s,
                        color: [31, 119, 180],
                        markers: false,
                    },
                ],
                x_range: (0.0, end),
                y_range: (lo - pad, hi + 2.0 * pad),
                horizontal: Vec::new(),
                vertical: vec![Marker {
                    at: m.shaped.command_end_s,
                    label: "shaped command ends".into(),
                }],
            };
            acmlab::view::frame_sinks::write_png(p, &chart.draw(900, 560))?;
            println!("plot → {}", p.display());
        }
    }
    Ok(())
}
