//! `acmlab bench`: speed and accuracy of the multibody model — wall time and real-time factor
//! of the 30 s experiment (10 cycles at 0.5 Hz, then decay) for both cell models, and the
//! flap-angle error against a run at a tenth of the time step, for several time steps and
//! integration schemes. Prints a Markdown table (the README's).

use std::time::Instant;

use acmlab::model::{CellFidelity, Preset};
use acmlab::sim::{SimOptions, Simulation};

use super::common::{PresetArgs, load_preset};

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
    /// Time steps to test, s.
    #[arg(long, value_name = "S,...", value_delimiter = ',', default_values_t = [2e-3, 1e-3, 5e-4])]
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
    let mut next = 0.0;
    while sim.time_s() < duration - 1e-9 {
        sim.step()?;
        if sim.time_s() >= next - 1e-9 {
            flap_deg.push(sim.flap_angle_rad().to_degrees());
            next += sample_s;
        }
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

pub fn run(args: BenchArgs) -> anyhow::Result<()> {
    let overrides = [
        "excitation.frequency_hz=0.5".to_string(),
        "excitation.cycles=10".to_string(),
        "excitation.voltage_amplitude_v=750.0".to_string(),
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
            CellFidelity::Full => vec![1e-3],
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
