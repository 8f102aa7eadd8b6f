//! Calibration: the preset keys that best explain a measured flap curve, with uncertainties.
//! Least squares on the flap-angle residuals at the measured samples (Levenberg–Marquardt, the
//! `levenberg-marquardt` crate's MINPACK port) over free preset keys — mapped to an unbounded
//! space through a logit of their bounds — and two nuisances, the time at which the burst
//! starts in the recording and the tracker's zero error. Jacobian columns of the keys by
//! one-sided finite differences (the runs of one column set in parallel), of the nuisances
//! from the model curve itself.

pub mod calibrated;
pub mod damping_models;
pub mod problem;
pub mod report;
pub mod setup;
pub mod solve;
pub mod spec;

pub use calibrated::{calibrated_preset, calibrated_preset_from};
pub use report::{FitReport, FittedValue, RecordingFit};
pub use solve::{Validation, fit, validate};
pub use spec::{
    FD_STEP, FitError, FitSpec, FreeKey, Loss, Nuisance, PATIENCE, Recording, initial_time_shift,
    numeric_value,
};
