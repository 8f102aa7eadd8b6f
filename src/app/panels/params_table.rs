//! The table of every scalar parameter with its key, label and unit (the "Advanced" section).

use crate::model::Preset;

/// A scalar parameter of the preset, for the "Advanced" table.
pub struct Param {
    /// Dotted preset key, e.g. `flap.mass_kg`.
    pub key: &'static str,
    /// Label shown.
    pub label: &'static str,
    /// Unit shown.
    pub unit: &'static str,
    /// Reads the value (SI).
    pub get: fn(&Preset) -> f64,
    /// Writes the value (SI).
    pub set: fn(&mut Preset, f64),
}

/// A parameter from its field path: the dotted preset key is the path itself, so the key, the
/// getter and the setter cannot disagree.
macro_rules! param {
    ($label:literal, $unit:literal, $table:ident . $field:ident) => {
        Param {
            key: concat!(stringify!($table), ".", stringify!($field)),
            label: $label,
            unit: $unit,
            get: |p| p.$table.$field,
            set: |p, v| p.$table.$field = v,
        }
    };
}

/// The parameters by group, in display order.
pub fn advanced_params() -> Vec<(&'static str, Vec<Param>)> {
    vec![
        (
            "Actuator layers",
            vec![
                param!("CFC thickness H_p", "m", actuator.passive_thickness_m),
                param!("MFC thickness H_a", "m", actuator.active_thickness_m),
                param!("CFC width B_p", "m", actuator.passive_width_m),
                param!("MFC width B_a", "m", actuator.active_width_m),
                param!("CFC density ρ_p", "kg/m³", actuator.passive_density_kg_m3),
                param!("MFC density ρ_a", "kg/m³", actuator.active_density_kg_m3),
                param!("CFC modulus E_p", "Pa", actuator.passive_youngs_modulus_pa),
                param!("MFC modulus E_a", "Pa", actuator.active_youngs_modulus_pa),
                param!("damping grade D_p", "–", actuator.passive_damping_grade),
                param!("damping grade D_a", "–", actuator.active_damping_grade),
                param!("piezo constant d33", "m/V", actuator.d33_m_per_v),
                param!("electrode spacing t_IDE", "m", actuator.electrode_spacing_m),
            ],
        ),
        (
            "Geometry",
            vec![
                param!("λ12 at A0", "°", geometry.frame_clamp_angle_deg),
                param!("κ0 of A0A", "1/m", geometry.frame_actuator_curvature_per_m),
                param!("λ34 at B", "°", geometry.flap_clamp_angle_deg),
                param!("κ0 of AB", "1/m", geometry.flap_actuator_curvature_per_m),
            ],
        ),
        (
            "Flap",
            vec![
                param!("length", "m", flap.length_m),
                param!("width", "m", flap.width_m),
                param!("thickness", "m", flap.thickness_m),
                param!("plate mass", "kg", flap.mass_kg),
                param!("clamp block mass", "kg", flap.clamp_mass_kg),
                param!(
                    "bearing damping",
                    "N·m·s/rad",
                    flap.bearing_damping_n_m_s_per_rad
                ),
                param!("gravity", "m/s²", environment.gravity_m_s2),
            ],
        ),
        (
            "Thermal",
            vec![
                param!(
                    "reference temperature",
                    "°C",
                    thermal.reference_temperature_c
                ),
                param!("CFC expansion α_p", "1/K", thermal.passive_expansion_per_k),
                param!("MFC expansion α_a", "1/K", thermal.active_expansion_per_k),
                param!("E_p per kelvin", "1/K", thermal.passive_modulus_per_k),
                param!("E_a per kelvin", "1/K", thermal.active_modulus_per_k),
                param!("d33 per kelvin", "1/K", thermal.d33_per_k),
                param!("D_p per kelvin", "1/K", thermal.passive_damping_grade_per_k),
                param!("D_a per kelvin", "1/K", thermal.active_damping_grade_per_k),
            ],
        ),
    ]
}

/// A parameter's label in the current language (`param-` and its key, dots and underscores as
/// dashes, in `assets/i18n`).
pub fn param_label(p: &Param) -> String {
    crate::i18n::tr(&format!("param-{}", p.key.replace(['.', '_'], "-")))
}

/// A group's name in the current language.
pub fn group_label(group: &str) -> String {
    crate::i18n::tr(&format!(
        "param-group-{}",
        group.to_lowercase().replace(' ', "-")
    ))
}
