//! The `[damping]` and `[viscoelastic]` tables of a preset.

use serde::{Deserialize, Serialize};

crate::named_enum! {
    /// The damping law of the layers' spring-dampers.
    pub enum DampingModel ("damping model") {
        /// The paper's viscous grade per layer (Eq. 3, 6): d = D·(section)·√(E·ρ).
        Viscous = "viscous",
        /// Rayleigh damping C = α·M + β·K: a mass-proportional force on every link and a
        /// damper β·k beside every layer spring (the grades' dampers replaced).
        Rayleigh = "rayleigh",
        /// A constant loss factor η on every layer spring, realised by a Prony series over
        /// the band `loss_band_*_hz` (the grades' dampers replaced).
        LossFactor = "loss-factor",
    }
}

/// The `[damping]` table (SI). Absent or at its defaults it is not written back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct DampingTable {
    /// The layers' damping law.
    pub model: DampingModel,
    /// Rayleigh's mass-proportional coefficient α, 1/s.
    pub rayleigh_mass_per_s: f64,
    /// Rayleigh's stiffness-proportional coefficient β, s.
    pub rayleigh_stiffness_s: f64,
    /// The loss factor η (dimensionless).
    pub loss_factor: f64,
    /// Lower end of the band the loss factor holds over, Hz.
    pub loss_band_low_hz: f64,
    /// Upper end of the band the loss factor holds over, Hz.
    pub loss_band_high_hz: f64,
    /// Coulomb friction torque T_f of the flap bearing B0, N·m (on top of any model; 0: none).
    pub bearing_friction_n_m: f64,
    /// The friction's regularisation: T = T_f·tanh(φ̇/w) with this width w, rad/s.
    pub friction_width_rad_s: f64,
}

impl Default for DampingTable {
    /// The paper's viscous grade, no bearing friction.
    fn default() -> Self {
        Self {
            model: DampingModel::Viscous,
            rayleigh_mass_per_s: 0.0,
            rayleigh_stiffness_s: 0.0,
            loss_factor: 0.0,
            loss_band_low_hz: 0.1,
            loss_band_high_hz: 20.0,
            bearing_friction_n_m: 0.0,
            friction_width_rad_s: 0.01,
        }
    }
}

impl DampingTable {
    /// True when Rayleigh's mass-proportional forces act (the model chosen, α > 0).
    pub fn mass_damping_is_on(&self) -> bool {
        self.model == DampingModel::Rayleigh && self.rayleigh_mass_per_s > 0.0
    }

    /// True for the paper's damping: not written into saved presets.
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// The `[viscoelastic]` table: a Prony series per layer, each branch's modulus relative to the
/// layer's relaxed modulus (the `[actuator]` value) with its relaxation time. Empty lists: an
/// elastic layer (the paper's). Absent or empty it is not written back.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ViscoelasticTable {
    /// CFC layer: branch moduli gᵢ = Eᵢ/E∞ (dimensionless).
    pub passive_moduli: Vec<f64>,
    /// CFC layer: relaxation times τᵢ, s.
    pub passive_times_s: Vec<f64>,
    /// MFC layer: branch moduli gᵢ = Eᵢ/E∞ (dimensionless).
    pub active_moduli: Vec<f64>,
    /// MFC layer: relaxation times τᵢ, s.
    pub active_times_s: Vec<f64>,
}

impl ViscoelasticTable {
    /// True with no branch on either layer: not written into saved presets.
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}
