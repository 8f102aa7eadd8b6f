//! Arguments shared by subcommands: the preset, overrides and the excitation.

use std::path::PathBuf;

use acmlab::io::OutputError;
use acmlab::model::{self, ModelError, Override, Preset, Waveform};

/// Where the parameters come from.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct PresetArgs {
    /// Preset TOML file (default: the built-in demonstrator, assets/demonstrator.toml).
    #[arg(long, value_name = "FILE")]
    pub preset: Option<PathBuf>,
    /// Override a parameter, e.g. --set flap.counterweight_mass_kg=0.07 (repeatable).
    #[arg(long = "set", value_name = "TABLE.KEY=VALUE")]
    pub set: Vec<String>,
    /// A scene as the window's "Copy scene" gives it: what differs from the default
    /// demonstrator, e.g. "flap.counterweight_mass_kg=0.056;excitation.frequency_hz=3;lesson=4"
    /// (its keys are applied after --preset and --set; lesson and camera where they apply).
    #[arg(long, value_name = "TEXT")]
    pub scene: Option<String>,
}

impl PresetArgs {
    /// The scene given with --scene (None without), checked.
    pub fn scene(&self) -> anyhow::Result<Option<acmlab::model::scene::Scene>> {
        self.scene
            .as_deref()
            .map(acmlab::model::scene::Scene::parse)
            .transpose()
            .map_err(|e| super::InputError(anyhow::anyhow!("--scene: {e}")).into())
    }
}

/// The input signal; each flag overrides the preset's [excitation] table.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct ExcitationArgs {
    /// Excitation frequency, Hz (excitation.frequency_hz).
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    pub frequency: Option<f64>,
    /// Number of cycles of the burst (excitation.cycles).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub cycles: Option<i64>,
    /// Voltage amplitude, V (excitation.voltage_amplitude_v; the pulsating input runs 0…V).
    #[arg(long, value_name = "V", allow_negative_numbers = true)]
    pub voltage: Option<f64>,
    /// Signal shape: pulsating (the paper's), step, sine or chirp.
    #[arg(long, value_name = "SHAPE")]
    pub waveform: Option<Waveform>,
    /// End frequency of a chirp, Hz.
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    pub chirp_to: Option<f64>,
    /// Voltage a step starts from, V (excitation.step_from_v; with --waveform step: a move
    /// from this voltage to --voltage, the run starting at rest with it held).
    #[arg(long, value_name = "V0", allow_negative_numbers = true)]
    pub step_from: Option<f64>,
    #[command(flatten)]
    pub shaper: ShaperArgs,
    #[command(flatten)]
    pub control: ControlArgs,
}

/// A loop closed on the flap angle; each flag overrides the preset's [control] table.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct ControlArgs {
    /// Close the loop: feedback (PID through the MFCs), feedforward (the static inverse
    /// alone) or off (control.mode).
    #[arg(long, value_name = "MODE")]
    pub control: Option<acmlab::model::ControlMode>,
    /// The setpoint: step, pulsating, sine or csv (control.setpoint).
    #[arg(long, value_name = "SHAPE")]
    pub setpoint: Option<acmlab::model::SetpointKind>,
    /// The commanded swing from the rest angle, ° (control.setpoint_swing_deg).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub swing: Option<f64>,
    /// Proportional gain, V/° (control.kp_v_per_deg).
    #[arg(long, value_name = "V_PER_DEG", allow_negative_numbers = true)]
    pub kp: Option<f64>,
    /// Integral gain, V/(°·s) (control.ki_v_per_deg_s).
    #[arg(long, value_name = "V_PER_DEG_S", allow_negative_numbers = true)]
    pub ki: Option<f64>,
    /// Derivative gain, V·s/° (control.kd_v_s_per_deg).
    #[arg(long, value_name = "V_S_PER_DEG", allow_negative_numbers = true)]
    pub kd: Option<f64>,
    /// Velocity feedback (active damping), V·s/° (control.velocity_gain_v_s_per_deg).
    #[arg(long, value_name = "V_S_PER_DEG", allow_negative_numbers = true)]
    pub velocity_gain: Option<f64>,
}

