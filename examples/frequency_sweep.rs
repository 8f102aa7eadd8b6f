//! Frequency response of the demonstrator in the linear regime (50 V), printed beside the
//! analytic 1-DOF transmissibility: `cargo run --release --example frequency_sweep`.

use acmlab::model::Preset;
use acmlab::sweep::{log_frequencies, sweep};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut preset = Preset::demonstrator();
    preset.excitation.voltage_amplitude_v = 50.0; // small signal: the mechanism is nearly linear
    preset.excitation.cycles = 8;
    preset.analytic.forcing_damping_share = 0.02; // the flap is nearly spring-forced
    let points = sweep(&preset, &log_frequencies(0.2, 5.0, 12), 0.0, 2, &|_| {})?;
    println!(
        "{:>8} {:>12} {:>12} {:>8}",
        "f Hz", "sim ±°", "1-DOF ±°", "lag °"
    );
    for p in points {
        println!(
            "{:>8.3} {:>12.4} {:>12.4} {:>8.1}",
            p.frequency_hz, p.amplitude_deg, p.analytic_amplitude_deg, p.phase_lag_deg
        );
    }
    Ok(())
}
