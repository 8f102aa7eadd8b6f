//! Validation of a preset: every problem at once, each naming the field, the value,
//! the allowed range and the unit.

mod control;
mod outlook;

use super::derived::voltage_extremes;
use super::params::{Preset, Waveform};
pub use control::{MAX_SAMPLE_RATE_HZ, MAX_SHAPED_MODES, SHAPER_TOLERANCE_RANGE};
use control::{check_control, check_shaper, check_step_start};
pub use outlook::{
    MAX_LOSS_FACTOR, MAX_PRONY_TERMS, MAX_RAYLEIGH_MASS_PER_S, MAX_RAYLEIGH_STIFFNESS_S,
    MIN_LOSS_FACTOR,
};
use outlook::{check_damping, check_thermal, check_viscoelastic};

/// Operating range of the MFC (P1 type, datasheet), V: no preset may exceed it.
pub const MFC_VOLTAGE_RANGE_V: (f64, f64) = (-500.0, 1500.0);
/// Highest excitation frequency accepted, Hz.
pub const MAX_FREQUENCY_HZ: f64 = 200.0;
/// Largest number of cycles accepted.
pub const MAX_CYCLES: i64 = 10_000;
/// Fewest time steps per excitation period accepted.
pub const MIN_STEPS_PER_PERIOD: f64 = 20.0;
/// Range of the counterweight position along the shaft (behind B0), m.
pub const COUNTERWEIGHT_POSITION_RANGE_M: (f64, f64) = (-0.5, 0.0);
/// Largest number of active cells per actuator for refinement studies.
pub const MAX_ACTIVE_CELLS: i64 = 24;

/// One thing wrong with a preset.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// Dotted key, e.g. `flap.counterweight_mass_kg`.
    pub field: String,
    /// The offending value as written.
    pub value: String,
    /// What would be allowed, with its unit.
    pub allowed: String,
    /// The rule it breaks, for a reader who words it in another language.
    pub rule: Rule,
}

/// Which kind of rule a [`Problem`] breaks, with the numbers and unit of its range.
#[derive(Clone, Debug, PartialEq)]
pub enum Rule {
    /// Not a finite number (unit).
    Finite(String),
    /// Not > 0 (unit).
    Positive(String),
    /// Not ≥ 0 (unit).
    NonNegative(String),
    /// Outside lo … hi (unit).
    Within(f64, f64, String),
    /// Not > 0 and ≤ hi (unit).
    PositiveAtMost(f64, String),
    /// Not within 1 … hi cycles.
    Cycles(i64),
    /// The signal leaves the MFC's lo … hi V; a sine's own span lo … hi V given.
    MfcVoltage(f64, f64, Option<(f64, f64)>),
    /// Not ≤ hi (unit).
    AtMost(f64, String),
    /// A whole number outside lo … hi.
    CountWithin(i64, i64),
    /// Active cells per actuator outside 1 … hi.
    CellsWithin(i64),
    /// The element list is empty.
    NoElements,
    /// The active flags do not match the elements: (flags given, elements).
    OnePerElement(usize, usize),
    /// No element carries an MFC layer.
    NoActiveElement,
    /// `override_flap_mode` without both the frequency and the damping ratio.
    FlapModeIncomplete,
    /// A chirp without its end frequency.
    ChirpEndMissing,
    /// A time step too coarse for the highest excitation frequency: (frequency Hz, fewest
    /// steps per period, largest step s).
    TooCoarse(f64, f64, f64),
    /// Re-dividing the MFC region needs one contiguous run of active elements.
    ActiveRunNotContiguous,
    /// A linear temperature law that turns a property non-positive at the preset's temperature:
    /// (the property, the temperature difference K).
    ThermalFactor(String, f64),
    /// A start voltage given to a signal that is not a step.
    StepOnly,
    /// A list of per-mode values that matches neither one value nor the modes: (given, modes).
    OnePerMode(usize, usize),
    /// One end of a frequency band without the other.
    BandIncomplete,
    /// A band given to a shaper that is not `si`.
    BandForSiOnly,
    /// A csv setpoint without its file.
    SetpointFileMissing,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} = {}: {}", self.field, self.value, self.allowed)
    }
}