impl ControlArgs {
    /// The flags as typed overrides.
    pub fn overrides(&self) -> Vec<Override> {
        let mut out = Vec::new();
        if let Some(m) = self.control {
            out.push(Override::text("control.mode", m.name()));
        }
        if let Some(s) = self.setpoint {
            out.push(Override::text("control.setpoint", s.name()));
        }
        for (key, v) in [
            ("control.setpoint_swing_deg", self.swing),
            ("control.kp_v_per_deg", self.kp),
            ("control.ki_v_per_deg_s", self.ki),
            ("control.kd_v_s_per_deg", self.kd),
            ("control.velocity_gain_v_s_per_deg", self.velocity_gain),
        ] {
            if let Some(v) = v {
                out.push(Override::float(key, v));
            }
        }
        out
    }
}

/// An input shaper on the command; each flag overrides the preset's [shaper] table.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct ShaperArgs {
    /// Input shaper: none, zv, mzv, zvd, zvdd, ei, ei2, ei3 or si (shaper.kind).
    #[arg(long, value_name = "KIND")]
    pub shaper: Option<acmlab::model::ShaperKind>,
    /// Undamped natural frequency of the mode(s) to shape, Hz, comma-separated (shaper.mode_hz;
    /// default: the flap mode at the operating point).
    #[arg(
        long,
        value_name = "HZ[,HZ…]",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub shaper_mode_hz: Vec<f64>,
    /// Damping ratio of the shaped mode(s), one or one per mode (shaper.zeta; default: the
    /// flap mode's at the operating point).
    #[arg(
        long,
        value_name = "ZETA[,ZETA…]",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub shaper_zeta: Vec<f64>,
    /// Residual vibration the insensitive shapers (ei, ei2, ei3, si) allow, as a share of the
    /// unshaped (shaper.vibration_tolerance; default 0.05).
    #[arg(long, value_name = "SHARE", allow_negative_numbers = true)]
    pub shaper_tolerance: Option<f64>,
    /// The band si holds the residual over, Hz (shaper.band_low_hz, shaper.band_high_hz;
    /// default: the flap mode's frequencies over the voltages the command passes through).
    #[arg(long, value_name = "LOW,HIGH", value_parser = parse_band, allow_negative_numbers = true)]
    pub shaper_band: Option<(f64, f64)>,
}

/// A frequency band "LOW,HIGH" (two numbers; the preset's checks judge their range).
fn parse_band(text: &str) -> Result<(f64, f64), String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    match parts[..] {
        [lo, hi] => match (lo.parse::<f64>(), hi.parse::<f64>()) {
            (Ok(lo), Ok(hi)) => Ok((lo, hi)),
            _ => Err(format!("{text}: two numbers LOW,HIGH in Hz")),
        },
        _ => Err(format!("{text}: two numbers LOW,HIGH in Hz")),
    }
}

impl ShaperArgs {
    /// The flags as typed overrides.
    pub fn overrides(&self) -> Vec<Override> {
        let mut out = Vec::new();
        if let Some(k) = self.shaper {
            out.push(Override::text("shaper.kind", k.name()));
        }
        if !self.shaper_mode_hz.is_empty() {
            out.push(Override::floats("shaper.mode_hz", &self.shaper_mode_hz));
        }
        if !self.shaper_zeta.is_empty() {
            out.push(Override::floats("shaper.zeta", &self.shaper_zeta));
        }
        if let Some(v) = self.shaper_tolerance {
            out.push(Override::float("shaper.vibration_tolerance", v));
        }
        if let Some((lo, hi)) = self.shaper_band {
            out.push(Override::float("shaper.band_low_hz", lo));
            out.push(Override::float("shaper.band_high_hz", hi));
        }
        out
    }
}

/// Flags that stand for preset keys, so messages can name what the user typed.
const FLAG_OF_KEY: [(&str, &str); 20] = [
    ("control.mode", "--control"),
    ("control.setpoint", "--setpoint"),
    ("control.setpoint_swing_deg", "--swing"),
    ("control.kp_v_per_deg", "--kp"),
    ("control.ki_v_per_deg_s", "--ki"),
    ("control.kd_v_s_per_deg", "--kd"),
    ("control.velocity_gain_v_s_per_deg", "--velocity-gain"),
    ("excitation.frequency_hz", "--frequency"),
    ("excitation.step_from_v", "--step-from"),
    ("shaper.kind", "--shaper"),
    ("shaper.mode_hz", "--shaper-mode-hz"),
    ("shaper.zeta", "--shaper-zeta"),
    ("shaper.vibration_tolerance", "--shaper-tolerance"),
    ("shaper.band_low_hz", "--shaper-band"),
    ("shaper.band_high_hz", "--shaper-band"),
    ("excitation.cycles", "--cycles"),
    ("excitation.voltage_amplitude_v", "--voltage"),
    ("excitation.chirp_end_frequency_hz", "--chirp-to"),
    ("simulation.time_step_s", "--dt"),
    ("simulation.tolerance_deg", "--tolerance"),
];

