//! Validation of a preset: every problem at once, each naming the field, the value,
//! the allowed range and the unit.

use super::damping::DampingModel;
use super::derived::voltage_extremes;
use super::params::{Preset, Waveform};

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

/// Absolute zero, °C: the lowest a temperature can be.
const ABSOLUTE_ZERO_C: f64 = -273.15;
/// Highest temperature accepted, °C (beyond it the MFC's epoxy and the linear laws are gone).
const MAX_TEMPERATURE_C: f64 = 200.0;

fn check_thermal(p: &Preset, c: &mut Checker) {
    let t = &p.thermal;
    for (field, v) in [
        ("thermal.temperature_c", t.temperature_c),
        ("thermal.reference_temperature_c", t.reference_temperature_c),
    ] {
        if v <= ABSOLUTE_ZERO_C {
            c.push_rule(
                field,
                v,
                format!(
                    "must be above absolute zero, within {ABSOLUTE_ZERO_C} … {MAX_TEMPERATURE_C} °C"
                ),
                Rule::Within(ABSOLUTE_ZERO_C, MAX_TEMPERATURE_C, "°C".into()),
            );
        } else {
            c.within(field, v, ABSOLUTE_ZERO_C, MAX_TEMPERATURE_C, "°C");
        }
    }
    for (field, v) in [
        ("thermal.passive_expansion_per_k", t.passive_expansion_per_k),
        ("thermal.active_expansion_per_k", t.active_expansion_per_k),
    ] {
        c.within(field, v, -5e-5, 1e-4, "1/K");
    }
    for (field, v) in t.relative_coefficients() {
        c.within(field, v, -0.05, 0.05, "1/K");
    }
    let dt = t.temperature_difference_k();
    // An out-of-range temperature is the one error; the factors it would spoil are not another.
    let in_range = |v: f64| v > ABSOLUTE_ZERO_C && v <= MAX_TEMPERATURE_C;
    if !dt.is_finite() || !in_range(t.temperature_c) || !in_range(t.reference_temperature_c) {
        return;
    }
    for (field, v) in t.relative_coefficients() {
        let factor = 1.0 + v * dt;
        if v.is_finite() && factor <= 0.0 {
            c.push_rule(
                field,
                v,
                format!(
                    "turns its property non-positive {dt} K from the reference (needs 1 + c·ΔT > 0)"
                ),
                Rule::ThermalFactor(field.to_string(), dt),
            );
        }
    }
}

/// Largest Rayleigh α, 1/s: the mass-proportional force is explicit (extrapolated to the step's
/// start, `sim::damping`), stable while α·dt < 0.45, at the coarsest companion step of an
/// extrapolated run (4 × 7 ms) too; 15/s damps the 0.75-Hz flap mode 1.6 times over critical.
pub const MAX_RAYLEIGH_MASS_PER_S: f64 = 15.0;
/// Largest Rayleigh β, s (the paper's grade is β ≈ 0.145 s on the CFC springs).
pub const MAX_RAYLEIGH_STIFFNESS_S: f64 = 1.0;
/// Largest loss factor (structural damping of fibre composites and MFCs: 0.001 … 0.1). Beyond
/// it a constant loss over the series' decades (Kramers–Kronig: E′ ∝ ω^(2η/π)) leaves a
/// relaxed modulus too soft to hold the flap (the series spans the band plus two decades each
/// side), and the series' band error passes 8 %.
pub const MAX_LOSS_FACTOR: f64 = 0.2;
/// Smallest loss factor under the loss-factor model (below it the layers are undamped).
pub const MIN_LOSS_FACTOR: f64 = 1e-4;
/// Most branches of a layer's Prony series.
pub const MAX_PRONY_TERMS: usize = 8;