/// Collects problems; small helpers keep each rule one line.
#[derive(Default)]
struct Checker {
    problems: Vec<Problem>,
}

impl Checker {
    fn push_rule(
        &mut self,
        field: &str,
        value: impl std::fmt::Display,
        allowed: impl Into<String>,
        rule: Rule,
    ) {
        self.problems.push(Problem {
            field: field.to_string(),
            value: value.to_string(),
            allowed: allowed.into(),
            rule,
        });
    }

    /// Finite; returns whether further checks make sense.
    fn finite(&mut self, field: &str, v: f64, unit: &str) -> bool {
        if v.is_finite() {
            return true;
        }
        self.push_rule(
            field,
            v,
            format!("must be a finite number ({unit})"),
            Rule::Finite(unit.into()),
        );
        false
    }

    fn positive(&mut self, field: &str, v: f64, unit: &str) {
        if self.finite(field, v, unit) && v <= 0.0 {
            self.push_rule(
                field,
                v,
                format!("must be > 0 {unit}"),
                Rule::Positive(unit.into()),
            );
        }
    }

    fn non_negative(&mut self, field: &str, v: f64, unit: &str) {
        if self.finite(field, v, unit) && v < 0.0 {
            self.push_rule(
                field,
                v,
                format!("must be ≥ 0 {unit}"),
                Rule::NonNegative(unit.into()),
            );
        }
    }

    fn within(&mut self, field: &str, v: f64, lo: f64, hi: f64, unit: &str) {
        if self.finite(field, v, unit) && !(lo..=hi).contains(&v) {
            self.push_rule(
                field,
                v,
                format!("must be within {lo} … {hi} {unit}"),
                Rule::Within(lo, hi, unit.into()),
            );
        }
    }
}

/// Checks a preset against every rule; `Ok` or all the problems found.
pub fn validate(p: &Preset) -> Result<(), Vec<Problem>> {
    let mut c = Checker::default();
    check_actuator(p, &mut c);
    check_excitation(p, &mut c);
    check_geometry(p, &mut c);
    check_flap(p, &mut c);
    c.non_negative(
        "environment.gravity_m_s2",
        p.environment.gravity_m_s2,
        "m/s²",
    );
    if let Some(f) = p.analytic.natural_frequency_hz {
        c.within(
            "analytic.natural_frequency_hz",
            f,
            1e-3,
            MAX_FREQUENCY_HZ,
            "Hz",
        );
    }
    // ζ = 0 has no steady state at resonance.
    if let Some(z) = p.analytic.damping_ratio {
        c.within("analytic.damping_ratio", z, 1e-6, 10.0, "(dimensionless)");
    }
    if p.analytic.override_flap_mode
        && (p.analytic.natural_frequency_hz.is_none() || p.analytic.damping_ratio.is_none())
    {
        c.problems.push(Problem {
            field: "analytic.override_flap_mode".into(),
            value: "true".into(),
            allowed: "needs both analytic.natural_frequency_hz and analytic.damping_ratio".into(),
            rule: Rule::FlapModeIncomplete,
        });
    }
    c.within(
        "analytic.forcing_damping_share",
        p.analytic.forcing_damping_share,
        0.0,
        1.0,
        "(dimensionless)",
    );
    check_simulation(p, &mut c);
    check_hysteresis(p, &mut c);
    check_thermal(p, &mut c);
    check_damping(p, &mut c);
    check_viscoelastic(p, &mut c);
    check_step_start(p, &mut c);
    check_shaper(p, &mut c);
    check_control(p, &mut c);
    if c.problems.is_empty() {
        Ok(())
    } else {
        Err(c.problems)
    }
}