impl ExcitationArgs {
    /// The flags as typed overrides.
    pub fn overrides(&self) -> Vec<Override> {
        let mut out = Vec::new();
        if let Some(f) = self.frequency {
            out.push(Override::float("excitation.frequency_hz", f));
        }
        if let Some(n) = self.cycles {
            out.push(Override::integer("excitation.cycles", n));
        }
        if let Some(v) = self.voltage {
            out.push(Override::float("excitation.voltage_amplitude_v", v));
        }
        if let Some(w) = self.waveform {
            out.push(Override::text("excitation.waveform", w.name()));
        }
        if let Some(f) = self.chirp_to {
            out.push(Override::float("excitation.chirp_end_frequency_hz", f));
        }
        if let Some(v) = self.step_from {
            out.push(Override::float("excitation.step_from_v", v));
        }
        out.extend(self.shaper.overrides());
        out.extend(self.control.overrides());
        out
    }
}

/// Loads and validates the preset with all overrides; messages name the flags used.
pub fn load_preset(preset: &PresetArgs, extra: &[Override]) -> anyhow::Result<Preset> {
    let mut typed = preset.scene()?.map(|s| s.overrides()).unwrap_or_default();
    typed.extend_from_slice(extra);
    let preset = model::load_with(preset.preset.as_deref(), &preset.set, &typed)
        .map_err(|e| anyhow::Error::new(annotate(e)))?;
    if let Some(note) = preset.analytic.notice() {
        eprintln!("{note}");
    }
    Ok(preset)
}

fn annotate(e: ModelError) -> ModelError {
    e.naming(&FLAG_OF_KEY)
}

/// Whether an error comes from the user's input (exit code 2).
pub fn is_input_error(e: &anyhow::Error) -> bool {
    e.downcast_ref::<ModelError>().is_some()
        || matches!(
            e.downcast_ref::<acmlab::sim::SimError>(),
            Some(acmlab::sim::SimError::Geometry { .. })
        )
        || e.downcast_ref::<OutputError>().is_some()
        || e.downcast_ref::<super::InputError>().is_some()
        || matches!(
            e.downcast_ref::<acmlab::run::RunError>(),
            Some(acmlab::run::RunError::Shaping(_) | acmlab::run::RunError::Control(_))
        )
        || e.downcast_ref::<acmlab::run::closed_loop::ClosedLoopError>()
            .is_some()
}

/// Prints a run summary. `scale` converts the signal to the printed `unit`; `reference`
/// (in the signal's unit) adds "x % of reference" to the levels.
pub fn print_summary(
    s: &acmlab::analysis::ResponseSummary,
    unit: &str,
    scale: f64,
    reference: Option<(f64, &str)>,
) {
    let pct = |v: f64| match reference {
        Some((r, name)) if r != 0.0 => format!("  ({:.1} % of {name})", 100.0 * v / r),
        _ => String::new(),
    };
    if let Some([r0, r1]) = s.frequency_ratio_range {
        println!(
            "against the free oscillation of this run: the chirp sweeps r = {r0:.3} … {r1:.3} (no single frequency: no harmonic fit)"
        );
    }
    match (s.frequency_ratio, s.regime, &s.free_oscillation) {
        (Some(r), Some(regime), _) => println!(
            "against the free oscillation of this run: r = {r:.3}, {}",
            regime.describe()
        ),
        (_, _, Some(f)) => println!(
            "the free oscillation of this run: f_d = {:.4} Hz, ζ = {:.4}",
            f.damped_frequency_hz, f.damping_ratio
        ),
        _ => println!("the record holds too little free oscillation to identify it"),
    }
    let mean_label = if s.frequency_ratio_range.is_some() {
        "mean over the burst"
    } else {
        "mean opening      "
    };
    println!(
        "{mean_label} {:>10.4} {unit}{}",
        s.mean * scale,
        pct(s.mean)
    );
    if let (Some(a), Some(l)) = (s.amplitude, s.phase_lag_deg) {
        println!(
            "oscillation      ± {:>10.4} {unit}{}, phase lag {l:.1}°",
            a * scale,
            pct(a)
        );
    }
    println!(
        "peak               {:>10.4} {unit}{}",
        s.peak * scale,
        pct(s.peak)
    );
    match &s.free_oscillation {
        Some(f) => println!(
            "free oscillation   {:>10.4} Hz (damped), ζ = {:.4}",
            f.damped_frequency_hz, f.damping_ratio
        ),
        None => println!(
            "free oscillation   (too little decay after the burst to identify; try a longer --duration)"
        ),
    }
    println!("final              {:>10.4} {unit}", s.final_value * scale);
}

