//! acmlab's errors as the Python exceptions of `acmlab._errors`: each a subclass of
//! `AcmlabError` and of the builtin a Python user catches, with the CLI's one-line message.

use acmlab::model::ModelError;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyType;

/// Which exception class of `acmlab._errors` an error becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A preset value out of range or of the wrong type (`ValueError`).
    Preset,
    /// A key or table the preset schema does not have (`KeyError`).
    UnknownKey,
    /// A measurement that cannot be fitted (`ValueError`).
    Measurement,
    /// A study's or fit's spec that cannot run (`ValueError`).
    Spec,
    /// A run that failed (`RuntimeError`).
    Simulation,
    /// No renderer, or a device error (`RuntimeError`).
    Render,
    /// A file or folder that cannot be written or read (`OSError`).
    Output,
}

impl Kind {
    fn class_name(self) -> &'static str {
        match self {
            Kind::Preset => "PresetError",
            Kind::UnknownKey => "UnknownKeyError",
            Kind::Measurement => "MeasurementError",
            Kind::Spec => "SpecError",
            Kind::Simulation => "SimulationError",
            Kind::Render => "RenderError",
            Kind::Output => "OutputError",
        }
    }
}

/// The exception of `kind` with `message` (one line).
pub fn error(kind: Kind, message: impl std::fmt::Display) -> PyErr {
    let message = message.to_string().lines().collect::<Vec<_>>().join("; ");
    Python::attach(|py| {
        match py
            .import("acmlab._errors")
            .and_then(|m| m.getattr(kind.class_name()))
            .and_then(|c| Ok(c.cast_into::<PyType>()?))
        {
            Ok(class) => PyErr::from_type(class, message),
            Err(_) => PyRuntimeError::new_err(message),
        }
    })
}

/// A preset error: an unknown key is an `UnknownKeyError`, anything else a `PresetError`.
pub fn model_error(e: ModelError) -> PyErr {
    let kind = if e.is_unknown_key() {
        Kind::UnknownKey
    } else {
        Kind::Preset
    };
    error(kind, e)
}
