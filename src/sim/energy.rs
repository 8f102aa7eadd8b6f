//! The energy balance: running totals of the exciters' work and the dissipation, and the
//! energies of a state.

/// Running totals for the energy balance, J.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyLedger {
    /// Work done by the exciters (linear motors) on the active layers.
    pub exciter_work_j: f64,
    /// Energy dissipated in all dampers.
    pub dissipated_j: f64,
}

/// Energies of the current state, J (gravitational relative to the initial state).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energies {
    /// Kinetic energy of all links.
    pub kinetic_j: f64,
    /// Elastic energy of the torsion and traction springs.
    pub elastic_j: f64,
    /// Gravitational potential energy relative to t = 0.
    pub gravitational_j: f64,
    /// Dissipated so far.
    pub dissipated_j: f64,
    /// Exciter work so far.
    pub exciter_work_j: f64,
}

impl Energies {
    /// Exciter work − (kinetic + elastic + gravitational − initial) − dissipated: zero for an
    /// exact integration.
    pub fn residual_j(&self, initial_mechanical_j: f64) -> f64 {
        self.exciter_work_j
            - (self.kinetic_j + self.elastic_j + self.gravitational_j - initial_mechanical_j)
            - self.dissipated_j
    }
}

/// State of one spring-damper coordinate at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct DofState {
    /// Absolute coordinate (bend angle rad or extension m).
    pub(crate) q: f64,
    /// Its rate.
    pub(crate) v: f64,
}