/// Checks a plain flag value; an input error naming the flag otherwise.
pub fn check_range(flag: &str, v: f64, lo: f64, hi: f64, unit: &str) -> anyhow::Result<()> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(super::InputError(anyhow::anyhow!(
            "{flag} = {v}: must be within {lo} … {hi} {unit}"
        ))
        .into())
    }
}

/// A run's error for the command line: one that could not start gets the context "cannot
/// start the simulation", a failed step its own message.
pub fn run_error(e: acmlab::run::RunError) -> anyhow::Error {
    match e {
        acmlab::run::RunError::Start(e) => {
            anyhow::Error::new(e).context("cannot start the simulation")
        }
        other => anyhow::Error::new(other),
    }
}

/// The title line of a spreadsheet CSV: acmlab's version, what was written and its scene.
pub fn scene_title(preset: &Preset, what: &str) -> String {
    acmlab::model::scene::Scene::of(preset, None, None).title(what)
}

/// The lines on a run's input shaper: what it was designed for, its impulses at their exact
/// times, how they went onto the run's grid, and any clipping.
pub fn shaping_lines(report: &acmlab::run::ShapingReport) -> Vec<String> {
    use acmlab::run::shaping::ModeSource;
    let c = &report.command;
    let modes: Vec<String> = c
        .modes
        .iter()
        .map(|m| {
            format!(
                "{:.4} Hz, ζ = {:.4}",
                m.natural_frequency_hz, m.damping_ratio
            )
        })
        .collect();
    let source = match c.mode_source {
        ModeSource::Preset => "as given".to_string(),
        ModeSource::OperatingPoint { voltage_v } => {
            format!("the flap mode at the operating point, {voltage_v:.0} V held")
        }
    };
    let mut out = vec![format!(
        "shaper: {} for {} ({source}){}{}; {} impulses over {:.6} s",
        c.kind,
        modes.join(" and "),
        match c.kind {
            acmlab::model::ShaperKind::Ei
            | acmlab::model::ShaperKind::Ei2
            | acmlab::model::ShaperKind::Ei3
            | acmlab::model::ShaperKind::Si => format!(", V_tol = {}", c.vibration_tolerance),
            _ => String::new(),
        },
        c.band_hz
            .map(|(lo, hi)| format!(", band {lo:.4} … {hi:.4} Hz"))
            .unwrap_or_default(),
        c.train.impulses().len(),
        c.train.duration_s()
    )];
    let splits: Vec<String> = report
        .splits
        .iter()
        .map(|s| {
            if s.earlier_share >= 1.0 {
                format!("{:.6} at {:.6} s", s.impulse.amplitude, s.impulse.time_s)
            } else {
                format!(
                    "{:.6} at {:.6} s → {:.3}/{:.3} at {}/{} s",
                    s.impulse.amplitude,
                    s.impulse.time_s,
                    s.earlier_share,
                    1.0 - s.earlier_share,
                    step_text(s.earlier_s),
                    step_text(s.later_s)
                )
            }
        })
        .collect();
    out.push(format!(
        "  impulses on the run's {}-s grid (4 steps; split between neighbours, amplitude and mean time kept): {}",
        step_text(report.grid_s),
        splits.join("; ")
    ));
    out.push(if report.clipped_steps == 0 {
        "  command within the MFC's range at every step (no clipping)".to_string()
    } else {
        format!(
            "  WARNING: the command was clipped to the MFC's range at {} steps: the shaper no longer cancels what it was designed to",
            report.clipped_steps
        )
    });
    out
}

