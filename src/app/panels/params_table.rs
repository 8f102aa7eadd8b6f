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

macro_rules! param {
    ($key:literal, $label:literal, $unit:literal, $($path:ident).+) => {
        Param { key: $key, label: $label, unit: $unit, get: |p| p.$($path).+, set: |p, v| p.$($path).+ = v }
    };
}

/// The parameters by group, in display order.
pub fn advanced_params() -> Vec<(&'static str, Vec<Param>)> {
    vec![
        (
            "Actuator layers",
            vec![
                param!(
                    "actuator.passive_thickness_m",
                    "CFC thickness H_p",
                    "m",
                    actuator.passive_thickness_m
                ),
                param!(
                    "actuator.active_thickness_m",
                    "MFC thickness H_a",
                    "m",
                    actuator.active_thickness_m
                ),
                param!(
                    "actuator.passive_width_m",
                    "CFC width B_p",
                    "m",
                    actuator.passive_width_m
                ),
                param!(
                    "actuator.active_width_m",
                    "MFC width B_a",
                    "m",
                    actuator.active_width_m
                ),
                param!(
                    "actuator.passive_density_kg_m3",
                    "CFC density ρ_p",
                    "kg/m³",
                    actuator.passive_density_kg_m3
                ),
                param!(
                    "actuator.active_density_kg_m3",
                    "MFC density ρ_a",
                    "kg/m³",
                    actuator.active_density_kg_m3
                ),
                param!(
                    "actuator.passive_youngs_modulus_pa",
                    "CFC modulus E_p",
                    "Pa",
                    actuator.passive_youngs_modulus_pa
                ),
                param!(
                    "actuator.active_youngs_modulus_pa",
                    "MFC modulus E_a",
                    "Pa",
                    actuator.active_youngs_modulus_pa
                ),
                param!(
                    "actuator.passive_damping_grade",
                    "damping grade D_p",
                    "–",
                    actuator.passive_damping_grade
                ),
                param!(
                    "actuator.active_damping_grade",
                    "damping grade D_a",
                    "–",
                    actuator.active_damping_grade
                ),
                param!(
                    "actuator.d33_m_per_v",
                    "piezo constant d33",
                    "m/V",
                    actuator.d33_m_per_v
                ),
                param!(
                    "actuator.electrode_spacing_m",
                    "electrode spacing t_IDE",
                    "m",
                    actuator.electrode_spacing_m
                ),
            ],
        ),
        (
            "Geometry",
            vec![
                param!(
                    "geometry.frame_clamp_angle_deg",
                    "λ12 at A0",
                    "°",
                    geometry.frame_clamp_angle_deg
                ),
                param!(
                    "geometry.frame_actuator_curvature_per_m",
                    "κ0 of A0A",
                    "1/m",
                    geometry.frame_actuator_curvature_per_m
                ),
                param!(
                    "geometry.flap_clamp_angle_deg",
                    "λ34 at B",
                    "°",
                    geometry.flap_clamp_angle_deg
                ),
                param!(
                    "geometry.flap_actuator_curvature_per_m",
                    "κ0 of AB",
                    "1/m",
                    geometry.flap_actuator_curvature_per_m
                ),
            ],
        ),
        (
            "Flap",
            vec![
                param!("flap.length_m", "length", "m", flap.length_m),
                param!("flap.width_m", "width", "m", flap.width_m),
                param!("flap.thickness_m", "thickness", "m", flap.thickness_m),
                param!("flap.mass_kg", "plate mass", "kg", flap.mass_kg),
                param!(
                    "flap.clamp_mass_kg",
                    "clamp block mass",
                    "kg",
                    flap.clamp_mass_kg
                ),
                param!(
                    "flap.bearing_damping_n_m_s_per_rad",
                    "bearing damping",
                    "N·m·s/rad",
                    flap.bearing_damping_n_m_s_per_rad
                ),
                param!(
                    "environment.gravity_m_s2",
                    "gravity",
                    "m/s²",
                    environment.gravity_m_s2
                ),
            ],
        ),
    ]
}
