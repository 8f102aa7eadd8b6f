//! `acmlab compare`: a measured flap-angle record (t_s, angle_deg) against the simulation of the
//! same input: RMS error and the differences of mean, amplitude and phase.

use std::path::PathBuf;

use acmlab::analysis::compare::compare_burst;
use acmlab::analysis::measured::{load_measured, rms_difference};
use acmlab::run::RunRequest;

use super::InputError;
use super::common::{ExcitationArgs, PresetArgs, step_text};
use super::simulate::NumericsArgs;

#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    /// Measured CSV: time s, flap angle ° (header optional; comma or semicolon; decimal comma ok).
    #[arg(long, value_name = "FILE")]
    measured: PathBuf,
    /// Time shift applied to the measurement, s (measured t + offset = simulated t).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    offset: f64,
    #[command(flatten)]
    excitation: ExcitationArgs,
    #[command(flatten)]
    preset: PresetArgs,
    #[command(flatten)]
    numerics: NumericsArgs,
}

pub fn run(args: CompareArgs) -> anyhow::Result<()> {
    super::common::check_range("--offset", args.offset, -3600.0, 3600.0, "s")?;
    let measured = load_measured(&args.measured).map_err(|e| InputError(anyhow::Error::new(e)))?;
    let (preset, options) = args.numerics.load(&args.preset, &args.excitation)?;
    let end = measured.t_s.last().copied().unwrap_or(0.0) + args.offset;
    let run = RunRequest::new(&preset, options, end.max(0.1))
        .preset_tolerance()
        .run()
        .map_err(super::common::run_error)?;
    let (t, y) = run.flap_curve();
    let Some(rms) = rms_difference(&measured, args.offset, &t, &y) else {
        return Err(InputError(anyhow::anyhow!("the measurement (shifted by --offset {} s) does not overlap the simulated 0 … {end:.2} s", args.offset)).into());
    };
    println!(
        "{} measured samples, RMS difference to the simulation {rms:.3}°",
        measured.t_s.len()
    );
    if let Some(e) = run.error_estimate {
        println!(
            "the simulation's own error estimate: {:.4}° RMS, {:.4}° max (dt = {} s)",
            e.rms_deg,
            e.max_deg,
            step_text(run.options.time_step_s)
        );
    }
    if let Some(c) = compare_burst(&measured, args.offset, &t, &y, &run.excitation) {
        let (m, s) = (c.measured, c.simulated);
        println!("during the burst (harmonic fit at {} Hz):", c.frequency_hz);
        println!(
            "  mean       measured {:8.3}°  simulated {:8.3}°  difference {:+.3}°",
            m.mean,
            s.mean,
            m.mean - s.mean
        );
        println!(
            "  amplitude  measured {:8.3}°  simulated {:8.3}°  difference {:+.3}°",
            m.amplitude,
            s.amplitude,
            m.amplitude - s.amplitude
        );
        let (lm, ls) = (c.measured_lag_deg, c.simulated_lag_deg);
        println!(
            "  phase lag  measured {lm:8.1}°  simulated {ls:8.1}°  difference {:+.1}°",
            lm - ls
        );
    }
    Ok(())
}