/// The lines on a closed-loop run: how it tracked, and its linearised loop.
pub fn control_lines(r: &acmlab::run::closed_loop::ControlReport) -> Vec<String> {
    let t = &r.tracking;
    let mut out = vec![format!(
        "control: {} tracking a {} setpoint of {:.3}° swing from the rest at {:.3}°: error {:.4}° RMS ({:.2} % of the swing), {:.4}° max ({:.2} %){}",
        r.mode,
        r.setpoint,
        t.swing_deg,
        r.rest_deg,
        t.rms_error_deg,
        t.rms_error_pct,
        t.max_error_deg,
        t.max_error_pct,
        match (t.overshoot_pct, t.settling_time_s) {
            (Some(o), Some(s)) => format!("; overshoot {o:.2} %, 2 % settling time {s:.3} s"),
            (Some(o), None) => format!("; overshoot {o:.2} %, not settled within 2 % by the end"),
            _ => String::new(),
        }
    )];
    if r.saturated_samples > 0 {
        out.push(format!(
            "  the output was at the MFC's voltage limit at {} samples (anti-windup held the integral)",
            r.saturated_samples
        ));
    }
    if let Some(l) = &r.linear {
        let m = &l.margins;
        out.push(format!(
            "  loop linearised at {:.1} V held (plant {:.5} °/V; delay {:.4} s with the hold): phase margin {}, gain margin {}, crossover {} Hz, bandwidth {} Hz — {}",
            l.operating_voltage_v,
            l.static_gain_deg_per_v,
            l.loop_delay_s,
            m.phase_margin_deg.map_or("none".into(), |p| format!("{p:.2}°")),
            if m.gain_margin.is_finite() {
                format!("{:.3} ({:.2} dB)", m.gain_margin, 20.0 * m.gain_margin.log10())
            } else {
                "infinite".into()
            },
            m.gain_crossover_hz.map_or("–".into(), |f| format!("{f:.4}")),
            m.bandwidth_hz.map_or("–".into(), |f| format!("{f:.4}")),
            if l.stable {
                "stable".to_string()
            } else {
                format!(
                    "UNSTABLE (a closed-loop pole at Re = +{:.3} 1/s): the run shows what the loop does",
                    l.spectral_abscissa_per_s
                )
            }
        ));
    }
    out
}

/// A time step in seconds as printed: to the nanosecond, so 1/3 ms reads 0.000333333.
pub fn step_text(s: f64) -> String {
    format!("{}", (s * 1e9).round() / 1e9)
}

/// One line on the damping beyond the paper's viscous grade, if the preset has any: the model
/// with its coefficients, the loss factor's band and how well its series holds it, the
/// viscoelastic branches, the bearing friction with its width.
pub fn damping_text(preset: &acmlab::model::Preset) -> Option<String> {
    use acmlab::model::DampingModel;
    use acmlab::model::damping::constant_loss_series;
    let d = &preset.damping;
    let v = &preset.viscoelastic;
    let mut parts = Vec::new();
    match d.model {
        DampingModel::Viscous => {}
        DampingModel::Rayleigh => parts.push(format!(
            "Rayleigh α = {} 1/s (mass), β = {} s (stiffness), in place of the grades",
            d.rayleigh_mass_per_s, d.rayleigh_stiffness_s
        )),
        DampingModel::LossFactor => {
            let fit = constant_loss_series(d);
            parts.push(format!(
                "loss factor η = {} over {}–{} Hz by {} Maxwell branches per layer spring, in place of the grades (η within ±{:.1} % over the band; storage {:.3}…{:.3} × the preset's modulus across it, which holds in the band's middle; relaxed springs × {:.3})",
                d.loss_factor,
                fit.band_hz.0,
                fit.band_hz.1,
                fit.branches.len(),
                100.0 * fit.loss_error,
                fit.storage_ratio.0,
                fit.storage_ratio.1,
                fit.relaxed_ratio
            ));
        }
    }
    if !v.is_default() {
        parts.push(format!(
            "viscoelastic layers (Prony, relative to the relaxed moduli): CFC {} branch(es), MFC {} branch(es)",
            v.passive_moduli.len(),
            v.active_moduli.len()
        ));
    }
    if d.bearing_friction_n_m > 0.0 {
        parts.push(format!(
            "bearing friction T_f = {} N·m, regularised T_f·tanh(φ̇/w) with w = {} rad/s",
            d.bearing_friction_n_m, d.friction_width_rad_s
        ));
    }
    (!parts.is_empty()).then(|| format!("damping: {}", parts.join("; ")))
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_step_is_printed_to_the_nanosecond() {
        assert_eq!(super::step_text(1.0 / 3000.0), "0.000333333");
        assert_eq!(super::step_text(0.001), "0.001");
        assert_eq!(super::step_text(6.25e-5), "0.0000625");
    }
}