fn check_damping(p: &Preset, c: &mut Checker) {
    let d = &p.damping;
    // A law chosen with nothing in it would leave the layers undamped (the grades are off).
    if d.model == DampingModel::LossFactor
        && d.loss_factor.is_finite()
        && d.loss_factor < MIN_LOSS_FACTOR
    {
        c.push_rule(
            "damping.loss_factor",
            d.loss_factor,
            format!("must be within {MIN_LOSS_FACTOR} … {MAX_LOSS_FACTOR} under damping.model = \"loss-factor\""),
            Rule::Within(MIN_LOSS_FACTOR, MAX_LOSS_FACTOR, String::new()),
        );
    }
    if d.model == DampingModel::Rayleigh
        && d.rayleigh_mass_per_s == 0.0
        && d.rayleigh_stiffness_s == 0.0
    {
        c.push_rule(
            "damping.rayleigh_stiffness_s",
            d.rayleigh_stiffness_s,
            "must be above 0 where damping.rayleigh_mass_per_s is 0 under damping.model = \"rayleigh\" (both 0: no damping at all)",
            Rule::Within(f64::MIN_POSITIVE, MAX_RAYLEIGH_STIFFNESS_S, "s".into()),
        );
    }
    c.within(
        "damping.rayleigh_mass_per_s",
        d.rayleigh_mass_per_s,
        0.0,
        MAX_RAYLEIGH_MASS_PER_S,
        "1/s",
    );
    c.within(
        "damping.rayleigh_stiffness_s",
        d.rayleigh_stiffness_s,
        0.0,
        MAX_RAYLEIGH_STIFFNESS_S,
        "s",
    );
    c.within(
        "damping.loss_factor",
        d.loss_factor,
        0.0,
        MAX_LOSS_FACTOR,
        "(dimensionless)",
    );
    c.within(
        "damping.loss_band_low_hz",
        d.loss_band_low_hz,
        1e-3,
        MAX_FREQUENCY_HZ,
        "Hz",
    );
    if d.loss_band_low_hz.is_finite() && (1e-3..=MAX_FREQUENCY_HZ).contains(&d.loss_band_low_hz) {
        let lo = d.loss_band_low_hz * 2.0;
        let hi = (d.loss_band_low_hz * 1e4).min(1e4);
        c.within(
            "damping.loss_band_high_hz",
            d.loss_band_high_hz,
            lo,
            hi,
            "Hz",
        );
    }
    c.within(
        "damping.bearing_friction_n_m",
        d.bearing_friction_n_m,
        0.0,
        0.1,
        "N·m",
    );
    c.within(
        "damping.friction_width_rad_s",
        d.friction_width_rad_s,
        1e-4,
        1.0,
        "rad/s",
    );
}

fn check_viscoelastic(p: &Preset, c: &mut Checker) {
    let v = &p.viscoelastic;
    for (layer, moduli, times) in [
        ("passive", &v.passive_moduli, &v.passive_times_s),
        ("active", &v.active_moduli, &v.active_times_s),
    ] {
        let moduli_key = format!("viscoelastic.{layer}_moduli");
        let times_key = format!("viscoelastic.{layer}_times_s");
        if moduli.len() != times.len() || moduli.len() > MAX_PRONY_TERMS {
            c.push_rule(
                &times_key,
                format!("{times:?}"),
                format!(
                    "needs one relaxation time per modulus in {moduli_key} ({} there, {} here), at most {MAX_PRONY_TERMS} terms",
                    moduli.len(),
                    times.len()
                ),
                Rule::CountWithin(moduli.len() as i64, MAX_PRONY_TERMS as i64),
            );
            // The terms are not pairs yet: one problem, not one per term.
            continue;
        }
        for (i, &g) in moduli.iter().enumerate() {
            c.within(
                &format!("{moduli_key}[{i}]"),
                g,
                0.0,
                100.0,
                "(relative to E∞)",
            );
        }
        for (i, &t) in times.iter().enumerate() {
            c.within(&format!("{times_key}[{i}]"), t, 1e-5, 1e4, "s");
        }
    }
}
