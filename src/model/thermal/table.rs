//! The `[thermal]` table of a preset: the temperature of the experiment, the reference the
//! other tables hold at, and each layer's expansion and temperature coefficients (linear laws).

use serde::{Deserialize, Serialize};

/// The `[thermal]` table (°C, 1/K). Every material property P of `[actuator]` holds at the
/// reference temperature; at T it is P·(1 + c·(T − T_ref)) with the coefficient c named here.
/// Absent from a preset or at its defaults, the table is not written back (old presets and
/// every output stay as they were).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ThermalTable {
    /// Temperature of the experiment, °C.
    pub temperature_c: f64,
    /// Temperature the `[actuator]` values hold at, °C.
    pub reference_temperature_c: f64,
    /// CFC layer's coefficient of thermal expansion along the cell, 1/K.
    pub passive_expansion_per_k: f64,
    /// MFC layer's coefficient of thermal expansion along its fibres (the cell), 1/K.
    pub active_expansion_per_k: f64,
    /// Relative change of E_p per kelvin, 1/K.
    pub passive_modulus_per_k: f64,
    /// Relative change of E_a per kelvin, 1/K.
    pub active_modulus_per_k: f64,
    /// Relative change of d33 (the free stroke per volt) per kelvin, 1/K.
    pub d33_per_k: f64,
    /// Relative change of the damping grade D_p per kelvin, 1/K.
    pub passive_damping_grade_per_k: f64,
    /// Relative change of the damping grade D_a per kelvin, 1/K.
    pub active_damping_grade_per_k: f64,
}

/// The shipped reference temperature, °C (a laboratory; the paper does not state one).
pub const REFERENCE_TEMPERATURE_C: f64 = 23.0;

impl Default for ThermalTable {
    /// The demonstrator's coefficients (sources in `assets/demonstrator.toml`), at the reference.
    fn default() -> Self {
        Self {
            temperature_c: REFERENCE_TEMPERATURE_C,
            reference_temperature_c: REFERENCE_TEMPERATURE_C,
            passive_expansion_per_k: 2.0e-6,
            active_expansion_per_k: 5.0e-6,
            passive_modulus_per_k: -5.0e-4,
            active_modulus_per_k: -2.0e-3,
            d33_per_k: 2.0e-3,
            passive_damping_grade_per_k: 1.0e-2,
            active_damping_grade_per_k: 1.0e-2,
        }
    }
}

impl ThermalTable {
    /// True for the shipped table at its reference: not written into saved presets.
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// T − T_ref, K.
    pub fn temperature_difference_k(&self) -> f64 {
        self.temperature_c - self.reference_temperature_c
    }

    /// The relative coefficients with their dotted keys, for validation and reports.
    pub fn relative_coefficients(&self) -> [(&'static str, f64); 5] {
        [
            ("thermal.passive_modulus_per_k", self.passive_modulus_per_k),
            ("thermal.active_modulus_per_k", self.active_modulus_per_k),
            ("thermal.d33_per_k", self.d33_per_k),
            (
                "thermal.passive_damping_grade_per_k",
                self.passive_damping_grade_per_k,
            ),
            (
                "thermal.active_damping_grade_per_k",
                self.active_damping_grade_per_k,
            ),
        ]
    }
}
