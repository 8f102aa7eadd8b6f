//! The flap mode softens as the flap opens: its frequency and damping at held voltages from
//! 0 to 750 V (condensed linearisation), beside the static flap angle.
//!
//! `cargo run --release --example flap_mode_vs_voltage`

use acmlab::model::Preset;
use acmlab::sim::ModalAnalysis;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let preset = Preset::demonstrator();
    println!(
        "{:>8} {:>8} {:>10} {:>10} {:>8}",
        "U V", "φ °", "f_n Hz", "f_d Hz", "ζ"
    );
    for u in (0..=750).step_by(75) {
        let modal = ModalAnalysis::at_voltage(&preset, f64::from(u))?;
        let m = modal.flap_mode();
        println!(
            "{u:>8} {:>8.2} {:>10.4} {:>10.4} {:>8.4}",
            modal.equilibrium_flap_angle_rad().to_degrees(),
            m.natural_frequency_hz,
            m.damped_frequency_hz,
            m.damping_ratio
        );
    }
    Ok(())
}
