//! The multibody simulation: builds a rapier3d world from a [`crate::model::Preset`], steps it
//! and records named time series. Knows nothing of rendering or UI.

pub mod analogue;
pub mod build;
pub mod cell_rig;
pub mod full_cell;
pub mod layout;
pub mod linearize;
pub mod modes;
pub mod piezo_drive;
pub mod rapier_util;
pub mod recorder;
pub mod simulation;
pub mod statics;

pub use analogue::{FlapAnalogue, OperatingPoint};
pub use linearize::LinearModel;
pub use modes::{ModalAnalysis, Mode};
pub use simulation::{
    Energies, SimError, SimOptions, Simulation, Snapshot, numerical_damping_ratio,
};
