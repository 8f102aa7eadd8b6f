//! Closed forms of a free straight two-layer cell's thermal curvature: the model's own (rigid
//! rockers with a torsion spring and an MFC traction spring at offset e that has no bending
//! stiffness of its own) and Timoshenko's bimetal strip (1925), whose layers also bend; the
//! gap between them is the pseudo-rigid-body model's form error for this load.

use super::{actuator_at_temperature, relative_thermal_strain};
use crate::model::Preset;

/// A free straight active cell's curvature at the preset's temperature, with no voltage
/// (1/m, positive with the MFC on the convex side).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct BimorphCurvature {
    /// The MFC's thermal strain relative to the CFC, Δε (dimensionless).
    pub relative_strain: f64,
    /// The model's two-spring closed form, κ = E_aA_a·e·Δε / (E_pI_p + E_aA_a·e²), 1/m.
    pub model_per_m: f64,
    /// Timoshenko's bimetal strip,
    /// κ = 6Δε(1 + m)² / (h·[3(1 + m)² + (1 + mn)(m² + 1/(mn))]),
    /// m = t_p/t_a, n = E_p·b_p/(E_a·b_a), h = t_p + t_a, 1/m.
    pub timoshenko_per_m: f64,
}

impl BimorphCurvature {
    /// (model − Timoshenko)/Timoshenko: the model-form gap (NaN with no thermal strain).
    pub fn model_form_gap(&self) -> f64 {
        if self.timoshenko_per_m == 0.0 {
            return f64::NAN;
        }
        self.model_per_m / self.timoshenko_per_m - 1.0
    }
}

/// Both closed forms at the preset's temperature (materials at that temperature).
pub fn bimorph_curvature(preset: &Preset) -> BimorphCurvature {
    let a = actuator_at_temperature(preset);
    let strain = relative_thermal_strain(preset);
    let (tp, ta) = (a.passive_thickness_m, a.active_thickness_m);
    let e = 0.5 * (tp + ta);
    let passive_bending = a.passive_youngs_modulus_pa * a.passive_width_m * tp.powi(3) / 12.0;
    let active_axial = a.active_youngs_modulus_pa * a.active_width_m * ta;
    let model_per_m = active_axial * e * strain / (passive_bending + active_axial * e * e);
    let m = tp / ta;
    let n = a.passive_youngs_modulus_pa * a.passive_width_m
        / (a.active_youngs_modulus_pa * a.active_width_m);
    let h = tp + ta;
    let timoshenko_per_m = 6.0 * strain * (1.0 + m).powi(2)
        / (h * (3.0 * (1.0 + m).powi(2) + (1.0 + m * n) * (m * m + 1.0 / (m * n))));
    BimorphCurvature {
        relative_strain: strain,
        model_per_m,
        timoshenko_per_m,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_layers_in_timoshenko_give_his_textbook_value() {
        // m = n = 1: κ = 3Δε/(2h) (Timoshenko 1925, equal thickness and modulus).
        let mut p = Preset::demonstrator();
        let a = &mut p.actuator;
        a.active_thickness_m = a.passive_thickness_m;
        a.active_width_m = a.passive_width_m;
        a.active_youngs_modulus_pa = a.passive_youngs_modulus_pa;
        // The two moduli must stay equal at the temperature, and h is the warm thickness.
        p.thermal.active_modulus_per_k = p.thermal.passive_modulus_per_k;
        p.thermal.temperature_c += 50.0;
        let k = bimorph_curvature(&p);
        let h = 2.0 * actuator_at_temperature(&p).passive_thickness_m;
        assert!((k.timoshenko_per_m / (1.5 * k.relative_strain / h) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn equal_expansion_bends_nothing_and_the_gap_is_stated() {
        let mut p = Preset::demonstrator();
        p.thermal.temperature_c += 30.0;
        let k = bimorph_curvature(&p);
        assert!(k.model_per_m > 0.0 && k.timoshenko_per_m > 0.0);
        let gap = k.model_form_gap();
        assert!(gap.abs() > 0.05 && gap.abs() < 0.4, "gap {gap}");
        p.thermal.active_expansion_per_k = p.thermal.passive_expansion_per_k;
        let k = bimorph_curvature(&p);
        assert_eq!(k.model_per_m, 0.0);
        assert_eq!(k.timoshenko_per_m, 0.0);
    }
}
