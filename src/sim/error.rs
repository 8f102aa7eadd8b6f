//! Why a simulation could not be built or continued.

use super::statics::StaticsError;

/// Why a simulation could not be built or continued.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// No static equilibrium for the initial state.
    #[error(transparent)]
    Statics(#[from] StaticsError),
    /// The unstressed actuators do not meet at pin A.
    #[error(
        "geometry: the unstressed actuators miss each other at pin A by {gap_mm:.3} mm (allowed 0.5 mm); check [geometry]"
    )]
    Geometry {
        /// Gap, mm.
        gap_mm: f64,
    },
    /// The state became non-finite or its energy blew up.
    #[error(
        "the simulation diverged at t = {time_s:.4} s ({reason}); try a smaller time step, e.g. --dt {suggested_dt_s:e} (--set simulation.time_step_s={suggested_dt_s:e})"
    )]
    Diverged {
        /// Simulated time, s.
        time_s: f64,
        /// What was seen.
        reason: String,
        /// A time step to try, s.
        suggested_dt_s: f64,
    },
    /// The pre-roll to the static equilibrium did not come to rest.
    #[error(
        "the mechanism did not settle into its equilibrium within {after_s} s (kinetic energy {kinetic_energy_j:.3e} J, rest below {threshold_j:.3e} J); it may have no stable equilibrium for these parameters"
    )]
    NotSettled {
        /// Simulated pre-roll, s.
        after_s: f64,
        /// Kinetic energy left, J.
        kinetic_energy_j: f64,
        /// Rest threshold, J.
        threshold_j: f64,
    },
    /// Numerical options outside their ranges.
    #[error("numerical options: {0}")]
    InvalidOptions(String),
    /// The hysteresis model could not be built from the preset.
    #[error("hysteresis: {0}")]
    Hysteresis(String),
    /// The scheme's one-step map (the default numerical-damping meter) holds viscous dampers
    /// only; the named damping is outside it.
    #[error(
        "the scheme's one-step map holds viscous dampers only, not {0}; --free-decay-meter measures it from two free decays"
    )]
    OutsideOneStepMap(&'static str),
    /// A builder invariant failed (a defect, not the user's input).
    #[error("internal error while building the rapier world: {0}")]
    Internal(String),
}