fn check_actuator(p: &Preset, c: &mut Checker) {
    let a = &p.actuator;
    if a.element_lengths_m.is_empty() {
        c.push_rule(
            "actuator.element_lengths_m",
            "[]",
            "needs at least one element",
            Rule::NoElements,
        );
    }
    for (j, &l) in a.element_lengths_m.iter().enumerate() {
        c.positive(&format!("actuator.element_lengths_m[{j}]"), l, "m");
    }
    if a.element_active.len() != a.element_lengths_m.len() {
        c.push_rule(
            "actuator.element_active",
            format!("{} entries", a.element_active.len()),
            format!(
                "needs one entry per element ({} elements in actuator.element_lengths_m)",
                a.element_lengths_m.len()
            ),
            Rule::OnePerElement(a.element_active.len(), a.element_lengths_m.len()),
        );
    }
    if !a.element_active.is_empty() && !a.element_active.contains(&true) {
        c.push_rule(
            "actuator.element_active",
            "no active element",
            "needs at least one element with an MFC layer (true), or nothing drives the flap",
            Rule::NoActiveElement,
        );
    }
    for (field, v, unit) in [
        ("actuator.passive_thickness_m", a.passive_thickness_m, "m"),
        ("actuator.active_thickness_m", a.active_thickness_m, "m"),
        ("actuator.passive_width_m", a.passive_width_m, "m"),
        ("actuator.active_width_m", a.active_width_m, "m"),
        (
            "actuator.passive_density_kg_m3",
            a.passive_density_kg_m3,
            "kg/m³",
        ),
        (
            "actuator.active_density_kg_m3",
            a.active_density_kg_m3,
            "kg/m³",
        ),
        (
            "actuator.passive_youngs_modulus_pa",
            a.passive_youngs_modulus_pa,
            "Pa",
        ),
        (
            "actuator.active_youngs_modulus_pa",
            a.active_youngs_modulus_pa,
            "Pa",
        ),
        ("actuator.d33_m_per_v", a.d33_m_per_v, "m/V"),
        ("actuator.electrode_spacing_m", a.electrode_spacing_m, "m"),
    ] {
        c.positive(field, v, unit);
    }
    c.non_negative(
        "actuator.passive_damping_grade",
        a.passive_damping_grade,
        "(dimensionless)",
    );
    c.non_negative(
        "actuator.active_damping_grade",
        a.active_damping_grade,
        "(dimensionless)",
    );
}

