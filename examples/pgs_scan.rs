//! Measurement aid: the 28 s experiment (750 V, 10 cycles at 0.5 Hz) at several PGS iteration
//! counts and time steps: stepping wall time, largest pin-A gap and the flap curve's RMS
//! difference from the 16-iteration run at the same step.
//! `cargo run --release --example pgs_scan -- [dt_s …]`

use acmlab::model::Preset;
use acmlab::run::RunRequest;
use acmlab::sim::{SimOptions, Simulation};

fn run(p: &Preset, dt: f64, pgs: usize) -> (f64, f64, Vec<f64>) {
    let o = SimOptions {
        time_step_s: dt,
        pgs_iterations: pgs,
        ..SimOptions::from_preset(p)
    };
    // The largest pin-A gap, watched after every step.
    let mut gap = 0.0f64;
    let mut watch = |_: u64, sim: &Simulation| gap = gap.max(sim.max_closure_error_m());
    let run = RunRequest::new(p, o, 28.0)
        .observe(&mut watch)
        .run()
        .expect("runs");
    (run.wall_s, gap, run.series("flap_deg").unwrap_or_default())
}

fn main() {
    let mut p = Preset::demonstrator();
    p.excitation.frequency_hz = 0.5;
    p.excitation.cycles = 10;
    p.excitation.voltage_amplitude_v = 750.0;
    p.simulation.output_interval_s = 0.004;
    let dts: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    for dt in if dts.is_empty() {
        vec![2e-3, 4e-3]
    } else {
        dts
    } {
        let (_, _, reference) = run(&p, dt, 16);
        for pgs in [1, 2, 4, 8, 16] {
            let (wall, gap, flap) = run(&p, dt, pgs);
            let n = flap.len().min(reference.len());
            let rms = (flap[..n]
                .iter()
                .zip(&reference[..n])
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                / n as f64)
                .sqrt();
            println!(
                "dt {dt} s, {pgs:>2} PGS iterations: stepping {wall:.3} s, largest pin gap {:.3e} mm, flap RMS vs 16: {rms:.2e}°",
                gap * 1e3
            );
        }
    }
}
