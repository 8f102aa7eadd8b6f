//! The mechanism as an FMI 2.0 co-simulation FMU: its variables (shared with the `fmu/` crate,
//! the `cdylib` that implements the `fmi2*` functions), the model description, the GUID that
//! ties a binary to its preset, and the ZIP that `acmlab fmu` writes.
//!
//! Above `run`: the FMU's binary steps through `run::stepper` like every front end; this module
//! describes it, and runs the cross-check's reference through the same stepper.

pub mod cross_check;
pub mod description;
pub mod package;

pub use cross_check::write_cross_check;
pub use description::{
    MODEL_IDENTIFIER, Variable, VariableKind, guid_of, model_description, variables,
};
pub use package::{FmuError, write_fmu};