fn check_excitation(p: &Preset, c: &mut Checker) {
    let e = &p.excitation;
    let (mfc_lo, mfc_hi) = MFC_VOLTAGE_RANGE_V;
    c.within(
        "excitation.voltage_min_v",
        e.voltage_min_v,
        mfc_lo,
        0.0,
        "V (MFC P1 range)",
    );
    c.within(
        "excitation.voltage_max_v",
        e.voltage_max_v,
        0.0,
        mfc_hi,
        "V (MFC P1 range)",
    );
    let lo = e.voltage_min_v.clamp(mfc_lo, 0.0);
    let hi = e.voltage_max_v.clamp(0.0, mfc_hi);
    if c.finite("excitation.voltage_amplitude_v", e.voltage_amplitude_v, "V") {
        let (u_lo, u_hi) = voltage_extremes(e.waveform, e.voltage_amplitude_v);
        if u_lo < lo || u_hi > hi {
            let reach = if e.waveform == Waveform::Sine {
                format!(
                    "a {} signal of this amplitude spans {u_lo} … {u_hi} V; ",
                    e.waveform
                )
            } else {
                String::new()
            };
            c.push_rule(
                "excitation.voltage_amplitude_v",
                e.voltage_amplitude_v,
                format!("{reach}the MFC allows {lo} … {hi} V"),
                Rule::MfcVoltage(
                    lo,
                    hi,
                    (e.waveform == Waveform::Sine).then_some((u_lo, u_hi)),
                ),
            );
        }
    }
    if c.finite("excitation.frequency_hz", e.frequency_hz, "Hz")
        && (e.frequency_hz <= 0.0 || e.frequency_hz > MAX_FREQUENCY_HZ)
    {
        c.push_rule(
            "excitation.frequency_hz",
            e.frequency_hz,
            format!("must be > 0 and ≤ {MAX_FREQUENCY_HZ} Hz"),
            Rule::PositiveAtMost(MAX_FREQUENCY_HZ, "Hz".into()),
        );
    }
    if !(1..=MAX_CYCLES).contains(&e.cycles) {
        c.push_rule(
            "excitation.cycles",
            e.cycles,
            format!("must be within 1 … {MAX_CYCLES} cycles"),
            Rule::Cycles(MAX_CYCLES),
        );
    }
    if e.waveform == Waveform::Chirp {
        match e.chirp_end_frequency_hz {
            None => c.push_rule(
                "excitation.chirp_end_frequency_hz",
                "(missing)",
                "a chirp needs an end frequency > 0 Hz",
                Rule::ChirpEndMissing,
            ),
            Some(f) => {
                if c.finite("excitation.chirp_end_frequency_hz", f, "Hz")
                    && (f <= 0.0 || f > MAX_FREQUENCY_HZ)
                {
                    c.push_rule(
                        "excitation.chirp_end_frequency_hz",
                        f,
                        format!("must be > 0 and ≤ {MAX_FREQUENCY_HZ} Hz"),
                        Rule::PositiveAtMost(MAX_FREQUENCY_HZ, "Hz".into()),
                    );
                }
            }
        }
    }
}

fn check_geometry(p: &Preset, c: &mut Checker) {
    let g = &p.geometry;
    for (j, v) in g.frame_clamp_m.iter().enumerate() {
        c.within(&format!("geometry.frame_clamp_m[{j}]"), *v, -1.0, 1.0, "m");
    }
    for (j, v) in g.flap_clamp_m.iter().enumerate() {
        c.within(&format!("geometry.flap_clamp_m[{j}]"), *v, -1.0, 1.0, "m");
    }
    c.within(
        "geometry.frame_clamp_angle_deg",
        g.frame_clamp_angle_deg,
        -360.0,
        360.0,
        "°",
    );
    c.within(
        "geometry.flap_clamp_angle_deg",
        g.flap_clamp_angle_deg,
        -360.0,
        360.0,
        "°",
    );
    c.within(
        "geometry.frame_actuator_curvature_per_m",
        g.frame_actuator_curvature_per_m,
        -100.0,
        100.0,
        "1/m",
    );
    c.within(
        "geometry.flap_actuator_curvature_per_m",
        g.flap_actuator_curvature_per_m,
        -100.0,
        100.0,
        "1/m",
    );
}

fn check_flap(p: &Preset, c: &mut Checker) {
    let f = &p.flap;
    c.positive("flap.length_m", f.length_m, "m");
    c.positive("flap.width_m", f.width_m, "m");
    c.positive("flap.thickness_m", f.thickness_m, "m");
    c.positive("flap.mass_kg", f.mass_kg, "kg");
    c.non_negative("flap.clamp_mass_kg", f.clamp_mass_kg, "kg");
    c.non_negative("flap.counterweight_mass_kg", f.counterweight_mass_kg, "kg");
    let (lo, hi) = COUNTERWEIGHT_POSITION_RANGE_M;
    c.within(
        "flap.counterweight_position_m",
        f.counterweight_position_m,
        lo,
        hi,
        "m (along the shaft behind B0)",
    );
    c.non_negative(
        "flap.bearing_damping_n_m_s_per_rad",
        f.bearing_damping_n_m_s_per_rad,
        "N·m·s/rad",
    );
}

