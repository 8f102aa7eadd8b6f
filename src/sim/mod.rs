//! The multibody simulation: builds a rapier3d world from a [`crate::model::Preset`], steps it
//! and records named time series. Knows nothing of rendering or UI.

pub mod build;
pub mod cell_rig;
pub mod full_cell;
pub mod layout;
pub mod rapier_util;
pub mod recorder;
pub mod simulation;
pub mod statics;

pub use simulation::{
    Energies, SimError, SimOptions, Simulation, Snapshot, numerical_damping_ratio,
};
