//! `acmlab analytic`: the exact 1-DOF solution of Eq. 13 for a burst, its summary and CSV.

use std::path::PathBuf;

use acmlab::analysis::summarize;
use acmlab::analytic::Oscillator;
use acmlab::excitation::Excitation;
use acmlab::io::{AtomicFile, Table};
use acmlab::model::Override;
use acmlab::model::{Derived, Waveform};
use acmlab::sim::FlapAnalogue;
use anyhow::anyhow;

use super::InputError;
use super::common::{ExcitationArgs, PresetArgs, check_range, load_preset, print_summary};

#[derive(clap::Args, Debug)]
pub struct AnalyticArgs {
    #[command(flatten)]
    excitation: ExcitationArgs,
    #[command(flatten)]
    preset: PresetArgs,
    /// Simulated time, s (default: the burst plus 6 s of free decay).
    #[arg(long, value_name = "S")]
    duration: Option<f64>,
    /// Natural frequency f0 of the 1-DOF model, Hz (default: the flap mode at the operating point).
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    natural_frequency: Option<f64>,
    /// Damping ratio ζ of the 1-DOF model (default: the flap mode at the operating point).
    #[arg(long, value_name = "Z", allow_negative_numbers = true)]
    damping_ratio: Option<f64>,
    /// Share of the damping in the forcing path, 0…1 (1 = Eq. 13).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    damping_share: Option<f64>,
    /// Interval between CSV rows, s.
    #[arg(long, value_name = "S", default_value_t = 0.002)]
    output_interval: f64,
    /// Write the time series: t_s,voltage_v,x3_m,x4_m (+ the step, harmonic and free parts).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write the summary as JSON.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
}

pub fn run(args: AnalyticArgs) -> anyhow::Result<()> {
    let mut overrides = args.excitation.overrides();
    if let Some(s) = args.damping_share {
        overrides.push(Override::float("analytic.forcing_damping_share", s));
    }
    let mut preset = load_preset(&args.preset, &overrides)?;
    if args.natural_frequency.is_some() || args.damping_ratio.is_some() {
        // An explicit override; the value not given comes from the flap mode.
        let derived = FlapAnalogue::of(&preset)?;
        overrides.push(Override::boolean("analytic.override_flap_mode", true));
        overrides.push(Override::float(
            "analytic.natural_frequency_hz",
            args.natural_frequency
                .unwrap_or(derived.natural_frequency_hz),
        ));
        overrides.push(Override::float(
            "analytic.damping_ratio",
            args.damping_ratio.unwrap_or(derived.damping_ratio),
        ));
        preset = load_preset(&args.preset, &overrides)?;
    }
    let analogue = FlapAnalogue::of(&preset)?;
    let excitation = Excitation::from_params(&preset.excitation);
    if excitation.waveform == Waveform::Chirp {
        return Err(InputError(anyhow!(
            "--waveform chirp has no closed-form solution; use `acmlab simulate`"
        ))
        .into());
    }
    let default_duration = excitation.end_time_s().unwrap_or(0.0) + 6.0;
    let duration = args.duration.unwrap_or(default_duration);
    check_range("--duration", duration, 1e-3, 3600.0, "s")?;
    check_range("--output-interval", args.output_interval, 1e-6, 1.0, "s")?;
    if duration / args.output_interval > 5e6 {
        return Err(InputError(anyhow!(
            "--duration {duration} s / --output-interval {} s gives more than 5 million rows",
            args.output_interval
        ))
        .into());
    }
    // Open outputs first: an unwritable folder fails before any work.
    let csv_file = args.csv.as_deref().map(AtomicFile::create).transpose()?;
    let json_file = args.json.as_deref().map(AtomicFile::create).transpose()?;

    let derived = Derived::new(&preset);
    let gain = derived
        .first_active()
        .map_or(0.0, |e| e.stroke_per_volt_m_per_v);
    let stroke = gain * excitation.voltage_amplitude_v;
    let osc = analogue.oscillator();
    let table = series(&osc, &excitation, gain, duration, args.output_interval);
    let (t, x4) = (column(&table, "t_s"), column(&table, "x4_m"));
    let summary = summarize(&t, &x4, &excitation, &osc);

    let (ratio, lag) = osc.transmissibility(excitation.frequency_hz);
    let um = |v: f64| v * 1e6;
    println!(
        "analytic 1-DOF model (Eq. 13, corrected): f0 = {:.4} Hz, ζ = {:.4}, damping share σ = {}",
        osc.natural_frequency_hz(),
        osc.damping_ratio,
        osc.forcing_damping_share
    );
    println!("f0 and ζ: {}", analogue.source_text());
    println!(
        "input: {} {} V at {} Hz, {} cycles (burst {}), stroke A_a = {:.3} µm; {duration} s simulated",
        excitation.waveform,
        excitation.voltage_amplitude_v,
        excitation.frequency_hz,
        excitation.cycles,
        excitation
            .end_time_s()
            .map_or("held".to_string(), |e| format!("{e:.3} s")),
        um(stroke),
    );
    println!(
        "closed form, steady state: amplitude ratio |H| = {ratio:.4}, phase lag {:.1}°",
        lag.to_degrees()
    );
    print_summary(&summary, "µm", 1e6, Some((stroke, "A_a")));

    if let Some(file) = csv_file {
        let path = file.path().display().to_string();
        table.save_csv(file)?;
        println!("wrote {} rows to {path}", table.rows.len());
    }
    if let Some(file) = json_file {
        let path = file.path().display().to_string();
        let doc = serde_json::json!({ "summary": summary, "stroke_m": stroke, "steady_amplitude_ratio": ratio, "steady_phase_lag_deg": lag.to_degrees() });
        file.write_all_and_commit(serde_json::to_string_pretty(&doc)?.as_bytes())?;
        println!("wrote {path}");
    }
    Ok(())
}

fn column(t: &Table, name: &str) -> Vec<f64> {
    t.column(name).unwrap_or_default()
}

/// The sampled exact solution with its decomposition.
fn series(osc: &Oscillator, exc: &Excitation, gain: f64, duration: f64, dt: f64) -> Table {
    let mut table = Table::new([
        "t_s",
        "voltage_v",
        "x3_m",
        "x4_m",
        "x4_step_m",
        "x4_harmonic_m",
        "x4_free_m",
    ]);
    let n = (duration / dt).round() as usize;
    for i in 0..=n {
        let t = i as f64 * dt;
        let u = exc.voltage_v(t);
        let Some(d) = osc.decomposition(exc, gain, t) else {
            continue;
        };
        table
            .rows
            .push(vec![t, u, gain * u, d.total(), d.step, d.harmonic, d.free]);
    }
    table
}
