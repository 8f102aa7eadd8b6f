//! `acmlab modes`: the mechanism linearised about its static equilibrium with a voltage held,
//! its modes (natural and damped frequency, damping ratio, flap participation, shape) and the
//! flap mode, as a table and JSON.

use std::path::PathBuf;

use acmlab::io::AtomicFile;
use acmlab::model::{CellFidelity, Override};
use acmlab::run::modes::ModesError;
use acmlab::run::{ModesReport, modes_report};
use acmlab::sim::ModalAnalysis;

use super::InputError;
use super::common::{PresetArgs, check_range, load_preset};

#[derive(clap::Args, Debug)]
pub struct ModesArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// Voltage held on both MFCs at the operating point, V (0 = the start; the mean of the
    /// default 750 V pulsating input is 375).
    #[arg(
        long,
        value_name = "V",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    held_voltage: f64,
    /// Cell model: condensed (linearised exactly) or full (flap mode identified from a small
    /// step's free decay of the rapier model; no internal modes).
    #[arg(long, value_name = "MODEL")]
    cells: Option<CellFidelity>,
    /// Write the modes as JSON.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
}

pub fn run(args: ModesArgs) -> anyhow::Result<()> {
    let mut extra = Vec::new();
    if let Some(c) = args.cells {
        extra.push(Override::text("simulation.cells", c.name()));
    }
    let preset = load_preset(&args.preset, &extra)?;
    let (lo, hi) = (
        preset.excitation.voltage_min_v,
        preset.excitation.voltage_max_v,
    );
    check_range("--held-voltage", args.held_voltage, lo, hi, "V")?;
    let json_file = args.json.as_deref().map(AtomicFile::create).transpose()?;
    let report = match modes_report(&preset, args.held_voltage) {
        Ok(r) => r,
        Err(e @ ModesError::NoRoomForStep { .. }) => return Err(InputError(e.into()).into()),
        Err(e) => return Err(e.into()),
    };
    print_report(&report);
    if let Some(file) = json_file {
        let path = file.path().display().to_string();
        file.write_all_and_commit(serde_json::to_string_pretty(&report.to_json())?.as_bytes())?;
        println!("wrote {path}");
    }
    Ok(())
}

fn print_report(report: &ModesReport) {
    match report {
        ModesReport::Condensed {
            held_voltage_v,
            modal,
        } => print_condensed(*held_voltage_v, modal),
        ModesReport::Full {
            held_voltage_v,
            equilibrium_flap_deg,
            step_v,
            fit,
        } => {
            println!(
                "full-cell model at {held_voltage_v} V held: flap at {equilibrium_flap_deg:.3}°; flap mode identified from the free decay after a {step_v} V step (internal modes need the condensed model's linearisation)"
            );
            println!(
                "flap mode: f_n = {:.4} Hz, f_d = {:.4} Hz, ζ = {:.4}",
                fit.natural_frequency_hz(),
                fit.damped_frequency_hz,
                fit.damping_ratio
            );
        }
    }
}

fn print_condensed(held_voltage_v: f64, modal: &ModalAnalysis) {
    let lin = &modal.linear;
    let phi_deg = modal.equilibrium_flap_angle_rad().to_degrees();
    println!(
        "condensed model linearised at {held_voltage_v} V held: flap at {phi_deg:.3}° (static equilibrium under gravity), {} DoF ({} planar coordinates, pin A eliminated)",
        lin.degrees_of_freedom(),
        lin.coordinate_names.len()
    );
    println!(
        "{:>3} {:>12} {:>12} {:>10} {:>10}  largest shape components",
        "#", "f_n Hz", "f_d Hz", "ζ", "flap share"
    );
    for (i, m) in modal.modes.iter().enumerate() {
        let mut parts: Vec<(usize, f64)> = m.shape.iter().copied().enumerate().collect();
        parts.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        let shape = parts
            .iter()
            .take(3)
            .map(|(k, v)| format!("{} {v:+.2}", lin.coordinate_names[*k]))
            .collect::<Vec<_>>()
            .join(", ");
        let fd = if m.damped_frequency_hz > 0.0 {
            format!("{:.4}", m.damped_frequency_hz)
        } else {
            "over-damped".into()
        };
        println!(
            "{:>3} {:>12.4} {:>12} {:>10.4} {:>10.4}  {shape}{}",
            i + 1,
            m.natural_frequency_hz,
            fd,
            m.damping_ratio,
            m.flap_participation,
            if i == modal.flap_mode_index {
                "   ← flap mode"
            } else {
                ""
            }
        );
    }
    let f = modal.flap_mode();
    let gain = lin.static_gain_rad_per_v().to_degrees();
    println!(
        "flap mode: f_n = {:.4} Hz, f_d = {:.4} Hz, ζ = {:.4}; static tangent gain {:.5} °/V ({:.3} °/mm of x3)",
        f.natural_frequency_hz,
        f.damped_frequency_hz,
        f.damping_ratio,
        gain,
        gain / (lin.stroke_per_volt_m_per_v * 1e3).max(1e-300)
    );
}