fn check_simulation(p: &Preset, c: &mut Checker) {
    let s = &p.simulation;
    if let Some(dt) = s.time_step_s
        && c.finite("simulation.time_step_s", dt, "s")
    {
        let f_max = match (p.excitation.waveform, p.excitation.chirp_end_frequency_hz) {
            (Waveform::Chirp, Some(f1)) => p.excitation.frequency_hz.max(f1),
            _ => p.excitation.frequency_hz,
        };
        let dt_max = 1.0 / (MIN_STEPS_PER_PERIOD * f_max);
        if dt <= 0.0 {
            c.push_rule(
                "simulation.time_step_s",
                dt,
                "must be > 0 s",
                Rule::Positive("s".into()),
            );
        } else if f_max.is_finite() && f_max > 0.0 && dt > dt_max {
            c.push_rule(
                    "simulation.time_step_s",
                    dt,
                    format!(
                        "too coarse for {f_max} Hz: needs ≥ {MIN_STEPS_PER_PERIOD} steps per period, i.e. ≤ {dt_max:.3e} s"
                    ),
                    Rule::TooCoarse(f_max, MIN_STEPS_PER_PERIOD, dt_max),
                );
        } else if dt > 0.01 {
            c.push_rule(
                "simulation.time_step_s",
                dt,
                "must be ≤ 0.01 s",
                Rule::AtMost(0.01, "s".into()),
            );
        }
    }
    if let Some(t) = s.tolerance_deg {
        c.within("simulation.tolerance_deg", t, 1e-4, 1.0, "°");
    }
    c.within(
        "simulation.output_interval_s",
        s.output_interval_s,
        1e-6,
        1.0,
        "s",
    );
    if let Some(n) = s.active_cells {
        if !(1..=MAX_ACTIVE_CELLS).contains(&n) {
            c.push_rule(
                "simulation.active_cells",
                n,
                format!("must be within 1 … {MAX_ACTIVE_CELLS} cells per actuator"),
                Rule::CellsWithin(MAX_ACTIVE_CELLS),
            );
        } else {
            let act = &p.actuator.element_active;
            let runs = act.windows(2).filter(|w| !w[0] && w[1]).count()
                + usize::from(act.first() == Some(&true));
            let n_given = act.iter().filter(|&&a| a).count() as i64;
            if n != n_given && runs != 1 {
                c.push_rule(
                    "simulation.active_cells",
                    n,
                    "re-dividing the MFC region needs exactly one contiguous run of active elements in actuator.element_active",
                    Rule::ActiveRunNotContiguous,
                );
            }
        }
    }
}

fn check_hysteresis(p: &Preset, c: &mut Checker) {
    let h = &p.hysteresis;
    if !(1..=64).contains(&h.operators) {
        c.push_rule(
            "hysteresis.operators",
            h.operators,
            "must be within 1 … 64",
            Rule::CountWithin(1, 64),
        );
    }
    c.within(
        "hysteresis.loop_width_fraction",
        h.loop_width_fraction,
        0.0,
        0.3,
        "(fraction of the stroke)",
    );
    c.within(
        "hysteresis.reference_voltage_v",
        h.reference_voltage_v,
        1.0,
        MFC_VOLTAGE_RANGE_V.1,
        "V",
    );
    c.within(
        "hysteresis.low_field_gain_ratio",
        h.low_field_gain_ratio,
        0.55,
        1.0,
        "(dimensionless)",
    );
    c.within(
        "hysteresis.creep_per_decade",
        h.creep_per_decade,
        0.0,
        0.05,
        "(fraction per decade)",
    );
    c.within(
        "hysteresis.creep_reference_time_s",
        h.creep_reference_time_s,
        1e-3,
        10.0,
        "s",
    );
    if !(1..=8).contains(&h.creep_decades) {
        c.push_rule(
            "hysteresis.creep_decades",
            h.creep_decades,
            "must be within 1 … 8",
            Rule::CountWithin(1, 8),
        );
    }
}
