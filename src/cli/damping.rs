//! `acmlab damping`: what the layers' damping law does over frequency — each layer's storage
//! modulus E′/E and loss factor η = E″/E′ (the Prony branches, a loss factor's series, the
//! viscous grade or Rayleigh's β), the loss factor's band and error, and the flap mode's
//! damping ratio under the law at the start and at the operating point; CSV and PNG.

use std::path::PathBuf;

use acmlab::io::AtomicFile;
use acmlab::model::damping::{LayerResponse, layer_response};
use acmlab::sim::ModalAnalysis;
use acmlab::view::study_chart::{Panel, panels};

use super::common::{PresetArgs, check_range, damping_text, load_preset};

#[derive(clap::Args, Debug)]
pub struct DampingArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// Lowest frequency, Hz.
    #[arg(long, value_name = "HZ", default_value_t = 0.01)]
    from: f64,
    /// Highest frequency, Hz.
    #[arg(long, value_name = "HZ", default_value_t = 100.0)]
    to: f64,
    /// Frequencies, spaced logarithmically.
    #[arg(long, value_name = "N", default_value_t = 41)]
    points: usize,
    /// Write the table (frequency_hz, cfc_storage, cfc_loss_factor, mfc_storage,
    /// mfc_loss_factor) as CSV.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Plot the four curves over frequency (PNG).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
}

pub fn run(args: DampingArgs) -> anyhow::Result<()> {
    check_range("--from", args.from, 1e-4, 1e4, "Hz")?;
    check_range("--to", args.to, args.from * 1.01, 1e5, "Hz")?;
    check_range("--points", args.points as f64, 2.0, 2000.0, "")?;
    let preset = load_preset(&args.preset, &[])?;
    let csv_file = args.csv.as_deref().map(AtomicFile::create).transpose()?;
    if let Some(p) = &args.plot {
        AtomicFile::check_writable(p)?;
    }
    println!(
        "{}",
        damping_text(&preset).unwrap_or_else(|| format!(
            "damping: the paper's viscous grade (CFC D_p = {}, MFC D_a = {})",
            preset.actuator.passive_damping_grade, preset.actuator.active_damping_grade
        ))
    );
    let (a, b) = (args.from.ln(), args.to.ln());
    let rows: Vec<LayerResponse> = (0..args.points)
        .map(|k| {
            let f = (a + (b - a) * k as f64 / (args.points - 1) as f64).exp();
            layer_response(&preset, f)
        })
        .collect();
    println!(
        "{:>10} {:>12} {:>12} {:>12} {:>12}",
        "f Hz", "CFC E′/E", "CFC η", "MFC E′/E", "MFC η"
    );
    let every = args.points.div_ceil(21).max(1);
    for (i, r) in rows.iter().enumerate() {
        if i % every == 0 || i + 1 == rows.len() {
            println!(
                "{:>10.4} {:>12.5} {:>12.5} {:>12.5} {:>12.5}",
                r.frequency_hz,
                r.passive.re,
                r.passive_loss_factor(),
                r.active.re,
                r.active_loss_factor()
            );
        }
    }
    let held = acmlab::excitation::Excitation::from_params(&preset.excitation).mean_voltage_v();
    for (what, v) in [("the start", 0.0), ("the operating point", held)] {
        match ModalAnalysis::at_voltage(&preset, v) {
            Ok(m) => {
                let mode = m.flap_mode();
                println!(
                    "flap mode at {what} ({v} V held): f_n = {:.4} Hz, ζ = {:.4} under this law",
                    mode.natural_frequency_hz, mode.damping_ratio
                );
            }
            Err(e) => println!("flap mode at {what} ({v} V held): not found ({e})"),
        }
    }
    if preset.damping.mass_damping_is_on() {
        println!(
            "Rayleigh's α = {} 1/s acts on the masses (ζ = α/2ω of every mode), not in the layers' curves",
            preset.damping.rayleigh_mass_per_s
        );
    }
    if let Some(file) = csv_file {
        let path = file.path().display().to_string();
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record([
            "frequency_hz",
            "cfc_storage",
            "cfc_loss_factor",
            "mfc_storage",
            "mfc_loss_factor",
        ])?;
        for r in &rows {
            w.write_record(
                [
                    r.frequency_hz,
                    r.passive.re,
                    r.passive_loss_factor(),
                    r.active.re,
                    r.active_loss_factor(),
                ]
                .map(|x| format!("{x:.9e}")),
            )?;
        }
        file.write_all_and_commit(&w.into_inner()?)?;
        println!("wrote {path}");
    }
    if let Some(p) = &args.plot {
        let series = |label: &str, pick: fn(&LayerResponse) -> f64| Panel {
            y_label: label.to_string(),
            points: rows.iter().map(|r| (r.frequency_hz, pick(r))).collect(),
        };
        let img = panels(
            "the layers' damping law over frequency",
            "frequency, Hz",
            true,
            &[
                series("CFC storage E′/E", |r| r.passive.re),
                series("CFC loss factor η", LayerResponse::passive_loss_factor),
                series("MFC storage E′/E", |r| r.active.re),
                series("MFC loss factor η", LayerResponse::active_loss_factor),
            ],
            900,
            1000,
        );
        acmlab::view::frame_sinks::write_png(p, &img)?;
        println!("plot → {}", p.display());
    }
    Ok(())
}
