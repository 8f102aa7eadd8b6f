//! The checks of the tables beyond the paper (its outlook, Sec. 8): `[thermal]`, `[damping]`
//! and `[viscoelastic]`, with their limits.

use super::super::damping::DampingModel;
use super::super::params::Preset;
use super::{Checker, MAX_FREQUENCY_HZ, Rule};

/// Absolute zero, °C: the lowest a temperature can be.
const ABSOLUTE_ZERO_C: f64 = -273.15;
/// Highest temperature accepted, °C (beyond it the MFC's epoxy and the linear laws are gone).
const MAX_TEMPERATURE_C: f64 = 200.0;

pub(super) fn check_thermal(p: &Preset, c: &mut Checker) {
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

pub(super) fn check_damping(p: &Preset, c: &mut Checker) {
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

pub(super) fn check_viscoelastic(p: &Preset, c: &mut Checker) {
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
