//! `acmlab tune --phase-margin 60`: PID gains for the flap loop from the mechanism linearised
//! at the setpoint's operating point (the sensor's delay and the hold counted), with the
//! loop's margins and bandwidth, and the `--set` flags that use them.

use std::path::PathBuf;

use acmlab::io::AtomicFile;
use acmlab::run::closed_loop::report::{analyse_loop, tune};

use super::common::{ControlArgs, PresetArgs, check_range, load_preset};

#[derive(clap::Args, Debug)]
pub struct TuneArgs {
    #[command(flatten)]
    preset: PresetArgs,
    /// The phase margin to design for, ° (MATLAB's PID Tuner aims at 60°).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 60.0,
        allow_negative_numbers = true
    )]
    phase_margin: f64,
    #[command(flatten)]
    control: ControlArgs,
    /// Analyse the preset's own gains (with --kp, --ki, …) instead of tuning.
    #[arg(long)]
    keep_gains: bool,
    /// Write the analysis as JSON: the plant as state space (A, B, C; °/V), the gains, the
    /// margins with and without the delay, the step figures and the integral-only gain limit.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
}

pub fn run(args: TuneArgs) -> anyhow::Result<()> {
    check_range("--phase-margin", args.phase_margin, 5.0, 89.0, "°")?;
    let preset = load_preset(&args.preset, &args.control.overrides())?;
    let json_file = args.json.as_deref().map(AtomicFile::create).transpose()?;
    let c = &preset.control;
    let tuned = if args.keep_gains {
        None
    } else {
        Some(tune(&preset, args.phase_margin)?.ok_or_else(|| {
            super::InputError(anyhow::anyhow!(
                "--phase-margin {}: no crossover of the linearised loop gives it with a stable loop and a gain margin of 2 (try a smaller margin or a faster sensor)",
                args.phase_margin
            ))
        })?)
    };
    let analysis = analyse_loop(&preset, tuned.map(|t| t.0))?.ok_or_else(|| {
        anyhow::anyhow!("the mechanism could not be linearised at the operating point")
    })?;
    let (g, l) = (analysis.gains, analysis.with_delay);
    if let Some(file) = json_file {
        let path = file.path().display().to_string();
        file.write_all_and_commit(serde_json::to_string_pretty(&analysis)?.as_bytes())?;
        println!("wrote {path}");
    }
    println!(
        "plant: the condensed mechanism linearised at {:.1} V held (static gain {:.5} °/V); sensor {} Hz, delay {} s + half a sample",
        l.operating_voltage_v, l.static_gain_deg_per_v, c.sample_rate_hz, c.delay_s
    );
    println!(
        "{}: K_p = {:.6} V/°, K_i = {:.6} V/(°·s), K_d = {:.6} V·s/°, derivative filter {:.4} Hz",
        if args.keep_gains {
            "the preset's PID".to_string()
        } else {
            format!("PID for a {}° phase margin", args.phase_margin)
        },
        g.kp,
        g.ki,
        g.kd,
        g.derivative_filter_hz
    );
    let m = l.margins;
    println!(
        "loop: phase margin {}, gain margin {} , crossover {} Hz, closed-loop bandwidth {} Hz, {}",
        m.phase_margin_deg
            .map_or("none".into(), |p| format!("{p:.2}°")),
        if m.gain_margin.is_finite() {
            format!(
                "{:.3} ({:.2} dB)",
                m.gain_margin,
                20.0 * m.gain_margin.log10()
            )
        } else {
            "infinite".into()
        },
        m.gain_crossover_hz
            .map_or("–".into(), |f| format!("{f:.4}")),
        m.bandwidth_hz.map_or("–".into(), |f| format!("{f:.4}")),
        if l.stable { "stable" } else { "UNSTABLE" }
    );
    println!(
        "integral-only gain limit 2ζω_n/K_s = {:.4} V/(°·s) (flap mode {:.4} Hz, ζ = {:.4})",
        analysis.integral_gain_limit, analysis.flap_mode_hz, analysis.flap_mode_zeta
    );
    println!(
        "use: --set 'control.mode=\"feedback\"' --set control.kp_v_per_deg={:.6} --set control.ki_v_per_deg_s={:.6} --set control.kd_v_s_per_deg={:.6} --set control.derivative_filter_hz={:.4}",
        g.kp, g.ki, g.kd, g.derivative_filter_hz
    );
    Ok(())
}
