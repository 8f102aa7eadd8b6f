//! Temperature, the first part of the paper's outlook (Sec. 8): a `[thermal]` table, the
//! materials at a temperature (linear laws about a reference), and the thermal bimorph — a
//! two-layer cell whose layers expand unequally bends with no voltage.
//!
//! The MFC's thermal strain relative to the CFC layer, Δε = (α_a − α_p)·ΔT, pulls the active
//! layer's traction spring exactly as the free stroke x3 does, so the simulator carries it as a
//! stroke-equivalent voltage ([`thermal_offset_v`]) added to the drive; the CFC's own expansion
//! lengthens the chain. At the reference temperature nothing is computed: every output is the
//! paper's model bit for bit.

mod bimorph;
mod table;

pub use bimorph::{BimorphCurvature, bimorph_curvature};
pub use table::ThermalTable;

use std::borrow::Cow;

use super::params::{ActuatorParams, Preset};

/// The actuator's materials at the preset's temperature: moduli, d33 and damping grades scaled
/// by their linear temperature laws, element lengths stretched by the CFC layer's expansion and
/// the densities thinned to keep each element's mass. Borrowed unchanged at the reference.
pub fn actuator_at_temperature(preset: &Preset) -> Cow<'_, ActuatorParams> {
    let t = &preset.thermal;
    let dt = t.temperature_difference_k();
    if dt == 0.0 {
        return Cow::Borrowed(&preset.actuator);
    }
    let mut a = preset.actuator.clone();
    let stretch = 1.0 + t.passive_expansion_per_k * dt;
    for l in &mut a.element_lengths_m {
        *l *= stretch;
    }
    a.passive_density_kg_m3 /= stretch;
    a.active_density_kg_m3 /= stretch;
    a.passive_youngs_modulus_pa *= 1.0 + t.passive_modulus_per_k * dt;
    a.active_youngs_modulus_pa *= 1.0 + t.active_modulus_per_k * dt;
    a.d33_m_per_v *= 1.0 + t.d33_per_k * dt;
    a.passive_damping_grade *= 1.0 + t.passive_damping_grade_per_k * dt;
    a.active_damping_grade *= 1.0 + t.active_damping_grade_per_k * dt;
    Cow::Owned(a)
}

/// The MFC's free thermal strain relative to the CFC layer, Δε = (α_a − α_p)·ΔT (dimensionless).
pub fn relative_thermal_strain(preset: &Preset) -> f64 {
    let t = &preset.thermal;
    let dt = t.temperature_difference_k();
    if dt == 0.0 {
        return 0.0;
    }
    (t.active_expansion_per_k - t.passive_expansion_per_k) * dt
}

/// The thermal strain as the voltage that would give the same free stroke, V: Δε·t_IDE/d33(T)
/// (every active cell's stroke per volt is d33·L/t_IDE, its thermal stroke Δε·L). 0 at the
/// reference temperature.
pub fn thermal_offset_v(preset: &Preset) -> f64 {
    let strain = relative_thermal_strain(preset);
    if strain == 0.0 {
        return 0.0;
    }
    let a = actuator_at_temperature(preset);
    strain * a.electrode_spacing_m / a.d33_m_per_v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_temperature_borrows_the_preset_unchanged() {
        let p = Preset::demonstrator();
        assert!(matches!(actuator_at_temperature(&p), Cow::Borrowed(_)));
        assert_eq!(thermal_offset_v(&p), 0.0);
    }

    #[test]
    fn a_warm_day_stretches_softens_and_keeps_the_mass() {
        let mut p = Preset::demonstrator();
        p.thermal.temperature_c = p.thermal.reference_temperature_c + 40.0;
        let a = actuator_at_temperature(&p);
        let r = &p.actuator;
        let stretch = 1.0 + 40.0 * p.thermal.passive_expansion_per_k;
        assert!((a.element_lengths_m[1] / r.element_lengths_m[1] - stretch).abs() < 1e-15);
        let mass = |x: &ActuatorParams| x.passive_density_kg_m3 * x.element_lengths_m[1];
        assert!((mass(&a) / mass(r) - 1.0).abs() < 1e-14);
        let e_ratio = a.active_youngs_modulus_pa / r.active_youngs_modulus_pa;
        assert!((e_ratio - (1.0 + 40.0 * p.thermal.active_modulus_per_k)).abs() < 1e-14);
        let strain = relative_thermal_strain(&p);
        let expected =
            40.0 * (p.thermal.active_expansion_per_k - p.thermal.passive_expansion_per_k);
        assert!((strain - expected).abs() < 1e-18);
        // The offset voltage gives the thermal stroke through the warm d33.
        let stroke_per_volt = a.d33_m_per_v / a.electrode_spacing_m;
        assert!((thermal_offset_v(&p) * stroke_per_volt - strain).abs() < 1e-15);
    }
}
