//! The multibody simulation: builds a rapier3d world from a [`crate::model::Preset`], steps it
//! and records named time series. Knows nothing of rendering or UI.

pub mod analogue;
pub mod build;
pub mod cell_rig;
pub mod condensed_cell;
pub mod damping;
pub mod energy;
pub mod error;
pub mod full_cell;
pub mod integrator;
pub mod layout;
pub mod linearize;
pub mod mechanism;
pub mod modes;
pub mod numerical_damping;
pub mod options;
pub mod piezo_drive;
pub mod rapier_util;
pub mod recorder;
pub mod relax;
pub mod simulation;
pub mod snapshot;
pub mod statics;
pub mod thermal;

pub use analogue::{FlapAnalogue, OperatingPoint};
pub use energy::Energies;
pub use error::SimError;
pub use integrator::Integrator;
pub use linearize::LinearModel;
pub use modes::{ModalAnalysis, Mode};
pub use numerical_damping::NumericalDamping;
pub use options::SimOptions;
pub use simulation::Simulation;
pub use snapshot::Snapshot;
